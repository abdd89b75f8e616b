#include "formats/usd/import.h"

#include <fmt/format.h>

#include <map>

#include "formats/usd/attributes.h"
#include "formats/usd/gprims.h"
#include "formats/usd/shading.h"
#include "formats/usd/xform.h"
#include "pipeline/core/error.h"

namespace heliograph::usd {

namespace {
bool isLightType(const std::string& t) {
    return t == "DomeLight" || t == "DomeLight_1" || t == "DistantLight" || t == "SphereLight" || t == "RectLight" ||
           t == "DiskLight" || t == "CylinderLight" || t == "PortalLight" || t == "GeometryLight";
}
bool isGprim(const std::string& t) {
    return t == "Sphere" || t == "Cube" || t == "Cylinder" || t == "Cylinder_1" || t == "Cone" || t == "Capsule" ||
           t == "Capsule_1";
}

SourceLocation locationOf(const Stage& stage, const Prim& prim, const std::string& attr) {
    if (auto op = stage.propertyOpinion(prim, attr, ""))
        return {op.layer->path, op.spec->pos.line, op.spec->pos.column};
    if (!prim.opinions.empty())
        return {prim.opinions.front().layer->path, prim.opinions.front().spec->pos.line,
                prim.opinions.front().spec->pos.column};
    return {stage.rootLayer().path, 0, 0};
}

class Importer {
public:
    explicit Importer(const Stage& stage) : stage_(stage) {}

    scene::Scene run() {
        scene_.sourcePath = stage_.rootLayer().path;
        scene_.upAxis = stage_.upAxis() == "Z" ? scene::UpAxis::Z : scene::UpAxis::Y;
        scene_.metersPerUnit = stage_.metersPerUnit();
        scene_.warnings = stage_.warnings();
        for (const Prim& p : stage_.prims())
            for (const auto& name : p.propertyNames)
                collectionBindingsSeen_ = collectionBindingsSeen_ || name.rfind("material:binding:collection:", 0) == 0;
        for (int child : stage_.pseudoRoot().children) visit(stage_.prims()[child], glm::dmat4(1.0), -1, "default");
        return std::move(scene_);
    }

private:
    void visit(const Prim& prim, const glm::dmat4& parentWorld, int inheritedMaterial, std::string purpose) {
        if (prim.specifier == Specifier::Over || prim.abstract) return;
        bool active = true;
        if (const Value* a = stage_.primField(prim, "active")) a->asBool(active);
        if (!active) return;
        if (readToken(stage_, prim, "visibility").value_or("inherited") == "invisible") return;
        if (auto p = readToken(stage_, prim, "purpose"); p && *p != "default") purpose = *p;
        if (purpose == "proxy" || purpose == "guide") return;
        const std::string& type = prim.typeName;
        if (type == "GeomSubset" || type == "Material" || type == "Shader" || type == "NodeGraph") return;
        if (type == "PointInstancer") {
            scene_.warnings.push_back(fmt::format("<{}>: PointInstancer is not supported; skipped", prim.path.str()));
            return;
        }
        LocalTransform local = localTransform(stage_, prim, &scene_.warnings);
        glm::dmat4 world = local.resetsXformStack ? local.matrix : parentWorld * local.matrix;
        // The binding authored on this prim (direct) stays on its mesh; one that reaches it from
        // an ancestor (inherited, or an ancestor's collection binding) is the instance's override.
        const SdfPath own = directBindingPath(stage_, prim);
        int direct = materialFor(own);
        if (collectionBindingsSeen_) {  // the full UsdShade resolution (material_binding.h)
            SdfPath bound = boundMaterialPath(stage_, prim, &scene_.warnings);
            if (own.empty() || bound != own) {
                direct = -1;
                inheritedMaterial = materialFor(bound);
            }
        }
        int material = direct >= 0 ? direct : inheritedMaterial;

        if (type == "Mesh")
            addMesh(prim, world, direct, inheritedMaterial);
        else if (isGprim(type))
            addGprim(prim, world, direct, inheritedMaterial);
        else if (type == "Camera")
            addCamera(prim, world);
        else if (isLightType(type))
            addLight(prim, world);

        for (int child : prim.children) visit(stage_.prims()[child], world, material, purpose);
    }

    int materialFor(const SdfPath& path) {
        if (path.empty()) return -1;
        auto it = materials_.find(path.str());
        if (it != materials_.end()) return it->second;
        const Prim* prim = stage_.find(path);
        int index = -1;
        if (!prim || prim->typeName != "Material") {
            scene_.warnings.push_back(fmt::format("material binding to <{}> which is not a Material", path.str()));
        } else {
            ConvertedMaterial c = convertMaterial(stage_, *prim, scene_.warnings);
            index = static_cast<int>(scene_.materials.size());
            scene_.materials.push_back(std::move(c.material));
            stPrimvar_[index] = c.stPrimvar;
            if (!c.colorPrimvar.empty()) colorPrimvar_[index] = {c.colorPrimvar, c.colorPrimvarFallback};
            if (!c.opacityPrimvar.empty()) opacityPrimvar_[index] = {c.opacityPrimvar, c.opacityPrimvarFallback};
        }
        materials_[path.str()] = index;
        return index;
    }

    void place(scene::Mesh mesh, const Prim& prim, const glm::dmat4& world, int direct, int inherited) {
        mesh.name = prim.path.str();
        mesh.material = direct;
        scene::Instance inst;
        inst.path = prim.path.str();
        inst.mesh = static_cast<int>(scene_.meshes.size());
        inst.worldTransform = world;
        inst.materialOverride = direct >= 0 ? -1 : inherited;
        scene_.meshes.push_back(std::move(mesh));
        scene_.instances.push_back(inst);
    }

    void readCommonGprim(const Prim& prim, scene::Mesh& mesh) {
        readPrimvar(stage_, prim, "primvars:displayColor", mesh.displayColor, scene::Interpolation::Constant);
        readPrimvar(stage_, prim, "primvars:displayOpacity", mesh.displayOpacity, scene::Interpolation::Constant);
        if (const Value* v = stage_.attribute(prim, "doubleSided")) v->asBool(mesh.doubleSided);
        mesh.leftHanded = readToken(stage_, prim, "orientation").value_or("rightHanded") == "leftHanded";
    }

    void addGprim(const Prim& prim, const glm::dmat4& world, int direct, int inherited) {
        const std::string& t = prim.typeName;
        int axis = 2;
        std::string a = readToken(stage_, prim, "axis").value_or("Z");
        if (a == "X")
            axis = 0;
        else if (a == "Y")
            axis = 1;
        scene::Mesh mesh;
        if (t == "Cube")
            mesh = tessellateCube(readScalar(stage_, prim, "size").value_or(2.0));
        else if (t == "Sphere")
            mesh = tessellateSphere(readScalar(stage_, prim, "radius").value_or(1.0));
        else if (t == "Cylinder" || t == "Cylinder_1")
            mesh = tessellateCylinder(readScalar(stage_, prim, "radius").value_or(1.0),
                                      readScalar(stage_, prim, "height").value_or(2.0), axis);
        else if (t == "Cone")
            mesh = tessellateCone(readScalar(stage_, prim, "radius").value_or(1.0),
                                  readScalar(stage_, prim, "height").value_or(2.0), axis);
        else
            mesh = tessellateCapsule(readScalar(stage_, prim, "radius").value_or(0.5),
                                     readScalar(stage_, prim, "height").value_or(1.0), axis);
        readCommonGprim(prim, mesh);
        readColorPrimvar(prim, mesh, direct >= 0 ? direct : inherited);
        readOpacityPrimvar(prim, mesh, direct >= 0 ? direct : inherited);
        mesh.leftHanded = false;  // tessellation winds counter-clockwise already
        place(std::move(mesh), prim, world, direct, inherited);
    }

    [[noreturn]] void topologyError(const Prim& prim, const std::string& attr, const std::string& what) {
        throw InputError(locationOf(stage_, prim, attr), fmt::format("mesh <{}>: {}", prim.path.str(), what));
    }

    void addMesh(const Prim& prim, const glm::dmat4& world, int direct, int inherited) {
        scene::Mesh mesh;
        const NumArray* points = readArray(stage_, prim, "points", 3);
        const NumArray* counts = readArray(stage_, prim, "faceVertexCounts", 1);
        const NumArray* indices = readArray(stage_, prim, "faceVertexIndices", 1);
        if (stage_.attribute(prim, "points") && !points) {
            scene_.warnings.push_back(fmt::format("<{}>: points are not point3f[]; mesh skipped", prim.path.str()));
            return;
        }
        if (!points || !counts || !indices || counts->data.empty()) {
            scene_.warnings.push_back(fmt::format("<{}>: empty mesh skipped", prim.path.str()));
            return;
        }
        mesh.points = toVec3s(*points);
        mesh.faceVertexCounts = toInts(*counts);
        mesh.faceVertexIndices = toInts(*indices);
        std::size_t sum = 0;
        for (std::size_t f = 0; f < mesh.faceVertexCounts.size(); ++f) {
            int c = mesh.faceVertexCounts[f];
            if (c < 3)
                topologyError(prim, "faceVertexCounts",
                              fmt::format("face {} has {} vertices (at least 3 needed)", f, c));
            sum += static_cast<std::size_t>(c);
        }
        if (sum != mesh.faceVertexIndices.size())
            topologyError(prim, "faceVertexIndices",
                          fmt::format("faceVertexCounts sum to {} but there are {} faceVertexIndices", sum,
                                      mesh.faceVertexIndices.size()));
        for (std::size_t i = 0; i < mesh.faceVertexIndices.size(); ++i) {
            int v = mesh.faceVertexIndices[i];
            if (v < 0 || static_cast<std::size_t>(v) >= mesh.points.size())
                topologyError(
                    prim, "faceVertexIndices",
                    fmt::format("faceVertexIndices[{}] = {} is outside the {} points", i, v, mesh.points.size()));
        }
        if (!readPrimvar(stage_, prim, "primvars:normals", mesh.normals, scene::Interpolation::Vertex))
            readPrimvar(stage_, prim, "normals", mesh.normals, scene::Interpolation::Vertex);
        readCommonGprim(prim, mesh);
        readColorPrimvar(prim, mesh, direct >= 0 ? direct : inherited);
        readSt(prim, mesh, direct >= 0 ? direct : inherited);
        readSubdivision(prim, mesh.subdivision);
        readSubsets(prim, mesh);
        checkPrimvarSizes(prim, mesh);
        place(std::move(mesh), prim, world, direct, inherited);
    }

    // A material whose base colour a primvar reader drives multiplies in the mesh's vertex
    // colour: the mesh carries that primvar (of whatever name) as its displayColor, or the
    // reader's fallback where it has none (UsdPrimvarReader's rule).
    void readColorPrimvar(const Prim& prim, scene::Mesh& mesh, int material) {
        auto it = colorPrimvar_.find(material);
        if (material < 0 || it == colorPrimvar_.end()) return;
        scene::Primvar<glm::vec3> pv;
        if (!readPrimvar(stage_, prim, "primvars:" + it->second.name, pv, scene::Interpolation::Constant)) {
            pv = {};
            pv.values = {it->second.fallback};
            pv.interpolation = scene::Interpolation::Constant;
        }
        mesh.displayColor = std::move(pv);
    }

    // The same for opacity: the primvar becomes the mesh's displayOpacity (or the reader's
    // fallback), and where no reader drives the colour, displayColor is white so that only the
    // alpha of the vertex colour changes the material.
    void readOpacityPrimvar(const Prim& prim, scene::Mesh& mesh, int material) {
        auto it = opacityPrimvar_.find(material);
        if (material < 0 || it == opacityPrimvar_.end()) return;
        scene::Primvar<float> pv;
        if (!readPrimvar(stage_, prim, "primvars:" + it->second.name, pv, scene::Interpolation::Constant)) {
            pv = {};
            pv.values = {it->second.fallback};
            pv.interpolation = scene::Interpolation::Constant;
        }
        mesh.displayOpacity = std::move(pv);
        if (!colorPrimvar_.count(material)) {
            mesh.displayColor = {};
            mesh.displayColor.values = {glm::vec3(1.0f)};
            mesh.displayColor.interpolation = scene::Interpolation::Constant;
        }
    }

    void readSt(const Prim& prim, scene::Mesh& mesh, int material) {
        std::vector<std::string> names;
        if (material >= 0 && !stPrimvar_[material].empty()) names.push_back(stPrimvar_[material]);
        for (const char* n : {"st", "st0", "st_0", "UVMap", "uv", "map1", "UVW"}) names.push_back(n);
        for (auto& n : names)
            if (readPrimvar(stage_, prim, "primvars:" + n, mesh.st, scene::Interpolation::Vertex)) return;
    }

    void readSubdivision(const Prim& prim, scene::SubdivisionTags& tags) {
        std::string scheme = readToken(stage_, prim, "subdivisionScheme").value_or("catmullClark");
        if (scheme == "loop")
            tags.scheme = scene::SubdivisionScheme::Loop;
        else if (scheme == "bilinear")
            tags.scheme = scene::SubdivisionScheme::Bilinear;
        else if (scheme == "none")
            tags.scheme = scene::SubdivisionScheme::None;
        else
            tags.scheme = scene::SubdivisionScheme::CatmullClark;
        if (auto t = readToken(stage_, prim, "interpolateBoundary")) tags.interpolateBoundary = *t;
        if (auto t = readToken(stage_, prim, "faceVaryingLinearInterpolation"))
            tags.faceVaryingLinearInterpolation = *t;
        if (auto t = readToken(stage_, prim, "triangleSubdivisionRule")) tags.triangleSubdivisionRule = *t;
        auto ints = [&](const char* n, std::vector<int>& out) {
            if (const NumArray* a = readArray(stage_, prim, n, 1)) out = toInts(*a);
        };
        auto floats = [&](const char* n, std::vector<float>& out) {
            if (const NumArray* a = readArray(stage_, prim, n, 1)) out = toFloats(*a);
        };
        ints("cornerIndices", tags.cornerIndices);
        floats("cornerSharpnesses", tags.cornerSharpnesses);
        ints("creaseIndices", tags.creaseIndices);
        ints("creaseLengths", tags.creaseLengths);
        floats("creaseSharpnesses", tags.creaseSharpnesses);
        ints("holeIndices", tags.holeIndices);
    }

    void readSubsets(const Prim& prim, scene::Mesh& mesh) {
        for (int c : prim.children) {
            const Prim& child = stage_.prims()[c];
            if (child.typeName != "GeomSubset" || child.specifier == Specifier::Over) continue;
            std::string family = readToken(stage_, child, "familyName").value_or("");
            std::string element = readToken(stage_, child, "elementType").value_or("face");
            if (element != "face") continue;
            SdfPath binding = directBindingPath(stage_, child);
            if (family != "materialBind" && binding.empty()) continue;
            scene::GeomSubset subset;
            subset.name = child.name;
            if (const NumArray* a = readArray(stage_, child, "indices", 1)) subset.faceIndices = toInts(*a);
            for (int f : subset.faceIndices)
                if (f < 0 || static_cast<std::size_t>(f) >= mesh.faceVertexCounts.size())
                    throw InputError(locationOf(stage_, child, "indices"),
                                     fmt::format("GeomSubset <{}>: face index {} is outside the {} faces",
                                                 child.path.str(), f, mesh.faceVertexCounts.size()));
            subset.material = materialFor(binding);
            mesh.subsets.push_back(std::move(subset));
        }
    }

    template <typename T>
    void checkPrimvar(const Prim& prim, const char* name, scene::Primvar<T>& pv, const scene::Mesh& m) {
        if (pv.empty()) return;
        std::size_t expected = 0;
        switch (pv.interpolation) {
            case scene::Interpolation::Constant:
                expected = 1;
                break;
            case scene::Interpolation::Uniform:
                expected = m.faceVertexCounts.size();
                break;
            case scene::Interpolation::Vertex:
            case scene::Interpolation::Varying:
                expected = m.points.size();
                break;
            case scene::Interpolation::FaceVarying:
                expected = m.faceVertexIndices.size();
                break;
        }
        std::size_t have = pv.indices.empty() ? pv.values.size() : pv.indices.size();
        bool badIndex = false;
        for (int i : pv.indices) badIndex |= i < 0 || static_cast<std::size_t>(i) >= pv.values.size();
        if (have < expected || badIndex) {
            scene_.warnings.push_back(fmt::format("<{}>: {} has {} elements, {} interpolation needs {}; ignored",
                                                  prim.path.str(), name, have, interpolationName(pv.interpolation),
                                                  expected));
            pv = {};
        }
    }

    void checkPrimvarSizes(const Prim& prim, scene::Mesh& m) {
        checkPrimvar(prim, "normals", m.normals, m);
        checkPrimvar(prim, "st", m.st, m);
        checkPrimvar(prim, "displayColor", m.displayColor, m);
        checkPrimvar(prim, "displayOpacity", m.displayOpacity, m);
    }

    void addCamera(const Prim& prim, const glm::dmat4& world) {
        scene::Camera cam;
        cam.name = prim.path.str();
        cam.worldTransform = world;
        cam.perspective = readToken(stage_, prim, "projection").value_or("perspective") != "orthographic";
        cam.focalLength = static_cast<float>(readScalar(stage_, prim, "focalLength").value_or(50.0));
        cam.horizontalAperture = static_cast<float>(readScalar(stage_, prim, "horizontalAperture").value_or(20.955));
        cam.verticalAperture = static_cast<float>(readScalar(stage_, prim, "verticalAperture").value_or(15.2908));
        if (auto r = readTuple(stage_, prim, "clippingRange", 2)) {
            cam.nearClip = static_cast<float>((*r)[0]);
            cam.farClip = static_cast<float>((*r)[1]);
        }
        scene_.cameras.push_back(cam);
    }

    // UsdLux inputs, falling back to the pre-21.02 names without "inputs:".
    const Value* lightInput(const Prim& prim, const std::string& name, const Layer** layer = nullptr) {
        if (const Value* v = stage_.attribute(prim, "inputs:" + name, nullptr, layer)) return v;
        return stage_.attribute(prim, name, nullptr, layer);
    }
    std::optional<float> lightFloat(const Prim& prim, const std::string& name) {
        double d;
        if (const Value* v = lightInput(prim, name); v && v->asDouble(d)) return static_cast<float>(d);
        return std::nullopt;
    }

    void addLight(const Prim& prim, const glm::dmat4& world) {
        const std::string& t = prim.typeName;
        scene::Light light;
        light.name = prim.path.str();
        light.worldTransform = world;
        if (t == "DomeLight" || t == "DomeLight_1")
            light.type = scene::LightType::Dome;
        else if (t == "DistantLight")
            light.type = scene::LightType::Distant;
        else if (t == "SphereLight")
            light.type = scene::LightType::Sphere;
        else {
            scene_.warnings.push_back(fmt::format("<{}>: {} is not supported; skipped", prim.path.str(), t));
            return;
        }
        light.intensity =
            lightFloat(prim, "intensity").value_or(light.type == scene::LightType::Distant ? 50000.0f : 1.0f);
        light.exposure = lightFloat(prim, "exposure").value_or(0.0f);
        if (const Value* c = lightInput(prim, "color"); c && c->numbers() && c->numbers()->data.size() == 3) {
            auto& d = c->numbers()->data;
            light.color = glm::vec3(d[0], d[1], d[2]);
        }
        if (lightFloat(prim, "enableColorTemperature").value_or(0.0f) != 0.0f)
            scene_.warnings.push_back(fmt::format("<{}>: enableColorTemperature is ignored", prim.path.str()));
        light.angle = lightFloat(prim, "angle").value_or(0.53f);
        light.radius = lightFloat(prim, "radius").value_or(0.5f);
        light.normalize = lightFloat(prim, "normalize").value_or(0.0f) != 0.0f;
        if (light.type == scene::LightType::Sphere && lightFloat(prim, "treatAsPoint").value_or(0.0f) != 0.0f)
            light.type = scene::LightType::Point;
        if (light.type == scene::LightType::Dome) {
            const Layer* layer = nullptr;
            if (const Value* f = lightInput(prim, "texture:file", &layer); f && layer) {
                light.textureFile = stage_.resolveAsset(*f, *layer);
                if (!light.textureFile.empty() && !stage_.resolver().exists(light.textureFile))
                    scene_.warnings.push_back(
                        fmt::format("<{}>: dome texture {} not found", prim.path.str(), light.textureFile));
            }
            std::string format = "automatic";
            if (const Value* f = lightInput(prim, "texture:format")) f->asString(format);
            light.textureFormat = format;
        }
        scene_.lights.push_back(light);
    }

    const Stage& stage_;
    scene::Scene scene_;
    std::map<std::string, int> materials_;
    bool collectionBindingsSeen_ = false;  // else direct bindings alone decide, top-down
    std::map<int, std::string> stPrimvar_;
    struct ColorPrimvar {
        std::string name;
        glm::vec3 fallback;
    };
    struct OpacityPrimvar {
        std::string name;
        float fallback;
    };
    std::map<int, ColorPrimvar> colorPrimvar_;  // materials whose diffuseColor a primvar reader drives
    std::map<int, OpacityPrimvar> opacityPrimvar_;  // materials whose opacity a primvar reader drives
};
}  // namespace

bool isDrawable(const Stage& stage, const Prim& prim) {
    std::string purpose = "default";
    std::vector<const Prim*> chain;
    for (const Prim* p = &prim; p && p->parent >= 0; p = &stage.prims()[p->parent]) chain.push_back(p);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
        const Prim& p = **it;
        if (p.specifier == Specifier::Over || p.abstract) return false;
        bool active = true;
        if (const Value* a = stage.primField(p, "active")) a->asBool(active);
        if (!active) return false;
        if (readToken(stage, p, "visibility").value_or("inherited") == "invisible") return false;
        if (auto pu = readToken(stage, p, "purpose"); pu && *pu != "default") purpose = *pu;
    }
    return purpose == "default" || purpose == "render";
}

scene::Scene importStage(const Stage& stage) { return Importer(stage).run(); }

scene::Scene importUsd(const std::filesystem::path& path, const StageOptions& options) {
    auto stage = Stage::open(path.string(), options);
    return importStage(*stage);
}

}  // namespace heliograph::usd
