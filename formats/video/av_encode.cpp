// The encoder behind video.h (runs inside the video module): RGBA8 frames -> libswscale ->
// libavcodec -> libavformat, to a file.
#include "formats/video/av_codec.h"

#include <fmt/format.h>

#include <cmath>
#include <cstring>

#include "formats/video/av_common.h"
#include "formats/video/gif_palette.h"

namespace heliograph::video {
namespace {
using namespace detail;

// RGBA (straight alpha) over black, as RGB24, padded to padW x padH by repeating the last column
// and row (4:2:0 needs even sides).
std::vector<std::uint8_t> overBlack(const std::vector<std::uint8_t>& rgba, std::uint32_t w, std::uint32_t h,
                                    std::uint32_t padW, std::uint32_t padH) {
    std::vector<std::uint8_t> rgb(std::size_t(padW) * padH * 3);
    for (std::uint32_t y = 0; y < padH; ++y)
        for (std::uint32_t x = 0; x < padW; ++x) {
            const std::uint8_t* p = &rgba[(std::size_t(std::min(y, h - 1)) * w + std::min(x, w - 1)) * 4];
            std::uint8_t* q = &rgb[(std::size_t(y) * padW + x) * 3];
            for (int c = 0; c < 3; ++c) q[c] = std::uint8_t((p[c] * p[3] + 127) / 255);
        }
    return rgb;
}

// GIF delays are centiseconds: frame i starts at round(100 i / fps), so 24 fps alternates 4 and
// 5 cs and keeps 24 frames a second on average instead of drifting to 25.
std::int64_t gifPts(double fps, std::uint32_t i) { return std::llround(100.0 * double(i) / fps); }

struct Encoder {
    const VideoSettings& s;
    const std::filesystem::path& path;
    OutputContext out;
    CodecContext cc;
    AVStream* stream = nullptr;
    std::uint32_t padW = 0, padH = 0;
    std::uint32_t packets = 0;

    void open();
    void send(AVFrame* frame);  // nullptr flushes
    void encodeYuv(const FrameSource& source);
    void encodeGif(const FrameSource& source);
};

void Encoder::open() {
    const bool gif = s.format == VideoFormat::Gif;
    const char* muxer = s.format == VideoFormat::Mp4 ? "mp4" : s.format == VideoFormat::Webm ? "webm" : "gif";
    const AVCodec* codec = s.format == VideoFormat::Mp4    ? avcodec_find_encoder_by_name("libx264")
                           : s.format == VideoFormat::Webm ? avcodec_find_encoder_by_name("libvpx-vp9")
                                                           : avcodec_find_encoder(AV_CODEC_ID_GIF);
    if (!codec) throw std::runtime_error(fmt::format("this libavcodec has no {} encoder", muxer));
    check(avformat_alloc_output_context2(&out.p, nullptr, muxer, path.c_str()), "avformat_alloc_output_context2");
    out.p->flags |= AVFMT_FLAG_BITEXACT;  // no library version strings: the same frames, the same bytes
    stream = avformat_new_stream(out.p, nullptr);
    cc.p = avcodec_alloc_context3(codec);
    if (!stream || !cc.p) throw std::runtime_error("out of memory");
    padW = gif ? s.width : s.width + (s.width & 1);
    padH = gif ? s.height : s.height + (s.height & 1);
    cc.p->width = int(padW);
    cc.p->height = int(padH);
    cc.p->pix_fmt = gif ? AV_PIX_FMT_PAL8 : AV_PIX_FMT_YUV420P;
    cc.p->flags |= AV_CODEC_FLAG_BITEXACT;
    const AVRational rate = av_d2q(s.fps, 100000);
    cc.p->framerate = rate;
    cc.p->time_base = gif ? AVRational{1, 100} : av_inv_q(rate);
    if (!gif) {
        cc.p->color_primaries = AVCOL_PRI_BT709;
        cc.p->color_trc = AVCOL_TRC_IEC61966_2_1;  // the frames are sRGB-encoded
        cc.p->colorspace = AVCOL_SPC_BT709;
        cc.p->color_range = AVCOL_RANGE_MPEG;
        cc.p->gop_size = int(std::max(1u, s.frames));  // one key frame: short loops need no more
    }
    if (out.p->oformat->flags & AVFMT_GLOBALHEADER) cc.p->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    Dictionary opts;
    if (s.format == VideoFormat::Mp4) {
        opts.set("preset", "medium");
        opts.set("crf", "18");  // visually lossless for 8-bit sRGB frames
    } else if (s.format == VideoFormat::Webm) {
        cc.p->bit_rate = 0;  // constant quality
        opts.set("crf", "31");
        opts.set("deadline", "good");
        opts.set("cpu-used", "4");
        opts.set("row-mt", "1");
    }
    check(avcodec_open2(cc.p, codec, &opts.p), fmt::format("opening the {} encoder", codec->name));
    check(avcodec_parameters_from_context(stream->codecpar, cc.p), "avcodec_parameters_from_context");
    stream->time_base = cc.p->time_base;
    stream->avg_frame_rate = rate;
    check(avio_open(&out.p->pb, path.c_str(), AVIO_FLAG_WRITE), "opening " + path.string());
    Dictionary muxOpts;
    if (s.format == VideoFormat::Mp4) muxOpts.set("movflags", "+faststart");
    if (gif) muxOpts.set("loop", "0");  // forever
    check(avformat_write_header(out.p, &muxOpts.p), "writing the header");
}

void Encoder::send(AVFrame* frame) {
    check(avcodec_send_frame(cc.p, frame), "encoding a frame");
    Packet pkt;
    for (;;) {
        int r = avcodec_receive_packet(cc.p, pkt.p);
        if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
        check(r, "encoding a frame");
        // Each frame lasts one frame time, the last one too, so the loop's seam is one frame long.
        // (GIF packets leave the encoder in frame order; their pts are centiseconds.)
        if (s.format == VideoFormat::Gif) pkt.p->duration = gifPts(s.fps, packets + 1) - pkt.p->pts;
        else if (pkt.p->duration == 0) pkt.p->duration = 1;
        ++packets;
        av_packet_rescale_ts(pkt.p, cc.p->time_base, stream->time_base);
        pkt.p->stream_index = stream->index;
        check(av_interleaved_write_frame(out.p, pkt.p), "writing a packet");
    }
}

std::vector<std::uint8_t> frameOf(const FrameSource& source, const VideoSettings& s, std::uint32_t i) {
    std::vector<std::uint8_t> rgba = source(i);
    if (rgba.size() != std::size_t(s.width) * s.height * 4)
        throw std::invalid_argument(fmt::format("frame {} has {} bytes, not {}x{}x4", i, rgba.size(), s.width, s.height));
    return rgba;
}

void Encoder::encodeYuv(const FrameSource& source) {
    Scaler sws;
    sws.p = sws_getContext(int(padW), int(padH), AV_PIX_FMT_RGB24, int(padW), int(padH), AV_PIX_FMT_YUV420P,
                           SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT, nullptr, nullptr, nullptr);
    if (!sws.p) throw std::runtime_error("sws_getContext failed");
    const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
    sws_setColorspaceDetails(sws.p, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);  // full-range RGB -> limited YUV
    for (std::uint32_t i = 0; i < s.frames; ++i) {
        std::vector<std::uint8_t> rgb = overBlack(frameOf(source, s, i), s.width, s.height, padW, padH);
        Frame f;
        f.p->format = AV_PIX_FMT_YUV420P;
        f.p->width = int(padW);
        f.p->height = int(padH);
        check(av_frame_get_buffer(f.p, 0), "av_frame_get_buffer");
        const std::uint8_t* src[1] = {rgb.data()};
        const int srcStride[1] = {int(padW * 3)};
        sws_scale(sws.p, src, srcStride, 0, int(padH), f.p->data, f.p->linesize);
        f.p->pts = i;
        f.p->color_primaries = cc.p->color_primaries;
        f.p->color_trc = cc.p->color_trc;
        f.p->colorspace = cc.p->colorspace;
        f.p->color_range = cc.p->color_range;
        send(f.p);
    }
    send(nullptr);
}

void Encoder::encodeGif(const FrameSource& source) {
    PaletteBuilder histogram;
    for (std::uint32_t i = 0; i < s.frames; ++i) {
        std::vector<std::uint8_t> rgb = overBlack(frameOf(source, s, i), s.width, s.height, s.width, s.height);
        histogram.add(rgb.data(), rgb.size() / 3);
    }
    PaletteMapper mapper(histogram.build(256));
    for (std::uint32_t i = 0; i < s.frames; ++i) {
        std::vector<std::uint8_t> rgb = overBlack(frameOf(source, s, i), s.width, s.height, s.width, s.height);
        std::vector<std::uint8_t> indices = mapper.map(rgb.data(), int(s.width), int(s.height));
        Frame f;
        f.p->format = AV_PIX_FMT_PAL8;
        f.p->width = int(s.width);
        f.p->height = int(s.height);
        check(av_frame_get_buffer(f.p, 0), "av_frame_get_buffer");
        for (std::uint32_t y = 0; y < s.height; ++y)
            std::memcpy(f.p->data[0] + std::ptrdiff_t(y) * f.p->linesize[0], &indices[std::size_t(y) * s.width],
                        s.width);
        auto* pal = reinterpret_cast<std::uint32_t*>(f.p->data[1]);
        const auto& colors = mapper.palette().colors;
        for (std::size_t k = 0; k < 256; ++k) {
            const auto& c = colors[std::min(k, colors.size() - 1)];
            pal[k] = 0xFF000000u | std::uint32_t(c[0]) << 16 | std::uint32_t(c[1]) << 8 | c[2];
        }
        f.p->pts = gifPts(s.fps, i);
        send(f.p);
    }
    send(nullptr);
}

}  // namespace

void encodeWithAv(const std::filesystem::path& path, const VideoSettings& s, const FrameSource& source) {
    if (s.format == VideoFormat::None) throw std::invalid_argument("no video format");
    if (s.width == 0 || s.height == 0 || s.frames == 0) throw std::invalid_argument("empty video");
    if (!(s.fps >= 1.0 && s.fps <= 240.0)) throw std::invalid_argument(fmt::format("fps {} is not in 1..240", s.fps));
    av_log_set_level(AV_LOG_QUIET);  // failures come back as exceptions, not stderr lines
    Encoder e{s, path, {}, {}, nullptr, 0, 0, 0};
    e.open();
    if (s.format == VideoFormat::Gif) e.encodeGif(source);
    else e.encodeYuv(source);
    check(av_write_trailer(e.out.p), "writing the trailer");
}

}  // namespace heliograph::video
