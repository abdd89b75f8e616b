#include "formats/colour/texture_spaces.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "formats/colour/colour_loader.h"
#include "formats/colour/colour_space.h"
#include "formats/image/image_reader.h"
#include "formats/image/image_writers.h"
#include "pipeline/core/error.h"

namespace heliograph::colour {
namespace fs = std::filesystem;

namespace {

template <typename F>
void forEachTexture(scene::Scene& s, F&& f) {
    for (auto& m : s.materials)
        for (auto* t : {&m.baseColorTexture, &m.metallicTexture, &m.roughnessTexture, &m.normalTexture,
                        &m.occlusionTexture, &m.emissiveTexture})
            if (t->valid() && !t->colorSpace.empty()) f(*t);
}

image::FloatImage decode(const scene::TextureRef& t) {
    if (!t.bytes.empty()) {
        std::string ext = t.mimeType == "image/png"    ? ".png"
                          : t.mimeType == "image/jpeg" ? ".jpg"
                          : t.mimeType == "image/x-exr" ? ".exr"
                                                        : "";
        return image::readImageBytes(t.bytes, t.path.empty() ? "(embedded)" : t.path, ext);
    }
    return image::readImage(t.path);
}

// 1..4 channels -> RGBA (grey to RGB, opaque where there is no alpha).
std::vector<float> rgbaOf(const image::FloatImage& img) {
    const std::size_t n = std::size_t(img.width) * std::size_t(img.height);
    std::vector<float> rgba(4 * n);
    for (std::size_t i = 0; i < n; ++i) {
        const float* p = &img.pixels[i * std::size_t(img.channels)];
        float* q = &rgba[4 * i];
        const bool grey = img.channels <= 2;
        q[0] = p[0], q[1] = grey ? p[0] : p[1], q[2] = grey ? p[0] : p[2];
        q[3] = img.channels == 2 ? p[1] : img.channels == 4 ? p[3] : 1.0f;
    }
    return rgba;
}

}  // namespace

bool declaresColourSpace(const scene::Scene& scene) {
    bool any = false;
    forEachTexture(const_cast<scene::Scene&>(scene), [&](scene::TextureRef&) { any = true; });
    return any;
}

bool needsConversion(const scene::Scene& scene) {
    bool any = false;
    forEachTexture(const_cast<scene::Scene&>(scene), [&](scene::TextureRef& t) {
        any = any || texelDecode(t.colorSpace) == TexelDecode::Convert;
    });
    return any;
}

TextureSpaceReport resolveTextureSpaces(scene::Scene& scene, const fs::path& config) {
    TextureSpaceReport report;
    bool described = false;  // the config read (and the module loaded): later failures are the texture's
    std::map<std::string, std::vector<std::uint8_t>> converted;  // one conversion per image and space
    forEachTexture(scene, [&](scene::TextureRef& t) {
        const auto rule = texelDecode(t.colorSpace);
        if (!rule) return;
        if (*rule != TexelDecode::Convert) {
            t.srgb = *rule == TexelDecode::Srgb;
            return;
        }
        if (!described) describeConfig(config), described = true;
        const std::string key = t.path + "|" + std::to_string(t.bytes.size()) + "|" + t.colorSpace;
        auto it = converted.find(key);
        if (it == converted.end()) {
            image::FloatImage img;
            try {
                img = decode(t);
            } catch (const InputError&) {
                return;  // the renderer reports it and uses the factor
            }
            std::vector<float> rgba = rgbaOf(img);
            try {
                toRenderingSpace(config, t.colorSpace, rgba.data(), rgba.size() / 4);
            } catch (const std::runtime_error&) {
                report.warnings.push_back(fmt::format("texture {} declares colour space '{}', which {} does not "
                                                      "have; its texels are read as stored",
                                                      t.path, t.colorSpace,
                                                      config.empty() ? "the built-in config" : config.string()));
                t.srgb = false;
                return;
            }
            image::FloatImage out{img.width, img.height, 4, std::move(rgba)};
            it = converted.emplace(key, image::encodeExr(out, /*half=*/true)).first;
            ++report.converted;
        }
        t.bytes = it->second;
        t.mimeType = "image/x-exr";
        t.colorSpace = kRenderingSpace;
        t.srgb = false;
    });
    return report;
}

}  // namespace heliograph::colour
