// The video module's entry point: the FFmpeg encoder and decoder behind a table of functions
// that catch every exception (nothing is thrown across the dlopen boundary).
#include "formats/video/video_module.h"

#include <fmt/format.h>

#include "formats/video/av_codec.h"
#include "formats/video/av_common.h"

namespace heliograph::video {
namespace {

ModuleError encode(const std::filesystem::path& path, const VideoSettings& s, const FrameSource& source) {
    return guarded([&] { encodeWithAv(path, s, source); });
}

ModuleError decode(const std::filesystem::path& path, DecodedVideo& out) {
    return guarded([&] { out = decodeWithAv(path); });
}

std::string versions() { return avLibraryVersions(); }

}  // namespace

std::string avLibraryVersions() {
    auto v = [](unsigned x) { return fmt::format("{}.{}.{}", x >> 16, (x >> 8) & 0xFF, x & 0xFF); };
    return fmt::format("FFmpeg {}, libavcodec {}, libavformat {}, libswscale {}, libavutil {}", av_version_info(),
                       v(avcodec_version()), v(avformat_version()), v(swscale_version()), v(avutil_version()));
}

}  // namespace heliograph::video

extern "C" __attribute__((visibility("default"))) const heliograph::video::VideoModule* heliograph_video_module() {
    static const heliograph::video::VideoModule table{heliograph::video::kVideoModuleAbi, heliograph::video::encode,
                                                      heliograph::video::decode, heliograph::video::versions};
    return &table;
}
