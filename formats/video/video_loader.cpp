#include "formats/video/video_loader.h"

#include <stdexcept>

#include "formats/video/video_module.h"
#include "pipeline/core/module_loader.h"

namespace heliograph::video {
namespace fs = std::filesystem;

namespace {

const VideoModule& module() {
    static const VideoModule* m =
        moduleTable<VideoModule>("libheliograph_video.so", "heliograph_video_module", kVideoModuleAbi);
    if (!m) throw std::runtime_error("libheliograph_video.so is from another build of heliograph");
    return *m;
}

}  // namespace

void encodeVideo(const fs::path& path, const VideoSettings& s, const FrameSource& source) {
    const ModuleError error = module().encode(path, s, source);
    if (error.failed) throw std::runtime_error("encoding " + path.string() + ": " + error.message);
}

DecodedVideo decodeVideo(const fs::path& path) {
    DecodedVideo v;
    const ModuleError error = module().decode(path, v);
    if (error.failed) throw std::runtime_error("decoding " + path.string() + ": " + error.message);
    return v;
}

std::string videoLibraryVersions() { return module().versions(); }

}  // namespace heliograph::video
