// OpenUSD's testUsdImagingGLBasicDrawing as `heliograph render` arguments: which scene, through
// which camera, with which lights, at the baseline's 640x480. The tests' settings come from
// pxr/usdImaging/usdImagingGL/CMakeLists.txt:
//   MaterialXvsNative, DomeLight Zup/Yup: -lighting -sceneLights -complexity 1.3 -camera <path>
//   the other DomeLight scenes:           -lighting -sceneLights -complexity 1.3 -frameAll
//   PreviewSurface:                       -lighting -shading smooth -frameAll
//   BasicDrawing subdivTags:              -lighting -frameAll [-complexity 1.4 for Refined]
// -frameAll is the harness's own camera (60 degree vertical field of view, the world bounds'
// centre at the size of their diagonal in front of it); -lighting without -sceneLights is its
// one white directional light from (0, -0.5, 0.5) and its orange clear colour (1, 0.5, 0.1).
// Those we author into a wrapper layer that sublayers the scene.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace heliograph::storm {

struct StormCase {
    std::string name;      // test name, e.g. "nativeMetallic"
    std::string dir;       // under shared/assets/usd/openusd
    std::string scene;     // layer in dir
    std::string baseline;  // PNG in dir/baseline
    std::string camera;    // scene camera path; "" = the harness's -frameAll camera
    bool sceneLights = true;
    std::string complexity = "veryhigh";  // Storm's -complexity 1.3 (1.0 low .. 1.3 veryhigh)
    double meanTolerance = 0;             // worst channel's mean |difference|, 8-bit steps
    double p95Tolerance = 0;              // worst channel's 95th percentile, 8-bit steps
    std::string twin;                     // materialX scenes: the native twin's name
    // Textual replacements made in a copy of the scene (a twin whose document differs from the
    // MaterialX one it stands beside); such a case has no baseline of its own (baseline "").
    std::vector<std::pair<std::string, std::string>> edits;
};

// The cases whose baselines are in shared/ (MaterialXvsNative, DomeLight, PreviewSurface,
// BasicDrawing), with the tolerance each is held to. Scenes whose inputs are not there (a .tex
// dome) are left out, with the reason in the source.
const std::vector<StormCase>& stormCases();

// The arguments of `heliograph render` that reproduce the case's harness settings, writing one
// frame with its linear EXR under `out`. Writes the wrapper layer (and a black environment for
// scenes without scene lights) into `scratch` when the case needs them.
std::vector<std::string> renderArguments(const StormCase& c, const std::filesystem::path& openusd,
                                         const std::filesystem::path& out, const std::filesystem::path& scratch);

}  // namespace heliograph::storm
