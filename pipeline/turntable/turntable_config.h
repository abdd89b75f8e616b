// The settings of a turntable run: DIR/heliograph.json (defaults for the directory) overridden by
// command-line flags. heliograph.json (every key optional; an unknown key, a value of the wrong
// type or out of range is refused with the file, line:column and key):
//   {
//     "frames": 24, "start_frame": 1, "size": "512x512", "complexity": "low|medium|high|veryhigh",
//     "fps": 24,
//     "environment": {"file": "studio.hdr"} | {"sky": "sun=35,120 zenith=..."}   (+ "intensity": 1)
//     "key_light": "auto" | true | false,      auto: only for scenes with no light of their own
//                                              (a DomeLight included) and no environment here
//     "shadows": true,
//     "bake": {"cube_size": 256, "lut_size": 512, "lut_samples": 32, "irradiance_size": 32,
//              "irradiance_samples": 2048, "prefilter_samples": 1024, "mips": 0},
//     "render": {"msaa": 4, "exposure": 0, "tonemap": "neutral|aces|none",
//                "background": "environment|color|transparent", "ambient": [r, g, b],
//                "shading": "multiscatter|seed"},   seed: the seed's split sum, no energy compensation
//     "contact_sheet": {"columns": 6, "thumb_width": 160},  (default: ceil(sqrt(frames)), <= 256)
//     "video": "mp4|webm|gif|none",            turntable.<ext> per scene (default none)
//     "thumbnails": false,                     thumbnails/, cards/, <name>_thumbnail.usda (USD scenes)
//     "ocio": "config.ocio" | "builtin", "display": "sRGB", "view": "Neutral"   (formats/colour)
//     "asset_root": "../.." | ["..", "/studio/lib"]   where layers and textures may resolve
//                                              (relative to DIR; default DIR; --asset-root wins)
//   }
#pragma once

#include "formats/colour/display_transform.h"
#include "formats/video/video.h"
#include "stages/render/render_scene_stage.h"
#include "stages/bake/bake_settings.h"
#include "stages/render/turntable.h"

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace heliograph::turntable {

// Where a scene's light comes from, once resolved.
struct EnvironmentSpec {
    enum class Kind { None, File, Sky } kind = Kind::None;
    std::filesystem::path file;
    std::string sky;  // SkyParams text (canonical once resolved)
    float intensity = 1.0f;
    glm::vec3 color{1.0f};
    // A DomeLight without a (readable) texture: a constant ambient of `color`, white included.
    bool uniformDome = false;
    std::array<double, 9> rotation{1, 0, 0, 0, 1, 0, 0, 0, 1};  // row-major, dome -> world
    std::string origin;  // "--env", "DomeLight </World/Sky>", "heliograph.json"
};

struct TurntableConfig {
    std::uint32_t frames = 24, width = 512, height = 512;
    std::string complexity = "medium";
    int level = 1;  // subdivide::complexityLevel(complexity)
    double fps = 24.0;
    std::string keyLight = "auto";
    bool shadows = true;  // a shadow map where a distant or key light casts one
    EnvironmentSpec environment;  // the directory default
    bake::BakeSettings bake;
    render::RenderSettings render;
    render::ContactSheetLayout sheet;  // ceil(sqrt(frames)) columns, thumbnails at most 256 wide
    render::FrameFiles frameFiles{"frames/frame.####.png", 1};
    video::VideoFormat video = video::VideoFormat::None;  // EncodeVideo: turntable.mp4 | .webm | .gif
    bool thumbnails = false;  // RenderThumbnails, for USD scenes
    colour::DisplayRequest displayRequest;  // --ocio / --display / --view, or heliograph.json's
    colour::DisplayTransform display;       // what they name, once resolveDisplay() ran
    // heliograph.json's asset_root, absolute (empty: DIR); --asset-root replaces it.
    std::vector<std::filesystem::path> assetRoots;
};

// Resolves c.displayRequest against $OCIO into c.display (InputError naming the flag or config
// when the display or view does not exist). With the built-in config the views are the
// renderer's tone curves: a view named picks c.render.tonemap, else the tone mapper names it.
void resolveDisplay(TurntableConfig& c);

// The defaults `run` and `render` share (a turntable must not depend on the command that made
// it): the automatic cube size (source height / 2), the 512^2 BRDF LUT, 4x MSAA, PBR Neutral
// tone mapping, the key light rule "auto", frames named frame.####.png from frame 1. Only the
// frame count, the size and the complexity differ: 24 frames of 512^2 at medium for `run` (many
// scenes), 36 of 1024^2 at low for `render` (usdrecord's default complexity).
TurntableConfig turntableDefaults();

// Reads dir/heliograph.json when present (InputError naming the file and key when malformed).
TurntableConfig loadTurntableConfig(const std::filesystem::path& dir);

// The rules every command applies to the same option, before any work (InputError naming
// `where`: the flag, or heliograph.json and its key).
void checkFrames(std::uint32_t frames, const std::string& where);   // 1..100000
void checkCubeSize(std::uint32_t size, const std::string& where);   // a power of two, 8..16384
void checkFinite(double value, const std::string& where);           // not NaN, not infinite

// "512x512" -> (512, 512); InputError otherwise.
std::pair<std::uint32_t, std::uint32_t> parseSize(const std::string& text, const std::string& where);

}  // namespace heliograph::turntable
