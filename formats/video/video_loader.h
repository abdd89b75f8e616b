// Making and reading videos from the heliograph binary: loads the video module
// (libheliograph_video.so, the only Heliograph code linked with FFmpeg) on first use
// (pipeline/core/module_loader.h); see video.h for why.
#pragma once

#include "formats/video/video.h"

namespace heliograph::video {

// Writes `path` in s.format; std::runtime_error when the module or FFmpeg fails.
void encodeVideo(const std::filesystem::path& path, const VideoSettings& s, const FrameSource& source);
DecodedVideo decodeVideo(const std::filesystem::path& path);
// The FFmpeg libraries' versions (part of a video artifact's key).
std::string videoLibraryVersions();

}  // namespace heliograph::video
