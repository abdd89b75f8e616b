// The boundary between the heliograph binary and the video module (libheliograph_video.so),
// which alone links FFmpeg. The binary loads the module with dlopen on the first video it makes
// (video_loader.h) and calls through this table; both sides are built from this header in the
// same build, and `abi` guards against a stale module from another one.
#pragma once

#include "formats/video/video.h"
#include "pipeline/core/module_call.h"

namespace heliograph::video {

inline constexpr int kVideoModuleAbi = 2;

struct VideoModule {
    int abi = kVideoModuleAbi;
    // Each returns what it threw (module_call.h).
    ModuleError (*encode)(const std::filesystem::path& path, const VideoSettings& s, const FrameSource& source);
    ModuleError (*decode)(const std::filesystem::path& path, DecodedVideo& out);
    std::string (*versions)();
};

}  // namespace heliograph::video

// The module's one exported symbol.
extern "C" const heliograph::video::VideoModule* heliograph_video_module();
