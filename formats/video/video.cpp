#include "formats/video/video.h"

#include <stdexcept>

namespace heliograph::video {

VideoFormat parseVideoFormat(const std::string& name) {
    if (name == "mp4") return VideoFormat::Mp4;
    if (name == "webm") return VideoFormat::Webm;
    if (name == "gif") return VideoFormat::Gif;
    if (name == "none") return VideoFormat::None;
    throw std::invalid_argument("expected mp4, webm, gif or none, not '" + name + "'");
}

std::string formatName(VideoFormat f) {
    switch (f) {
        case VideoFormat::Mp4: return "mp4";
        case VideoFormat::Webm: return "webm";
        case VideoFormat::Gif: return "gif";
        default: return "none";
    }
}

std::string fileName(VideoFormat f) { return f == VideoFormat::None ? "" : "turntable." + formatName(f); }

}  // namespace heliograph::video
