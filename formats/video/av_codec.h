// The FFmpeg side of video.h, compiled into the video module (and linked directly by its tests).
// Everything throws std::runtime_error / std::invalid_argument on failure.
#pragma once

#include "formats/video/video.h"

namespace heliograph::video {

// Writes `path` (whatever its extension says) in s.format.
void encodeWithAv(const std::filesystem::path& path, const VideoSettings& s, const FrameSource& source);
DecodedVideo decodeWithAv(const std::filesystem::path& path);
// "FFmpeg 5.1.9-0+deb12u1, libavcodec 59.37.100, ...": what an encoded file's bytes depend on
// besides its frames and settings (part of the video artifact's key).
std::string avLibraryVersions();

}  // namespace heliograph::video
