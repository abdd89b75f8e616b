// The decoder behind video.h (tests, and checking what was written): libavformat demuxes,
// libavcodec decodes, libswscale converts each picture back to RGBA8 with the matrix and range
// the stream declares.
#include <fmt/format.h>

#include "formats/video/av_codec.h"
#include "formats/video/av_common.h"

namespace heliograph::video {
namespace {
using namespace detail;

int swsColorspace(AVColorSpace c) {
    switch (c) {
        case AVCOL_SPC_BT470BG:
        case AVCOL_SPC_SMPTE170M:
            return SWS_CS_ITU601;
        case AVCOL_SPC_FCC:
            return SWS_CS_FCC;
        case AVCOL_SPC_SMPTE240M:
            return SWS_CS_SMPTE240M;
        case AVCOL_SPC_BT2020_NCL:
        case AVCOL_SPC_BT2020_CL:
            return SWS_CS_BT2020;
        default:
            return SWS_CS_ITU709;
    }
}

std::vector<std::uint8_t> toRgba(const AVFrame* f) {
    Scaler sws;
    sws.p = sws_getContext(f->width, f->height, AVPixelFormat(f->format), f->width, f->height, AV_PIX_FMT_RGBA,
                           SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT, nullptr, nullptr, nullptr);
    if (!sws.p) throw std::runtime_error("sws_getContext failed for the decoded frames");
    const int* coefficients = sws_getCoefficients(swsColorspace(f->colorspace));
    const int fullRange = f->color_range == AVCOL_RANGE_JPEG ? 1 : 0;
    if (f->format != AV_PIX_FMT_PAL8 && f->format != AV_PIX_FMT_RGBA && f->format != AV_PIX_FMT_BGRA)
        sws_setColorspaceDetails(sws.p, coefficients, fullRange, coefficients, 1, 0, 1 << 16, 1 << 16);
    std::vector<std::uint8_t> rgba(std::size_t(f->width) * std::size_t(f->height) * 4);
    std::uint8_t* dst[1] = {rgba.data()};
    const int dstStride[1] = {f->width * 4};
    sws_scale(sws.p, f->data, f->linesize, 0, f->height, dst, dstStride);
    return rgba;
}

}  // namespace

DecodedVideo decodeWithAv(const std::filesystem::path& path) {
    av_log_set_level(AV_LOG_QUIET);
    InputContext in;
    check(avformat_open_input(&in.p, path.c_str(), nullptr, nullptr), "opening " + path.string());
    check(avformat_find_stream_info(in.p, nullptr), "reading the streams of " + path.string());
    const AVCodec* codec = nullptr;
    const int index = check(av_find_best_stream(in.p, AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0), "no video stream");
    AVStream* stream = in.p->streams[index];
    CodecContext cc;
    cc.p = avcodec_alloc_context3(codec);
    check(avcodec_parameters_to_context(cc.p, stream->codecpar), "avcodec_parameters_to_context");
    check(avcodec_open2(cc.p, codec, nullptr), "opening the decoder");

    DecodedVideo v;
    v.container = in.p->iformat->name;
    v.codec = codec->name;
    v.width = std::uint32_t(cc.p->width);
    v.height = std::uint32_t(cc.p->height);
    v.fps = av_q2d(stream->avg_frame_rate);
    v.durationSeconds = in.p->duration > 0 ? double(in.p->duration) / AV_TIME_BASE : 0.0;
    if (const char* name = av_get_pix_fmt_name(cc.p->pix_fmt)) v.pixelFormat = name;

    Packet pkt;
    Frame frame;
    auto drain = [&] {
        for (;;) {
            int r = avcodec_receive_frame(cc.p, frame.p);
            if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
            check(r, "decoding");
            v.frames.push_back(toRgba(frame.p));
            av_frame_unref(frame.p);
        }
    };
    while (av_read_frame(in.p, pkt.p) >= 0) {
        if (pkt.p->stream_index == index) {
            check(avcodec_send_packet(cc.p, pkt.p), "decoding");
            drain();
        }
        av_packet_unref(pkt.p);
    }
    check(avcodec_send_packet(cc.p, nullptr), "decoding");
    drain();
    return v;
}

}  // namespace heliograph::video
