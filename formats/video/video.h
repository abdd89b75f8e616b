// Turntable videos: a sequence of RGBA8 frames encoded in-process with FFmpeg's libraries
// (Debian's libavcodec / libavformat / libswscale), and decoded back for tests.
//
//   mp4:  H.264 (libx264), yuv420p, BT.709 matrix, limited range, CRF 18, `+faststart` (the moov
//         atom before the media data, so a browser plays it before it has downloaded it all)
//   webm: VP9 (libvpx-vp9), yuv420p, the same colour tags, constant quality (CRF 31)
//   gif:  one palette of up to 256 colours for the whole loop (median cut over every frame's
//         pixels, gif_palette.h), ordered dithering, looping forever
//
// Loops: a turntable's frame i of n turns by 360 i / n, so frame n would be frame 0; the video
// holds exactly the n frames, each shown for 1/fps, and loops without a repeated frame.
// Alpha is composited over black (neither H.264 yuv420p nor VP9 yuv420p carries it). 4:2:0 needs
// even sides: an odd width or height is padded by one repeated edge column or row.
//
// This header has no FFmpeg in it. The encoder lives in a module loaded on first use
// (video_module.h): linking libavcodec costs ~90 ms of CPU at process start (136 shared
// libraries). Debian's OpenImageIO links libavcodec itself; it is a module too (formats/image),
// so neither is loaded by a process that makes no video and reads no image.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace heliograph::video {

enum class VideoFormat { None, Mp4, Webm, Gif };

// "mp4" | "webm" | "gif" | "none"; std::invalid_argument otherwise.
VideoFormat parseVideoFormat(const std::string& name);
std::string formatName(VideoFormat f);  // "mp4", "webm", "gif", "none"
std::string fileName(VideoFormat f);    // "turntable.mp4", ...

struct VideoSettings {
    VideoFormat format = VideoFormat::Mp4;
    std::uint32_t width = 0, height = 0;  // of every frame
    std::uint32_t frames = 0;
    double fps = 24.0;  // 1 .. 240
};

// Frame i (0-based) as width * height * 4 bytes, RGBA8 sRGB, straight alpha, row 0 at the top.
// The GIF encoder asks for every frame twice (palette, then pixels); mp4 and webm once.
using FrameSource = std::function<std::vector<std::uint8_t>(std::uint32_t index)>;

struct DecodedVideo {
    std::string container;  // "mov,mp4,m4a,3gp,3g2,mj2", "matroska,webm", "gif"
    std::string codec;      // "h264", "vp9", "gif"
    std::string pixelFormat;
    std::uint32_t width = 0, height = 0;
    double fps = 0;             // the stream's average frame rate
    double durationSeconds = 0; // the container's duration
    std::vector<std::vector<std::uint8_t>> frames;  // RGBA8, as the decoder output converted back
};

}  // namespace heliograph::video
