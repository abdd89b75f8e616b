#include "tests/storm/storm_harness.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <iterator>
#include <map>

#include "formats/image/image_writers.h"
#include "formats/usd/attributes.h"
#include "formats/usd/import.h"
#include "formats/usd/xform.h"
#include "tests/robustness/cli_runner.h"

namespace heliograph::storm {
namespace fs = std::filesystem;

namespace {
bool isBoundable(const std::string& t) {
    return t == "Mesh" || t == "Sphere" || t == "Cube" || t == "Cylinder" || t == "Cone" || t == "Capsule" ||
           t == "Points" || t == "BasisCurves";
}

// The extent UsdGeomBBoxCache uses: the authored one, else what the schema computes.
bool localExtent(const usd::Stage& stage, const usd::Prim& prim, glm::dvec3& lo, glm::dvec3& hi) {
    if (const usd::NumArray* e = usd::readArray(stage, prim, "extent", 3); e && e->size() == 2) {
        lo = {e->data[0], e->data[1], e->data[2]};
        hi = {e->data[3], e->data[4], e->data[5]};
        return true;
    }
    if (prim.typeName == "Sphere") {
        double r = usd::readScalar(stage, prim, "radius").value_or(1.0);
        lo = glm::dvec3(-r), hi = glm::dvec3(r);
        return true;
    }
    if (prim.typeName == "Cube") {
        double s = usd::readScalar(stage, prim, "size").value_or(2.0) / 2;
        lo = glm::dvec3(-s), hi = glm::dvec3(s);
        return true;
    }
    if (const usd::NumArray* p = usd::readArray(stage, prim, "points", 3); p && p->size() > 0) {
        lo = glm::dvec3(1e300), hi = glm::dvec3(-1e300);
        for (std::size_t i = 0; i < p->size(); ++i) {
            glm::dvec3 v(p->data[3 * i], p->data[3 * i + 1], p->data[3 * i + 2]);
            lo = glm::min(lo, v), hi = glm::max(hi, v);
        }
        return true;
    }
    return false;
}

// The world-aligned bounds of every drawable boundable prim, as -frameAll computes them.
void worldBounds(const usd::Stage& stage, glm::dvec3& lo, glm::dvec3& hi) {
    lo = glm::dvec3(1e300), hi = glm::dvec3(-1e300);
    for (const usd::Prim& prim : stage.prims()) {
        if (!isBoundable(prim.typeName) || !usd::isDrawable(stage, prim)) continue;
        glm::dvec3 a, b;
        if (!localExtent(stage, prim, a, b)) continue;
        const glm::dmat4 m = usd::worldTransform(stage, prim);
        for (int k = 0; k < 8; ++k) {
            glm::dvec3 c((k & 1) ? b.x : a.x, (k & 2) ? b.y : a.y, (k & 4) ? b.z : a.z);
            glm::dvec3 w(m * glm::dvec4(c, 1.0));
            lo = glm::min(lo, w), hi = glm::max(hi, w);
        }
    }
}

std::string usdMatrix(const glm::dmat4& m) {
    // glm's columns are USD's rows (xform.h).
    std::string s = "(";
    for (int c = 0; c < 4; ++c)
        s += fmt::format("{}({:.9g}, {:.9g}, {:.9g}, {:.9g})", c ? ", " : "", m[c][0], m[c][1], m[c][2], m[c][3]);
    return s + ")";
}

// The harness's -frameAll view: translate (-cx, -cz, -cy - size) after turning Z up to Y up
// (Z-up stages), or (-cx, -cy, -cz - size); 60 degrees vertical field of view.
std::string frameAllCamera(const usd::Stage& stage) {
    glm::dvec3 lo, hi;
    worldBounds(stage, lo, hi);
    const glm::dvec3 c = (lo + hi) * 0.5;
    const double size = glm::length(hi - lo);
    const bool zUp = stage.upAxis() == "Z";
    glm::dvec3 t = zUp ? glm::dvec3(-c.x, -c.z, -c.y - size) : glm::dvec3(-c.x, -c.y, -c.z - size);
    glm::dmat4 view = glm::translate(glm::dmat4(1.0), t);
    if (zUp) view = view * glm::rotate(glm::dmat4(1.0), glm::radians(-90.0), glm::dvec3(1, 0, 0));
    const double vertical = 2.0 * std::tan(glm::radians(30.0)) * 10.0;
    return fmt::format(R"(def Camera "StormFrameAll"
{{
    matrix4d xformOp:transform = {}
    uniform token[] xformOpOrder = ["xformOp:transform"]
    float focalLength = 10
    float verticalAperture = {:.9g}
    float horizontalAperture = {:.9g}
    float2 clippingRange = (1, 100000)
}}
)",
                       usdMatrix(glm::inverse(view)), vertical, vertical * 640.0 / 480.0);
}

bool isLight(const std::string& t) { return t.size() > 5 && t.compare(t.size() - 5, 5, "Light") == 0; }

// The prims to deactivate as a tree of names, so that each prim gets one `over` spec (a layer
// may not spec a prim twice, and a prim name holds no '/').
struct OverTree {
    bool deactivate = false;
    std::map<std::string, OverTree> children;
};

void addPath(OverTree& root, const std::string& path) {
    OverTree* node = &root;
    for (std::size_t at = 1; at < path.size();) {
        const std::size_t end = std::min(path.find('/', at), path.size());
        node = &node->children[path.substr(at, end - at)];
        at = end + 1;
    }
    node->deactivate = true;
}

std::string overs(const OverTree& node) {
    std::string s;
    for (const auto& [name, child] : node.children)
        s += fmt::format("over \"{}\"{}\n{{\n{}}}\n", name, child.deactivate ? " (active = false)" : "", overs(child));
    return s;
}

// -lighting without -sceneLights: the scene's lights are not used, the harness's one is.
std::string harnessLight(const usd::Stage& stage) {
    OverTree lights;
    for (const usd::Prim& p : stage.prims())
        if (isLight(p.typeName)) addPath(lights, p.path.str());
    std::string s = overs(lights);
    // GlfSimpleLight position (0, -0.5, 0.5, 0): a directional light towards that direction, in
    // world space, irradiance 1 (diffuse = specular = 1). A DistantLight's -Z shines, so its +Z
    // is turned onto (0, -0.5, 0.5); angle 0 makes intensity the irradiance.
    s += R"(def DistantLight "StormDefaultLight"
{
    float inputs:angle = 0
    float inputs:intensity = 1
    float xformOp:rotateX = 45
    uniform token[] xformOpOrder = ["xformOp:rotateX"]
}
)";
    return s;
}
}  // namespace

namespace {
// One artifact cache for every case rendered by this build's binary, beside it and named by the
// binary's size and modification time: the MaterialX scenes share one dome bake, and a
// MaterialX case's native twin is the native case's render, where each case baking and
// rendering alone cost CI a bake per case and a render per twin; a rebuilt binary starts a
// fresh cache (and removes the older binaries' ones), so no case reads what another build made.
fs::path sharedCache() {
    const fs::path binary = robustness::heliographBinary();
    std::error_code ec;
    const auto stamp = fs::last_write_time(binary, ec).time_since_epoch().count();
    const std::string name = fmt::format("cache-{}-{}", fs::file_size(binary, ec), stamp);
    const fs::path root = binary.parent_path() / "tests" / "storm" / "render_cache";
    if (!fs::exists(root / name, ec)) {
        for (const auto& e : fs::directory_iterator(root, ec))
            if (e.path().filename() != name) fs::remove_all(e.path(), ec);
        fs::create_directories(root / name, ec);
    }
    return root / name;
}
}  // namespace

std::vector<std::string> renderArguments(const StormCase& c, const fs::path& openusd, const fs::path& out,
                                         const fs::path& scratch) {
    fs::path scene = openusd / c.dir / c.scene;
    std::vector<std::string> args = {
        "render",  "",          "-o",   out.string(), "--frames",     "1",          "--size",
        "640x480", "--tonemap", "none", "--exr",      "--complexity", c.complexity, "--no-key-light",
        "--cache", sharedCache().string()};
    const bool linked = c.camera.empty() || !c.sceneLights || !c.edits.empty();
    const fs::path dir = scratch / c.dir;
    if (linked) {
        // A wrapper or an edited copy sits beside links to the scene's files, so everything it
        // composes stays inside its folder (the asset root) as the scene's own layers do.
        fs::create_directories(dir);
        for (const auto& e : fs::directory_iterator(openusd / c.dir))
            if (e.path().filename() != "baseline" && !fs::exists(fs::symlink_status(dir / e.path().filename())))
                fs::create_symlink(e.path(), dir / e.path().filename());
    }
    if (!c.edits.empty()) {
        std::ifstream in(scene);
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        for (const auto& [from, to] : c.edits)
            for (std::size_t at; (at = text.find(from)) != std::string::npos;) text.replace(at, from.size(), to);
        scene = dir / (c.name + ".usda");
        std::ofstream(scene) << text;
    }
    auto stage = usd::Stage::open(scene.string());
    bool dome = false;
    for (const usd::Prim& p : stage->prims())
        dome = dome || (c.sceneLights && p.typeName == "DomeLight" && usd::isDrawable(*stage, p));
    if (c.camera.empty() || !c.sceneLights) {
        fs::path wrapper = dir / (c.name + "_storm.usda");
        std::ofstream w(wrapper);
        w << "#usda 1.0\n(\n    subLayers = [@./" << scene.filename().string() << "@]\n    upAxis = \""
          << stage->upAxis() << "\"\n)\n\n";
        if (c.camera.empty()) w << frameAllCamera(*stage);
        if (!c.sceneLights) w << harnessLight(*stage);
        w.close();
        args[1] = wrapper.string();
        args.insert(args.end(), {"--camera", c.camera.empty() ? "/StormFrameAll" : c.camera});
    } else {
        args[1] = scene.string();
        args.insert(args.end(), {"--camera", c.camera});
    }
    if (!dome) {
        // No dome: no image-based light (a black environment) and the harness's clear colour.
        image::FloatImage black{4, 2, 3, std::vector<float>(24, 0.0f)};
        image::writeExr(scratch / "black.exr", black);
        args.insert(args.end(), {"--env", (scratch / "black.exr").string(), "--background", "color",
                                 "--background-color", "1,0.5,0.1"});
    }
    return args;
}

}  // namespace heliograph::storm
