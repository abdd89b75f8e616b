#include "formats/usd/inspect.h"

#include "formats/usd/attributes.h"
#include "formats/usd/import.h"

#include <fmt/format.h>

#include <map>

namespace heliograph::usd {

namespace {
using nlohmann::json;

const char* specifierName(Specifier s) {
    return s == Specifier::Def ? "def" : s == Specifier::Class ? "class" : "over";
}
const char* schemeName(scene::SubdivisionScheme s) {
    switch (s) {
    case scene::SubdivisionScheme::CatmullClark: return "catmullClark";
    case scene::SubdivisionScheme::Loop: return "loop";
    case scene::SubdivisionScheme::Bilinear: return "bilinear";
    case scene::SubdivisionScheme::None: return "none";
    }
    return "catmullClark";
}
const char* lightTypeName(scene::LightType t) {
    switch (t) {
    case scene::LightType::Dome: return "DomeLight";
    case scene::LightType::Distant: return "DistantLight";
    case scene::LightType::Sphere: return "SphereLight";
    case scene::LightType::Point: return "PointLight";
    case scene::LightType::Spot: return "SpotLight";
    }
    return "";
}
json vec(const glm::vec3& v) { return json::array({v.x, v.y, v.z}); }
json dvec(const glm::dvec3& v) { return json::array({v.x, v.y, v.z}); }
json matrix(const glm::dmat4& m) {
    // Row-vector rows as USD writes matrix4d: row r = glm column r.
    json rows = json::array();
    for (int r = 0; r < 4; ++r) rows.push_back(json::array({m[r][0], m[r][1], m[r][2], m[r][3]}));
    return rows;
}

json meshJson(const scene::Mesh& m) {
    const auto& t = m.subdivision;
    return {{"faces", m.faceVertexCounts.size()},
            {"vertices", m.points.size()},
            {"faceVertices", m.faceVertexIndices.size()},
            {"scheme", schemeName(t.scheme)},
            {"interpolateBoundary", t.interpolateBoundary},
            {"faceVaryingLinearInterpolation", t.faceVaryingLinearInterpolation},
            {"triangleSubdivisionRule", t.triangleSubdivisionRule},
            {"creases", t.creaseLengths.size()},
            {"corners", t.cornerIndices.size()},
            {"holes", t.holeIndices.size()},
            {"leftHanded", m.leftHanded},
            {"doubleSided", m.doubleSided},
            {"normals", m.normals.empty() ? "none" : interpolationName(m.normals.interpolation)},
            {"st", m.st.empty() ? "none" : interpolationName(m.st.interpolation)},
            {"subsets", m.subsets.size()}};
}
}  // namespace

json describeStage(const Stage& stage) {
    scene::Scene scene = importStage(stage);
    std::map<std::string, int> meshByPath;
    for (std::size_t i = 0; i < scene.meshes.size(); ++i) meshByPath[scene.meshes[i].name] = static_cast<int>(i);
    std::map<std::string, const scene::Instance*> instanceByPath;
    for (auto& inst : scene.instances) instanceByPath[inst.path] = &inst;

    json out;
    out["file"] = stage.rootLayer().path;
    out["upAxis"] = stage.upAxis();
    out["metersPerUnit"] = stage.metersPerUnit();
    out["defaultPrim"] = stage.rootLayer().defaultPrim();
    json prims = json::array();
    for (std::size_t i = 1; i < stage.prims().size(); ++i) {
        const Prim& p = stage.prims()[i];
        json j;
        j["path"] = p.path.str();
        j["type"] = p.typeName;
        j["specifier"] = specifierName(p.specifier);
        std::string kind;
        if (const Value* k = stage.primField(p, "kind")) k->asString(kind);
        if (!kind.empty()) j["kind"] = kind;
        bool active = true;
        if (const Value* a = stage.primField(p, "active")) a->asBool(active);
        j["active"] = active;
        j["visibility"] = readToken(stage, p, "visibility").value_or("inherited");
        j["purpose"] = readToken(stage, p, "purpose").value_or("default");
        j["drawn"] = isDrawable(stage, p);
        if (p.abstract) j["abstract"] = true;
        j["opinions"] = p.opinions.size();
        // The prim stack: every contributing spec, strongest first (Pcp's prim stack).
        json stack = json::array();
        for (const auto& op : p.opinions) stack.push_back({{"layer", op.layer->path}, {"path", op.path.str()}});
        j["primStack"] = std::move(stack);
        if (p.instance) j["instance"] = true;
        if (auto it = meshByPath.find(p.path.str()); it != meshByPath.end()) {
            j["mesh"] = meshJson(scene.meshes[it->second]);
            SdfPath bound = boundMaterialPath(stage, p);
            if (!bound.empty()) j["material"] = bound.str();
        }
        prims.push_back(std::move(j));
    }
    out["prims"] = std::move(prims);

    std::vector<std::vector<std::string>> bound(scene.materials.size());
    for (auto& inst : scene.instances) {
        const scene::Mesh& m = scene.meshes[inst.mesh];
        int mat = m.material >= 0 ? m.material : inst.materialOverride;
        if (mat >= 0) bound[mat].push_back(inst.path);
        for (auto& s : m.subsets)
            if (s.material >= 0) bound[s.material].push_back(inst.path + "/" + s.name);
    }
    json materials = json::array();
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
        const auto& m = scene.materials[i];
        json j{{"path", m.name},
               {"baseColor", json::array({m.baseColorFactor.r, m.baseColorFactor.g, m.baseColorFactor.b, m.baseColorFactor.a})},
               {"metallic", m.metallicFactor},
               {"roughness", m.roughnessFactor},
               {"emissive", vec(m.emissiveFactor)},
               {"ior", m.ior},
               {"boundPrims", bound[i]}};
        json textures = json::object();
        auto tex = [&](const char* name, const scene::TextureRef& t) {
            if (t.valid()) textures[name] = {{"path", t.path}, {"channel", t.channel}, {"srgb", t.srgb}};
        };
        tex("baseColor", m.baseColorTexture);
        tex("metallic", m.metallicTexture);
        tex("roughness", m.roughnessTexture);
        tex("normal", m.normalTexture);
        tex("occlusion", m.occlusionTexture);
        tex("emissive", m.emissiveTexture);
        if (!textures.empty()) j["textures"] = std::move(textures);
        materials.push_back(std::move(j));
    }
    out["materials"] = std::move(materials);

    json lights = json::array();
    for (auto& l : scene.lights) {
        json j{{"path", l.name},
               {"type", lightTypeName(l.type)},
               {"intensity", l.intensity},
               {"exposure", l.exposure},
               {"color", vec(l.color)},
               {"transform", matrix(l.worldTransform)}};
        if (l.type == scene::LightType::Dome) {
            j["textureFile"] = l.textureFile;
            j["textureFormat"] = l.textureFormat;
        }
        if (l.type == scene::LightType::Distant) j["angle"] = l.angle;
        if (l.type == scene::LightType::Sphere) j["radius"] = l.radius;
        lights.push_back(std::move(j));
    }
    out["lights"] = std::move(lights);

    json cameras = json::array();
    for (auto& c : scene.cameras)
        cameras.push_back({{"path", c.name},
                           {"projection", c.perspective ? "perspective" : "orthographic"},
                           {"focalLength", c.focalLength},
                           {"horizontalAperture", c.horizontalAperture},
                           {"verticalAperture", c.verticalAperture},
                           {"clippingRange", json::array({c.nearClip, c.farClip})},
                           {"transform", matrix(c.worldTransform)}});
    out["cameras"] = std::move(cameras);
    scene::Bounds b = scene.worldBounds();
    out["worldBounds"] = b.empty() ? json(nullptr) : json{{"min", dvec(b.min)}, {"max", dvec(b.max)}};
    out["warnings"] = scene.warnings;
    return out;
}

namespace {
void printText(const json& d, std::ostream& out) {
    out << fmt::format("{}\n  upAxis {}  metersPerUnit {}", d["file"].get<std::string>(),
                       d["upAxis"].get<std::string>(), d["metersPerUnit"].get<double>());
    if (!d["defaultPrim"].get<std::string>().empty()) out << "  defaultPrim " << d["defaultPrim"].get<std::string>();
    out << "\n\nprims:\n";
    for (auto& p : d["prims"]) {
        std::string path = p["path"];
        int depth = static_cast<int>(std::count(path.begin(), path.end(), '/'));
        std::string name = path.substr(path.rfind('/') + 1);
        out << std::string(2 * depth, ' ') << p["specifier"].get<std::string>() << " "
            << (p["type"].get<std::string>().empty() ? "" : p["type"].get<std::string>() + " ") << name;
        std::vector<std::string> notes;
        if (p.contains("kind")) notes.push_back("kind=" + p["kind"].get<std::string>());
        if (!p["active"].get<bool>()) notes.push_back("inactive");
        if (p["visibility"] == "invisible") notes.push_back("invisible");
        if (p["purpose"] != "default") notes.push_back("purpose=" + p["purpose"].get<std::string>());
        if (p.contains("mesh")) {
            auto& m = p["mesh"];
            notes.push_back(fmt::format("{} faces, {} vertices, {}", m["faces"].get<std::size_t>(),
                                        m["vertices"].get<std::size_t>(), m["scheme"].get<std::string>()));
            if (m["creases"].get<std::size_t>()) notes.push_back(fmt::format("{} creases", m["creases"].get<std::size_t>()));
            if (m["corners"].get<std::size_t>()) notes.push_back(fmt::format("{} corners", m["corners"].get<std::size_t>()));
            if (m["holes"].get<std::size_t>()) notes.push_back(fmt::format("{} holes", m["holes"].get<std::size_t>()));
        }
        if (p.contains("material")) notes.push_back("material " + p["material"].get<std::string>());
        if (!notes.empty()) {
            out << "  (";
            for (std::size_t i = 0; i < notes.size(); ++i) out << (i ? ", " : "") << notes[i];
            out << ")";
        }
        out << "\n";
    }
    out << "\nmaterials:\n";
    for (auto& m : d["materials"]) {
        out << "  " << m["path"].get<std::string>() << "  bound to " << m["boundPrims"].size() << " prim(s)\n";
        for (auto& b : m["boundPrims"]) out << "    " << b.get<std::string>() << "\n";
    }
    out << "\nlights:\n";
    for (auto& l : d["lights"]) {
        out << "  " << l["type"].get<std::string>() << " " << l["path"].get<std::string>()
            << fmt::format("  intensity {} exposure {} color ({}, {}, {})", l["intensity"].get<double>(),
                           l["exposure"].get<double>(), l["color"][0].get<double>(), l["color"][1].get<double>(),
                           l["color"][2].get<double>());
        if (l.contains("textureFile") && !l["textureFile"].get<std::string>().empty())
            out << "\n    texture " << l["textureFile"].get<std::string>() << " (" << l["textureFormat"].get<std::string>() << ")";
        out << "\n    transform " << l["transform"].dump() << "\n";
    }
    out << "\ncameras:\n";
    for (auto& c : d["cameras"])
        out << "  " << c["path"].get<std::string>()
            << fmt::format("  {} focalLength {} aperture {} x {}", c["projection"].get<std::string>(),
                           c["focalLength"].get<double>(), c["horizontalAperture"].get<double>(),
                           c["verticalAperture"].get<double>())
            << "\n";
    out << "\nworld bounds: " << (d["worldBounds"].is_null() ? "empty" : d["worldBounds"].dump()) << "\n";
    if (!d["warnings"].empty()) {
        out << "\nwarnings:\n";
        for (auto& w : d["warnings"]) out << "  " << w.get<std::string>() << "\n";
    }
}
}  // namespace

void printInspect(const std::filesystem::path& path, const StageOptions& options, bool asJson, std::ostream& out) {
    auto stage = Stage::open(path.string(), options);
    json d = describeStage(*stage);
    if (asJson) out << d.dump(2) << "\n";
    else printText(d, out);
}

}  // namespace heliograph::usd
