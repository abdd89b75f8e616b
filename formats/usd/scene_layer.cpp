#include "formats/usd/scene_layer.h"

#include "formats/usd/scene_layer_materials.h"
#include "formats/usd/scene_layer_text.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

namespace heliograph::usd {
using namespace layer_text;

namespace {
const char* interpolationName(scene::Interpolation i) {
    switch (i) {
        case scene::Interpolation::Constant: return "constant";
        case scene::Interpolation::Uniform: return "uniform";
        case scene::Interpolation::Varying: return "varying";
        case scene::Interpolation::FaceVarying: return "faceVarying";
        default: return "vertex";
    }
}

const char* schemeName(scene::SubdivisionScheme s) {
    switch (s) {
        case scene::SubdivisionScheme::Loop: return "loop";
        case scene::SubdivisionScheme::Bilinear: return "bilinear";
        case scene::SubdivisionScheme::None: return "none";
        default: return "catmullClark";
    }
}

// Every line of `block` indented by `depth` four-space steps.
std::string indent(const std::string& block, int depth) {
    const std::string pad(4 * depth, ' ');
    std::string out;
    std::size_t start = 0;
    while (start < block.size()) {
        std::size_t end = block.find('\n', start);
        if (end == std::string::npos) end = block.size();
        if (end > start) out += pad;
        out += block.substr(start, end - start) + "\n";
        start = end + 1;
    }
    return out;
}

// `block` with up to four leading spaces taken off every line.
std::string dedent(const std::string& block) {
    std::string out;
    std::size_t start = 0;
    while (start < block.size()) {
        std::size_t end = block.find('\n', start);
        if (end == std::string::npos) end = block.size();
        std::size_t skip = 0;
        while (skip < 4 && start + skip < end && block[start + skip] == ' ') ++skip;
        out += block.substr(start + skip, end - start - skip) + "\n";
        start = end + 1;
    }
    return out;
}

template <typename T>
std::string primvar(const char* type, const char* name, const scene::Primvar<T>& pv) {
    if (pv.empty()) return "";
    std::string s = fmt::format("{}[] primvars:{} = {} (\n    interpolation = \"{}\"\n)\n", type, name,
                                array(pv.values), interpolationName(pv.interpolation));
    if (!pv.indices.empty()) s += fmt::format("int[] primvars:{}:indices = {}\n", name, array(pv.indices));
    return s;
}

std::string transformOps(const glm::dmat4& m) {
    return fmt::format("matrix4d xformOp:transform = {}\nuniform token[] xformOpOrder = [\"xformOp:transform\"]\n",
                       matrix(m));
}

std::string subdivisionTags(const scene::SubdivisionTags& t) {
    std::string s = fmt::format("uniform token subdivisionScheme = \"{}\"\n", schemeName(t.scheme));
    if (t.scheme == scene::SubdivisionScheme::None) return s;
    s += fmt::format("token interpolateBoundary = \"{}\"\n", t.interpolateBoundary);
    s += fmt::format("token faceVaryingLinearInterpolation = \"{}\"\n", t.faceVaryingLinearInterpolation);
    s += fmt::format("token triangleSubdivisionRule = \"{}\"\n", t.triangleSubdivisionRule);
    auto list = [&](const char* type, const char* name, const auto& v) {
        if (!v.empty()) s += fmt::format("{}[] {} = {}\n", type, name, array(v));
    };
    list("int", "cornerIndices", t.cornerIndices);
    list("float", "cornerSharpnesses", t.cornerSharpnesses);
    list("int", "creaseIndices", t.creaseIndices);
    list("int", "creaseLengths", t.creaseLengths);
    list("float", "creaseSharpnesses", t.creaseSharpnesses);
    list("int", "holeIndices", t.holeIndices);
    return s;
}

struct Writer {
    const scene::Scene& scene;
    const TextureFileFn& textureFile;
    SceneLayer out;
    std::vector<std::string> materialPaths;  // by scene material index

    std::string binding(int material) const {
        if (material < 0 || material >= int(materialPaths.size())) return "";
        return fmt::format("rel material:binding = <{}>\n", materialPaths[material]);
    }

    std::string mesh(const scene::Instance& inst, const std::string& name) {
        const scene::Mesh& m = scene.meshes[inst.mesh];
        const int material = inst.materialOverride >= 0 ? inst.materialOverride : m.material;
        scene::Bounds b;
        for (const auto& p : m.points) b.extend(glm::dvec3(p));
        std::string body;
        if (!b.empty())
            body += fmt::format("float3[] extent = [{}, {}]\n", tuple(glm::vec3(b.min)), tuple(glm::vec3(b.max)));
        body += fmt::format("int[] faceVertexCounts = {}\n", array(m.faceVertexCounts));
        body += fmt::format("int[] faceVertexIndices = {}\n", array(m.faceVertexIndices));
        body += fmt::format("point3f[] points = {}\n", array(m.points));
        body += primvar("normal3f", "normals", m.normals);
        body += primvar("texCoord2f", "st", m.st);
        body += primvar("color3f", "displayColor", m.displayColor);
        body += primvar("float", "displayOpacity", m.displayOpacity);
        if (m.leftHanded) body += "uniform token orientation = \"leftHanded\"\n";
        if (m.doubleSided || (material >= 0 && scene.materials[material].doubleSided))
            body += "uniform bool doubleSided = 1\n";
        body += subdivisionTags(m.subdivision);
        body += binding(material);
        body += transformOps(inst.worldTransform);
        std::set<std::string> subsetNames;
        for (const auto& g : m.subsets) {
            body += fmt::format("\ndef GeomSubset \"{}\" (\n    prepend apiSchemas = [\"MaterialBindingAPI\"]\n)\n{{\n",
                                primName(g.name, subsetNames, "subset"));
            std::string sub = "uniform token elementType = \"face\"\n";
            sub += "uniform token familyName = \"materialBind\"\n";
            sub += fmt::format("int[] indices = {}\n", array(g.faceIndices));
            sub += binding(g.material);
            body += indent(sub, 1) + "}\n";
        }
        return fmt::format("def Mesh \"{}\" (\n    prepend apiSchemas = [\"MaterialBindingAPI\"]\n)\n{{\n", name) +
               indent(body, 1) + "}\n";
    }

    std::string light(const scene::Light& l, const std::string& name) {
        std::string type = "SphereLight", body, schemas;
        switch (l.type) {
            case scene::LightType::Dome: type = "DomeLight"; break;
            case scene::LightType::Distant: type = "DistantLight"; break;
            default: break;
        }
        body += fmt::format("color3f inputs:color = {}\n", tuple(l.color));
        body += fmt::format("float inputs:exposure = {}\n", num(l.exposure));
        body += fmt::format("float inputs:intensity = {}\n", num(l.intensity));
        body += fmt::format("bool inputs:normalize = {}\n", l.normalize ? 1 : 0);
        if (l.type == scene::LightType::Distant) body += fmt::format("float inputs:angle = {}\n", num(l.angle));
        if (l.type == scene::LightType::Sphere) body += fmt::format("float inputs:radius = {}\n", num(l.radius));
        if (l.type == scene::LightType::Point || l.type == scene::LightType::Spot)
            body += "float inputs:radius = 0\nbool inputs:treatAsPoint = 1\n";
        if (l.type == scene::LightType::Spot) {
            // UsdLuxShapingAPI: the cone's half angle in degrees, the softness the fraction of it
            // over which the light fades (the glTF inner cone at angle * (1 - softness)).
            schemas = " (\n    prepend apiSchemas = [\"ShapingAPI\"]\n)";
            const float outer = std::max(l.outerConeAngle, 1e-6f);
            body += fmt::format("float inputs:shaping:cone:angle = {}\n", num(float(outer * 180.0 / M_PI)));
            body += fmt::format("float inputs:shaping:cone:softness = {}\n",
                                num(std::clamp((outer - l.innerConeAngle) / outer, 0.0f, 1.0f)));
        }
        if (l.type == scene::LightType::Dome && !l.textureFile.empty()) {
            scene::TextureRef ref;
            ref.path = l.textureFile;
            if (std::string file = textureFile(ref); !file.empty()) {
                body += fmt::format("asset inputs:texture:file = @{}@\n", file);
                body += fmt::format("token inputs:texture:format = \"{}\"\n",
                                    l.textureFormat.empty() ? "automatic" : l.textureFormat);
            }
        }
        if (l.range > 0.0f)
            out.warnings.push_back(fmt::format("light {}: its range ({}) has no UsdLux equivalent; the layer's light "
                                               "reaches everywhere",
                                               l.name, num(l.range)));
        body += transformOps(l.worldTransform);
        return fmt::format("def {} \"{}\"{}\n{{\n", type, name, schemas) + indent(body, 1) + "}\n";
    }

    std::string camera(const scene::Camera& c, const std::string& name) {
        std::string body;
        body += fmt::format("float2 clippingRange = ({}, {})\n", num(c.nearClip), num(c.farClip));
        body += fmt::format("float focalLength = {}\n", num(c.focalLength));
        body += fmt::format("float horizontalAperture = {}\n", num(c.horizontalAperture));
        body += fmt::format("token projection = \"{}\"\n", c.perspective ? "perspective" : "orthographic");
        body += fmt::format("float verticalAperture = {}\n", num(c.verticalAperture));
        body += transformOps(c.worldTransform);
        return fmt::format("def Camera \"{}\"\n{{\n", name) + indent(body, 1) + "}\n";
    }

    // A Scope of `children` blocks, or nothing when there are none.
    static std::string scope(const char* name, const std::vector<std::string>& children) {
        if (children.empty()) return "";
        std::string body;
        for (std::size_t i = 0; i < children.size(); ++i) body += (i ? "\n" : "") + children[i];
        return fmt::format("\ndef Scope \"{}\"\n{{\n", name) + indent(body, 1) + "}\n";
    }

    void run() {
        // Materials first: meshes bind them by path.
        std::vector<bool> vertexColors(scene.materials.size(), false);
        for (const auto& inst : scene.instances) {
            if (inst.mesh < 0 || inst.mesh >= int(scene.meshes.size())) continue;
            const scene::Mesh& m = scene.meshes[inst.mesh];
            if (m.displayColor.empty()) continue;
            auto mark = [&](int i) {
                if (i >= 0 && i < int(scene.materials.size()) && scene.materials[i].vertexColor) vertexColors[i] = true;
            };
            mark(inst.materialOverride >= 0 ? inst.materialOverride : m.material);
            for (const auto& g : m.subsets) mark(g.material);
        }
        std::set<std::string> names;
        std::vector<std::string> looks;
        for (std::size_t i = 0; i < scene.materials.size(); ++i) {
            const std::string name = primName(scene.materials[i].name, names, "Material");
            materialPaths.push_back("/Asset/Looks/" + name);
            looks.push_back(dedent(previewSurfaceMaterial(scene.materials[i], name, materialPaths.back(), vertexColors[i],
                                                   textureFile, out.warnings)));
        }
        std::vector<std::string> geom, lights, cameras;
        names.clear();
        for (const auto& inst : scene.instances)
            if (inst.mesh >= 0 && inst.mesh < int(scene.meshes.size()))
                geom.push_back(mesh(inst, primName(inst.path, names, "Mesh")));
        names.clear();
        for (const auto& l : scene.lights) lights.push_back(light(l, primName(l.name, names, "Light")));
        names.clear();
        for (const auto& c : scene.cameras) cameras.push_back(camera(c, primName(c.name, names, "Camera")));

        std::string& t = out.text;
        t += "#usda 1.0\n(\n    defaultPrim = \"Asset\"\n";
        const std::string source = std::filesystem::path(scene.sourcePath).filename().string();
        t += fmt::format("    doc = {}\n", quoted("Written by Heliograph from " + source +
                                                 ": its meshes, UsdPreviewSurface materials, lights and cameras"));
        t += fmt::format("    metersPerUnit = {}\n", num(scene.metersPerUnit));
        t += fmt::format("    upAxis = \"{}\"\n)\n\n", scene.upAxis == scene::UpAxis::Z ? "Z" : "Y");
        t += "def Xform \"Asset\" (\n    kind = \"component\"\n)\n{\n";
        std::string body = scope("Geom", geom) + scope("Looks", looks) + scope("Lights", lights) +
                           scope("Cameras", cameras);
        if (body.starts_with("\n")) body.erase(0, 1);
        t += indent(body, 1) + "}\n";
    }
};
}  // namespace

SceneLayer sceneLayerUsda(const scene::Scene& scene, const TextureFileFn& textureFile) {
    Writer w{scene, textureFile, {}, {}};
    w.run();
    return std::move(w.out);
}

}  // namespace heliograph::usd
