// FFmpeg handles with owners, and errors as exceptions. Internal to formats/video (the module).
#pragma once

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <stdexcept>
#include <string>

namespace heliograph::video::detail {

inline std::string avError(int code) {
    char text[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(code, text, sizeof text);
    return text;
}

// FFmpeg returns negative AVERROR codes; `what` names the call for the message.
inline int check(int result, const std::string& what) {
    if (result < 0) throw std::runtime_error(what + ": " + avError(result));
    return result;
}

struct CodecContext {
    AVCodecContext* p = nullptr;
    ~CodecContext() { avcodec_free_context(&p); }
};
struct Frame {
    AVFrame* p = av_frame_alloc();
    ~Frame() { av_frame_free(&p); }
};
struct Packet {
    AVPacket* p = av_packet_alloc();
    ~Packet() { av_packet_free(&p); }
};
struct Scaler {
    SwsContext* p = nullptr;
    ~Scaler() { sws_freeContext(p); }
};
struct Dictionary {
    AVDictionary* p = nullptr;
    ~Dictionary() { av_dict_free(&p); }
    void set(const char* key, const std::string& value) { av_dict_set(&p, key, value.c_str(), 0); }
};
struct OutputContext {
    AVFormatContext* p = nullptr;
    ~OutputContext() {
        if (!p) return;
        if (p->pb && !(p->oformat->flags & AVFMT_NOFILE)) avio_closep(&p->pb);
        avformat_free_context(p);
    }
};
struct InputContext {
    AVFormatContext* p = nullptr;
    ~InputContext() { avformat_close_input(&p); }
};

}  // namespace heliograph::video::detail
