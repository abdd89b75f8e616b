// heliograph inspect: the composed prim tree of a USD stage (or a glTF file's scene), with each
// mesh's counts before and after subdivision at --complexity.
#include "formats/usd/import.h"
#include "formats/usd/inspect.h"
#include "formats/usd/stage.h"
#include "pipeline/cli/commands.h"
#include "pipeline/core/error.h"
#include "stages/import/import_scene.h"
#include "stages/subdivide/refine.h"

#include <fmt/format.h>

#include <iostream>
#include <sstream>

namespace heliograph::cli {
namespace {

struct InspectArgs {
    std::string file;
    std::string complexity = "low";
    SceneReadArgs read;
    bool json = false;
};

void printSceneText(const nlohmann::json& s, std::ostream& out) {
    out << fmt::format("scene: upAxis {}, metersPerUnit {}\n", s["upAxis"].get<std::string>(), s["metersPerUnit"].dump());
    for (const auto& m : s["meshes"])
        out << fmt::format("  mesh {}  {} faces / {} points  scheme {}  -> level {}: {} triangles / {} vertices\n",
                           m["name"].get<std::string>(), m["faces"].dump(), m["points"].dump(),
                           m["scheme"].get<std::string>(), m["refined"]["level"].dump(),
                           m["refined"]["triangles"].dump(), m["refined"]["vertices"].dump());
    for (const auto& m : s["materials"])
        out << fmt::format("  material {}  metallic {} roughness {}\n", m["name"].get<std::string>(),
                           m["metallic"].dump(), m["roughness"].dump());
    for (const auto& l : s["lights"])
        out << fmt::format("  light {} {}  intensity {} exposure {}{}\n", l["type"].get<std::string>(),
                           l["name"].get<std::string>(), l["intensity"].dump(), l["exposure"].dump(),
                           l.contains("texture") ? "  texture " + l["texture"].get<std::string>() : "");
    for (const auto& c : s["cameras"])
        out << fmt::format("  camera {}  vertical fov {:.1f} deg\n", c["name"].get<std::string>(),
                           c["verticalFovDegrees"].get<double>());
    if (!s["bounds"].is_null()) out << "  bounds " << s["bounds"]["min"].dump() << " .. " << s["bounds"]["max"].dump() << "\n";
    for (const auto& w : s["warnings"]) out << "  warning: " << w.get<std::string>() << "\n";
}

}  // namespace

Command registerInspect(CLI::App& app) {
    auto* cmd = app.add_subcommand("inspect", "print the composed prim tree, meshes, materials, lights and cameras "
                                              "of a USD or glTF scene");
    auto a = std::make_shared<InspectArgs>();
    cmd->add_option("file", a->file, "scene file (.usda .usd .usdz .sdf .gltf .glb)")->required();
    cmd->add_option("--complexity", a->complexity, "subdivision level for the refined counts: low|medium|high|veryhigh")
        ->check(CLI::IsMember({"low", "medium", "high", "veryhigh"}));
    addSceneReadOptions(*cmd, a->read);
    cmd->add_flag("--json", a->json, "print one JSON document");
    return [a]() {
        import::ImportOptions options = importOptions(a->read, a->file);
        int level = subdivide::complexityLevel(a->complexity);
        nlohmann::json out;
        if (import::sceneFormat(a->file) == import::SceneFormat::Usd) {
            usd::StageOptions so = import::usdStageOptions(options);
            auto stage = usd::Stage::open(a->file, so);
            scene::Scene s = usd::importStage(*stage);
            if (!a->json) {
                // Describe (and refine) everything before printing anything: a mesh refine can
                // still refuse the file, and a refusal must not follow half a report on stdout.
                nlohmann::json described = import::describeScene(s, level);
                std::ostringstream text;
                usd::printInspect(a->file, so, false, text);
                printSceneText(described, text);
                std::cout << text.str();
                return 0;
            }
            out["stage"] = usd::describeStage(*stage);
            out["scene"] = import::describeScene(s, level);
        } else {
            scene::Scene s = import::importScene(a->file, options);
            out["scene"] = import::describeScene(s, level);
            if (!a->json) {
                printSceneText(out["scene"], std::cout);
                return 0;
            }
        }
        std::cout << out.dump(2) << "\n";
        return 0;
    };
}

}  // namespace heliograph::cli
