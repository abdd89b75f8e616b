// The neutral scene model: what import (formats/usd, formats/gltf) produces and what
// subdivision and rendering consume. No file format and no GPU type appears here.
//
// Conventions (both importers convert into these):
//  - Right-handed coordinates; `upAxis` says which axis is up (USD may say Z, glTF is always Y).
//  - Lengths are in scene units; `metersPerUnit` converts (glTF: 1.0).
//  - Faces are counter-clockwise when seen from the front (USD "rightHanded", glTF's rule); a
//    leftHanded USD mesh is stored with `leftHanded = true` and flipped by whoever triangulates.
//  - Colours are linear Rec.709; sRGB textures are marked so the renderer decodes them.
//  - Texture coordinate (0,0) is the image's lower-left corner (USD's rule); glTF's top-left V is
//    flipped by its importer.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace heliograph::scene {

enum class UpAxis { Y, Z };

// USD primvar interpolation; glTF attributes arrive as Vertex.
enum class Interpolation { Constant, Uniform, Vertex, Varying, FaceVarying };

template <typename T>
struct Primvar {
    std::vector<T> values;
    std::vector<int> indices;  // empty: values are used directly
    Interpolation interpolation = Interpolation::Vertex;
    bool empty() const { return values.empty(); }
};

enum class SubdivisionScheme { CatmullClark, Loop, Bilinear, None };

// UsdGeomMesh subdivision attributes, kept as USD spells them so stages/subdivide maps them
// exactly as pxOsd does (an unauthored scheme means catmullClark).
struct SubdivisionTags {
    SubdivisionScheme scheme = SubdivisionScheme::CatmullClark;
    std::string interpolateBoundary = "edgeAndCorner";             // none | edgeOnly | edgeAndCorner
    std::string faceVaryingLinearInterpolation = "cornersPlus1";   // none .. all
    std::string triangleSubdivisionRule = "catmullClark";          // catmullClark | smooth
    std::vector<int> cornerIndices;
    std::vector<float> cornerSharpnesses;
    std::vector<int> creaseIndices;
    std::vector<int> creaseLengths;
    std::vector<float> creaseSharpnesses;
    std::vector<int> holeIndices;
};

// A face set bound to its own material (UsdGeomSubset familyName materialBind, glTF primitive).
struct GeomSubset {
    std::string name;
    std::vector<int> faceIndices;
    int material = -1;
};

// A polygonal cage as authored. glTF primitives arrive as triangle cages with scheme None.
struct Mesh {
    std::string name;  // USD prim path or glTF "mesh[i]/primitive[j]" name
    std::vector<glm::vec3> points;
    std::vector<int> faceVertexCounts;
    std::vector<int> faceVertexIndices;
    Primvar<glm::vec3> normals;
    Primvar<glm::vec2> st;           // UV set 0
    Primvar<glm::vec3> displayColor;  // USD displayColor or glTF COLOR_0 rgb
    Primvar<float> displayOpacity;    // USD displayOpacity or glTF COLOR_0 alpha
    Primvar<glm::vec4> tangents;      // glTF TANGENT (xyz, w = bitangent sign), vertex only
    bool leftHanded = false;
    bool doubleSided = false;
    SubdivisionTags subdivision;
    std::vector<GeomSubset> subsets;
    int material = -1;  // index into Scene::materials, -1: the default material
};

enum class AlphaMode { Opaque, Mask, Blend };
enum class Wrap { Repeat, Clamp, Mirror, Black };

// KHR_texture_transform / UsdTransform2d, applied as uv' = T * R * S * uv.
struct TextureTransform {
    glm::vec2 offset{0.0f};
    float rotation = 0.0f;  // radians, counter-clockwise
    glm::vec2 scale{1.0f};
};

struct TextureRef {
    std::string path;                // resolved path; for a package member "pkg.usdz[inner/path.png]"
    std::vector<std::uint8_t> bytes;  // embedded image (glb buffer views, usdz members), else empty
    std::string mimeType;
    int channel = -1;  // -1: rgb(a); 0..3: the single channel a scalar input reads
    int uvSet = 0;
    bool srgb = false;  // decoded from sRGB when sampled (what the renderer does with colorSpace today)
    // The colour space the file declares its texels in, as authored: MaterialX's srgb_texture,
    // lin_rec709, acescg, raw..., UsdUVTexture's sRGB / raw / auto; "" when none is declared.
    std::string colorSpace;
    Wrap wrapS = Wrap::Repeat;
    Wrap wrapT = Wrap::Repeat;
    TextureTransform transform;
    glm::vec4 scale{1.0f};  // UsdUVTexture scale / bias
    glm::vec4 bias{0.0f};
    bool valid() const { return !path.empty() || !bytes.empty(); }
};

// Metallic-roughness PBR (glTF's model). UsdPreviewSurface's specular workflow keeps its own F0
// (specularColor) beside an unchanged diffuse colour, as Storm shades it.
struct Material {
    std::string name;  // USD material path or glTF material name
    glm::vec4 baseColorFactor{0.18f, 0.18f, 0.18f, 1.0f};
    float metallicFactor = 0.0f;
    float roughnessFactor = 0.5f;
    glm::vec3 emissiveFactor{0.0f};
    float emissiveStrength = 1.0f;
    float occlusionStrength = 1.0f;
    float normalScale = 1.0f;
    float ior = 1.5f;
    // UsdPreviewSurface useSpecularWorkflow = 1: the non-metal part's F0 is specularColor, not
    // the ior's (metallic is then 0 and baseColorFactor is diffuseColor).
    bool specularWorkflow = false;
    glm::vec3 specularColor{0.0f};
    // UsdPreviewSurface: a blended surface's opacity scales its diffuse part only; its specular
    // (and emission) stay, as clear glass reflects (the spec; Storm). glTF's alpha covers all.
    bool specularThroughOpacity = false;
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;
    bool doubleSided = false;
    // The base colour is multiplied by the mesh's vertex colour (glTF COLOR_0 always; USD when
    // a primvar reader drives diffuseColor: the importer puts that primvar in displayColor).
    bool vertexColor = false;
    TextureRef baseColorTexture;
    TextureRef metallicTexture;   // glTF: metallicRoughness texture, channel 2 (B)
    TextureRef roughnessTexture;  // glTF: metallicRoughness texture, channel 1 (G)
    TextureRef normalTexture;
    TextureRef occlusionTexture;  // channel 0 (R)
    TextureRef emissiveTexture;
};

enum class LightType { Dome, Distant, Sphere, Point, Spot };

struct Light {
    std::string name;
    LightType type = LightType::Distant;
    glm::dmat4 worldTransform{1.0};  // the light looks down its local -Z (UsdLux, glTF)
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
    float exposure = 0.0f;  // radiance = intensity * 2^exposure * color
    float angle = 0.53f;    // DistantLight angular diameter, degrees
    float radius = 0.5f;    // SphereLight
    // UsdLux inputs:normalize: the emission is divided by the light's area (a sphere's disc
    // profile, a distant light's cosine-weighted solid angle), so its size leaves the light's
    // power, and the irradiance it gives, unchanged. Storm reads it so (HdStLight).
    bool normalize = false;
    float range = 0.0f;     // glTF punctual, 0 = infinite
    float innerConeAngle = 0.0f;
    float outerConeAngle = 0.7853982f;
    std::string textureFile;    // DomeLight inputs:texture:file, resolved
    std::string textureFormat;  // automatic | latlong | mirroredBall | angular | cubeMapVerticalCross
    glm::vec3 radiance() const;
};

struct Camera {
    std::string name;
    glm::dmat4 worldTransform{1.0};  // looks down local -Z, +Y up
    bool perspective = true;
    float focalLength = 50.0f;  // scene units / 10 as USD authors lens values; see importer notes
    float horizontalAperture = 20.955f;
    float verticalAperture = 15.2908f;
    float nearClip = 1.0f;
    float farClip = 1.0e6f;
    // Vertical field of view in radians derived from focal length and aperture.
    float verticalFov() const;
};

// A mesh placed in the world. One Mesh may be instanced several times.
struct Instance {
    std::string path;
    int mesh = -1;
    glm::dmat4 worldTransform{1.0};
    int materialOverride = -1;  // binding inherited from an ancestor, -1: the mesh's own
};

struct Bounds {
    glm::dvec3 min{1e300};
    glm::dvec3 max{-1e300};
    bool empty() const { return min.x > max.x; }
    void extend(const glm::dvec3& p);
    glm::dvec3 center() const { return (min + max) * 0.5; }
};

// What subdivision (or plain triangulation) hands the renderer: triangles with per-vertex
// attributes, split by material. Empty attribute arrays mean "not present".
struct TriangleMesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec2> uvs;
    std::vector<glm::vec4> tangents;  // xyz + bitangent sign
    std::vector<glm::vec4> colors;    // linear rgb + opacity
    std::vector<std::uint32_t> indices;
    struct Range {
        std::uint32_t firstIndex = 0;
        std::uint32_t indexCount = 0;
        int material = -1;
    };
    std::vector<Range> ranges;
    bool doubleSided = false;
};

struct Scene {
    std::string sourcePath;
    UpAxis upAxis = UpAxis::Y;
    double metersPerUnit = 0.01;
    std::vector<Mesh> meshes;
    std::vector<Material> materials;
    std::vector<Instance> instances;
    std::vector<Light> lights;
    std::vector<Camera> cameras;
    std::vector<std::string> warnings;  // e.g. missing textures that fell back to factors

    // World-space bounds of every instance's points (cage points; subdivision stays inside).
    Bounds worldBounds() const;
};

}  // namespace heliograph::scene
