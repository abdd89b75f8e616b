// The turntable planner and run: discover the scenes of a directory, import them (or read their
// summaries from the cache), resolve each scene's environment, decide what each scene does not
// need, build the stage graph and bring every scene's publish up to date.
//
//   environment: --env > the scene's DomeLight (texture:file, intensity x 2^exposure, colour,
//                rotation from its transform) > DIR/heliograph.json > constant ambient
//   left out:    no environment -> no bake at all; no mesh that subdivides -> no Subdivide
//                (OpenSubdiv); every material fully metallic -> no irradiance pass (the bake
//                keeps a 1x1 irradiance cube nobody reads); no textures -> no decoding; no normal
//                maps -> no tangents; no direct light -> no shadow pass
//
// OUT is locked while a run writes it (a second run into it is refused, exit 2). Outputs of scenes
// that are no longer in DIR are stale: kept and listed (report.json "stale", index.html, plan),
// removed by --prune.
//
// --only SCENE[,SCENE...] restricts a run (or plan) to the named scenes, planned as a run of
// those scenes alone. Such runs share OUT with each other, each locking the scenes it writes
// (one scene written by two at once is refused); they publish OUT/<scene>/ but leave OUT's
// report.json and index.html, which describe every scene, to a run of the whole directory.
//
// Exit status: 0 when every scene published; 2 when some failed and every failure was bad input
// (InputError: a broken file, a missing texture); 1 when any failure was internal.
#pragma once

#include "pipeline/engine/progress.h"
#include "pipeline/gpu/device.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace heliograph::turntable {

struct TurntableOptions {
    std::filesystem::path dir = "examples/showroom";
    std::filesystem::path out = "renders";
    std::filesystem::path env;    // --env: overrides every scene's environment
    std::filesystem::path cache;  // empty: bake::defaultCacheDir()
    int jobs = 1;
    std::optional<std::uint32_t> frames;
    std::optional<std::uint32_t> startFrame;
    std::optional<std::string> size;  // "WxH"
    std::optional<std::string> complexity;
    std::optional<std::uint32_t> cubeSize;
    std::vector<std::string> only;  // --only: stems, paths relative to dir or file names; empty: every scene
    std::optional<std::string> video;  // mp4 | webm | gif | none
    std::optional<double> fps;
    std::optional<bool> thumbnails;
    std::string ocio, display, view;  // empty: heliograph.json's, then $OCIO / the built-in config
    bool prune = false;  // remove the stale outputs (of scenes no longer in DIR) from OUT
    bool plan = false;  // predict only: import what must be imported to decide, write nothing
    // --plan-all: plan every scene of dir, as a run of all of them does, and run and report only
    // the --only ones: their keys are the whole run's (a bake's settings depend on every scene it
    // lights: the irradiance pass is left out only when none of them reads it). Farm tasks.
    bool planAll = false;
    // --bakes-only: build only the selected scenes' environment bakes and BRDF table, publish
    // nothing (a farm's bake task).
    bool bakesOnly = false;
    // --asset-root (absolute; empty: heliograph.json's asset_root, else dir) and
    // --allow-outside-root: where every scene's layers, textures and buffers may resolve.
    std::vector<std::filesystem::path> assetRoots;
    bool allowOutsideRoot = false;
    gpu::DeviceOptions device;
    engine::Progress* progress = nullptr;
};

struct TurntableResult {
    nlohmann::json report;  // see report.json in README
    int exitStatus = 0;
};

TurntableResult runTurntables(const TurntableOptions& options);

// Human-readable text: `heliograph plan` and the summary after `heliograph run`.
std::string formatPlan(const nlohmann::json& report);
std::string formatSummary(const nlohmann::json& report);

}  // namespace heliograph::turntable
