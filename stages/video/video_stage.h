// EncodeVideo: a scene's turntable as one video file, an artifact like the frames. It reads the
// RenderScene artifact's frames/*.png (an artifact pin: the frames are files, not a value), so
// a change of format or frame rate re-encodes without rendering again, and its key holds the
// format, the frame rate and the FFmpeg libraries' versions besides the frames' key.
//
// Also the frame sources `heliograph render` encodes its staged PNGs with.
#pragma once

#include "formats/video/video.h"
#include "pipeline/engine/stage.h"

#include <filesystem>

namespace heliograph::videostage {

struct EncodedVideo {
    std::string file;                // "turntable.mp4"
    std::vector<std::uint8_t> bytes; // empty when loaded from the cache (consumers copy the file)
    nlohmann::json info;             // video.json: format, fps, frames, size, bytes, encoder
};

class EncodeVideoStage final : public engine::Stage {
public:
    EncodeVideoStage(video::VideoFormat format, double fps) : format_(format), fps_(fps) {}
    std::string name() const override { return "EncodeVideo"; }
    std::uint32_t version() const override { return 1; }
    std::vector<engine::PinSpec> inputPins() const override { return {engine::artifactPin("render")}; }
    const std::type_info& outputType() const override { return typeid(EncodedVideo); }
    void describe(engine::KeyBuilder& key) const override;
    engine::Value run(const engine::Inputs& in, engine::StageContext& ctx) const override;
    bool persistent() const override { return true; }
    void save(const engine::Value& v, engine::ArtifactWriter& out, engine::StageContext&) const override;
    engine::Value load(const engine::ArtifactReader& in, engine::StageContext&) const override;

private:
    video::VideoFormat format_;
    double fps_;
};

// PNG bytes -> RGBA8 (1..4 channels expanded; InputError naming `name` when it does not decode).
std::vector<std::uint8_t> decodePngRgba8(const std::vector<std::uint8_t>& png, const std::string& name,
                                         std::uint32_t& width, std::uint32_t& height);

// Encodes frames `count` PNG files named by `frameFile(i)` into `out` (written under a
// temporary name and renamed). Returns video.json's description.
nlohmann::json encodePngSequence(const std::filesystem::path& out, video::VideoFormat format, double fps,
                                 std::uint32_t count,
                                 const std::function<std::vector<std::uint8_t>(std::uint32_t)>& pngBytes);

}  // namespace heliograph::videostage
