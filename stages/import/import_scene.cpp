#include "stages/import/import_scene.h"

#include "formats/gltf/gltf_import.h"
#include "formats/usd/import.h"
#include "pipeline/core/error.h"
#include "stages/subdivide/refine.h"

#include <algorithm>
#include <cctype>

namespace heliograph::import {
namespace fs = std::filesystem;
using nlohmann::json;

SceneFormat sceneFormat(const fs::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    // .sdf: the extension of text layers before usda (OpenUSD reads them as usda).
    if (ext == ".usda" || ext == ".usd" || ext == ".usdz" || ext == ".usdc" || ext == ".sdf") return SceneFormat::Usd;
    if (ext == ".gltf" || ext == ".glb") return SceneFormat::Gltf;
    return SceneFormat::Unknown;
}

std::string defaultAssetRoot(const fs::path& scene) {
    const fs::path file = fs::absolute(scene).lexically_normal();
    const fs::path cwd = fs::current_path().lexically_normal();
    const fs::path rel = file.lexically_relative(cwd);
    if (!rel.empty() && *rel.begin() != "..") return cwd.string();
    return file.parent_path().string();
}

usd::StageOptions usdStageOptions(const ImportOptions& options) {
    usd::StageOptions o;
    o.variantSelections = options.variantSelections;
    o.variantFallbacks = options.variantFallbacks;
    o.sessionLayer = options.sessionLayer;
    o.assetRoots = options.assetRoots;
    o.allowOutsideRoot = options.allowOutsideRoot;
    return o;
}

std::pair<std::string, std::vector<std::string>> parseVariantFallback(const std::string& text, const std::string& flag) {
    auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
        throw InputError(flag, "expected SET=NAME[,NAME...], got '" + text + "'");
    std::vector<std::string> names;
    for (std::size_t at = eq + 1; at <= text.size();) {
        auto comma = text.find(',', at);
        std::string name = text.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
        if (name.empty()) throw InputError(flag, "empty variant name in '" + text + "'");
        names.push_back(name);
        if (comma == std::string::npos) break;
        at = comma + 1;
    }
    return {text.substr(0, eq), names};
}

std::pair<std::string, std::string> parseVariantSelection(const std::string& text, const std::string& flag) {
    auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError(flag, "expected SET=NAME, got '" + text + "'");
    return {text.substr(0, eq), text.substr(eq + 1)};
}

scene::Scene importScene(const fs::path& path, const ImportOptions& options) {
    switch (sceneFormat(path)) {
        case SceneFormat::Usd:
            return usd::importUsd(path, usdStageOptions(options));
        case SceneFormat::Gltf:
            return gltf::importGltf(path, {options.assetRoots, options.allowOutsideRoot});
        default:
            throw InputError(path.string(), "not a scene file (expected .usda, .usd, .usdz, .sdf, .gltf or .glb)");
    }
}

namespace {

const char* schemeName(scene::SubdivisionScheme s) {
    switch (s) {
        case scene::SubdivisionScheme::CatmullClark: return "catmullClark";
        case scene::SubdivisionScheme::Loop: return "loop";
        case scene::SubdivisionScheme::Bilinear: return "bilinear";
        default: return "none";
    }
}

const char* lightName(scene::LightType t) {
    switch (t) {
        case scene::LightType::Dome: return "DomeLight";
        case scene::LightType::Distant: return "DistantLight";
        case scene::LightType::Sphere: return "SphereLight";
        case scene::LightType::Point: return "PointLight";
        default: return "SpotLight";
    }
}

json vec(const glm::dvec3& v) { return json::array({v.x, v.y, v.z}); }
json vec(const glm::vec3& v) { return json::array({v.x, v.y, v.z}); }

json matrix(const glm::dmat4& m) {
    json rows = json::array();
    for (int r = 0; r < 4; ++r) rows.push_back(json::array({m[0][r], m[1][r], m[2][r], m[3][r]}));
    return rows;
}

}  // namespace

json describeScene(const scene::Scene& s, int level) {
    json j;
    j["source"] = s.sourcePath;
    j["upAxis"] = s.upAxis == scene::UpAxis::Y ? "Y" : "Z";
    j["metersPerUnit"] = s.metersPerUnit;
    json meshes = json::array();
    for (const auto& m : s.meshes) {
        json mj = {{"name", m.name}, {"scheme", schemeName(m.subdivision.scheme)},
                   {"faces", m.faceVertexCounts.size()}, {"points", m.points.size()},
                   {"material", m.material >= 0 ? json(s.materials[m.material].name) : json(nullptr)}};
        int refineLevel = m.subdivision.scheme == scene::SubdivisionScheme::None ? 0 : level;
        subdivide::RefineOptions ro;
        ro.source = s.sourcePath;  // mesh errors then name the file as well as the mesh
        scene::TriangleMesh t = subdivide::refineMesh(m, refineLevel, ro);
        mj["refined"] = {{"level", refineLevel}, {"triangles", t.indices.size() / 3}, {"vertices", t.positions.size()}};
        const auto& tags = m.subdivision;
        mj["tags"] = {{"interpolateBoundary", tags.interpolateBoundary},
                      {"faceVaryingLinearInterpolation", tags.faceVaryingLinearInterpolation},
                      {"triangleSubdivisionRule", tags.triangleSubdivisionRule},
                      {"creases", tags.creaseLengths.size()},
                      {"corners", tags.cornerIndices.size()},
                      {"holes", tags.holeIndices.size()}};
        meshes.push_back(mj);
    }
    j["meshes"] = meshes;
    json instances = json::array();
    for (const auto& i : s.instances)
        instances.push_back({{"path", i.path}, {"mesh", i.mesh >= 0 ? json(s.meshes[i.mesh].name) : json(nullptr)},
                             {"materialOverride", i.materialOverride >= 0 ? json(s.materials[i.materialOverride].name)
                                                                          : json(nullptr)}});
    j["instances"] = instances;
    json materials = json::array();
    for (const auto& m : s.materials) {
        json textures = json::object();
        auto tex = [&](const char* k, const scene::TextureRef& t) {
            if (t.valid()) textures[k] = t.path.empty() ? std::string("<embedded>") : t.path;
        };
        tex("baseColor", m.baseColorTexture);
        tex("metallic", m.metallicTexture);
        tex("roughness", m.roughnessTexture);
        tex("normal", m.normalTexture);
        tex("occlusion", m.occlusionTexture);
        tex("emissive", m.emissiveTexture);
        materials.push_back({{"name", m.name},
                             {"baseColor", json::array({m.baseColorFactor.r, m.baseColorFactor.g, m.baseColorFactor.b,
                                                        m.baseColorFactor.a})},
                             {"metallic", m.metallicFactor},
                             {"roughness", m.roughnessFactor},
                             {"textures", textures}});
    }
    j["materials"] = materials;
    json lights = json::array();
    for (const auto& l : s.lights) {
        json lj = {{"name", l.name}, {"type", lightName(l.type)}, {"intensity", l.intensity},
                   {"exposure", l.exposure}, {"color", vec(l.color)}, {"transform", matrix(l.worldTransform)}};
        if (l.type == scene::LightType::Dome) lj["texture"] = l.textureFile;
        lights.push_back(lj);
    }
    j["lights"] = lights;
    json cameras = json::array();
    for (const auto& c : s.cameras)
        cameras.push_back({{"name", c.name}, {"focalLength", c.focalLength}, {"verticalFovDegrees", c.verticalFov() * 57.29577951308232},
                           {"transform", matrix(c.worldTransform)}});
    j["cameras"] = cameras;
    scene::Bounds b = s.worldBounds();
    j["bounds"] = b.empty() ? json(nullptr) : json{{"min", vec(b.min)}, {"max", vec(b.max)}};
    j["warnings"] = s.warnings;
    return j;
}

}  // namespace heliograph::import
