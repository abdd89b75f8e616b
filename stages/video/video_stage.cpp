#include "stages/video/video_stage.h"

#include <fmt/format.h>

#include <unistd.h>

#include <fstream>
#include <iterator>

extern "C" {
// Headers only (no library is linked here): the versions the module was built against, for keys
// that must not load FFmpeg to be computed.
#include <libavcodec/version.h>
#include <libavformat/version.h>
#include <libswscale/version.h>
}

#include "formats/image/image_reader.h"
#include "formats/video/video_loader.h"
#include "pipeline/core/atomic_file.h"
#include "pipeline/core/error.h"

namespace heliograph::videostage {
namespace fs = std::filesystem;
using engine::Value;
using nlohmann::json;

namespace {

std::vector<std::uint8_t> readAll(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace

std::vector<std::uint8_t> decodePngRgba8(const std::vector<std::uint8_t>& png, const std::string& name,
                                         std::uint32_t& width, std::uint32_t& height) {
    image::FloatImage img = image::readImageBytes(png, name, ".png");
    width = std::uint32_t(img.width), height = std::uint32_t(img.height);
    const std::size_t n = std::size_t(width) * height;
    std::vector<std::uint8_t> rgba(4 * n);
    auto q = [](float v) { return std::uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
    for (std::size_t i = 0; i < n; ++i) {
        const float* p = &img.pixels[i * std::size_t(img.channels)];
        const bool grey = img.channels <= 2;
        rgba[4 * i] = q(p[0]);
        rgba[4 * i + 1] = q(grey ? p[0] : p[1]);
        rgba[4 * i + 2] = q(grey ? p[0] : p[2]);
        rgba[4 * i + 3] = img.channels == 2 ? q(p[1]) : img.channels == 4 ? q(p[3]) : 255;
    }
    return rgba;
}

json encodePngSequence(const fs::path& out, video::VideoFormat format, double fps, std::uint32_t count,
                       const std::function<std::vector<std::uint8_t>(std::uint32_t)>& pngBytes) {
    if (count == 0) throw std::invalid_argument("no frames to encode");
    video::VideoSettings s;
    s.format = format;
    s.frames = count;
    s.fps = fps;
    decodePngRgba8(pngBytes(0), "frame 0", s.width, s.height);
    const fs::path temp = out.parent_path() / fmt::format(".{}.encoding", out.filename().string());
    fs::remove(temp);
    try {
        video::encodeVideo(temp, s, [&](std::uint32_t i) {
            std::uint32_t w = 0, h = 0;
            auto rgba = decodePngRgba8(pngBytes(i), fmt::format("frame {}", i), w, h);
            if (w != s.width || h != s.height)
                throw std::runtime_error(fmt::format("frame {} is {}x{}, frame 0 {}x{}", i, w, h, s.width, s.height));
            return rgba;
        });
        syncPath(temp);
        fs::rename(temp, out);
    } catch (...) {
        std::error_code ec;
        fs::remove(temp, ec);
        throw;
    }
    return {{"file", out.filename().string()},
            {"format", video::formatName(format)},
            {"fps", fps},
            {"frames", count},
            {"width", s.width},
            {"height", s.height},
            {"bytes", fs::file_size(out)}};
}

void EncodeVideoStage::describe(engine::KeyBuilder& key) const {
    key.add("format", video::formatName(format_))
        .add("fps", fps_)
        .add("ffmpeg", LIBAVCODEC_IDENT " " LIBAVFORMAT_IDENT " " LIBSWSCALE_IDENT);
}

Value EncodeVideoStage::run(const engine::Inputs& in, engine::StageContext&) const {
    const engine::ArtifactReader& render = *in.artifact(0);
    json info = json::parse(render.readText("render.json"));
    const std::uint32_t count = std::uint32_t(info["frames"].size());
    // Encoded to a scratch file (FFmpeg's mp4 muxer rewrites the file for +faststart), then kept
    // as bytes until save() writes the entry.
    const fs::path scratch = fs::temp_directory_path() /
                             fmt::format("heliograph-video-{}-{}-{}", render.key().substr(0, 16), video::formatName(format_), ::getpid());
    fs::create_directories(scratch);
    EncodedVideo v;
    v.file = video::fileName(format_);
    try {
        v.info = encodePngSequence(scratch / v.file, format_, fps_, count,
                                   [&](std::uint32_t i) { return render.read(info["frames"][i]["file"].get<std::string>()); });
        v.bytes = readAll(scratch / v.file);
    } catch (const std::exception&) {
        fs::remove_all(scratch);
        throw;
    }
    fs::remove_all(scratch);
    v.info["encoder"] = video::videoLibraryVersions();
    return Value::make<EncodedVideo>(std::move(v));
}

void EncodeVideoStage::save(const Value& v, engine::ArtifactWriter& out, engine::StageContext&) const {
    auto e = v.get<EncodedVideo>();
    out.write(e->file, e->bytes);
    out.write("video.json", e->info.dump(1) + "\n");
}

Value EncodeVideoStage::load(const engine::ArtifactReader& in, engine::StageContext&) const {
    EncodedVideo v;
    v.info = json::parse(in.readText("video.json"));
    v.file = v.info.value("file", "");
    return Value::make<EncodedVideo>(std::move(v));
}

}  // namespace heliograph::videostage
