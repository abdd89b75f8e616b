#include "stages/bake/lut_cache.h"

#include "formats/ktx2/ktx2_reader.h"
#include "pipeline/core/error.h"
#include "pipeline/core/hash.h"
#include "shaders/registry.h"
#include "stages/bake/bake_products.h"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace heliograph::bake {
namespace fs = std::filesystem;

fs::path defaultCacheDir() {
    if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return fs::path(x) / "heliograph";
    if (const char* h = std::getenv("HOME"); h && *h) return fs::path(h) / ".cache" / "heliograph";
    return fs::temp_directory_path() / "heliograph-cache";
}

std::string lutKey(const BakeSettings& s) {
    std::string text = fmt::format("brdf_lut v1 size={} samples={} method={} spirv={:016x}", s.lutSize, s.lutSamples,
                                   s.lutMethod == LutMethod::Quadrature ? "quadrature" : "sampled",
                                   shaders::spirvHash("bake/brdf_lut.comp"));
    return hashBytes({reinterpret_cast<const std::uint8_t*>(text.data()), text.size()});
}

LutLookup loadOrBakeLut(Baker& baker, const BakeSettings& settings, const fs::path& cacheDir) {
    LutLookup out;
    out.key = lutKey(settings);
    out.file = cacheDir / "brdf_lut" / (out.key + ".ktx2");
    std::error_code ec;
    if (fs::exists(out.file, ec)) {
        auto start = std::chrono::steady_clock::now();
        try {
            ktx2::Texture t = ktx2::readFile(out.file);
            if (t.vkFormat != 83 || t.width != settings.lutSize || t.height != settings.lutSize || t.faceCount != 1 ||
                t.levelCount != 1)
                throw InputError(out.file.string(), "cached BRDF LUT has the wrong shape");
            auto it = t.keyValues.find("heliograph.payloadHash");
            if (it == t.keyValues.end() || it->second != hashBytes(t.levels[0]))
                throw InputError(out.file.string(), "cached BRDF LUT payload does not match its hash");
            std::vector<std::uint16_t> rg(t.levels[0].size() / 2);
            std::memcpy(rg.data(), t.levels[0].data(), t.levels[0].size());
            out.lut = baker.uploadBrdfLut(rg, settings.lutSize);
            out.fromCache = true;
            out.timing = {"brdf_lut (cached)", 0.0,
                          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count()};
            return out;
        } catch (const InputError& e) {
            std::fprintf(stderr, "warning: %s; rebaking it\n", e.what());
        }
    }
    out.lut = baker.bakeBrdfLut(settings, &out.timing);
    HostTexture host = baker.readback(*out.lut);
    // Store the exact bytes uploaded, and their hash, so a later read can verify them.
    nlohmann::json params = {{"lut_size", settings.lutSize}, {"lut_samples", settings.lutSamples},
                             {"lut_method", settings.lutMethod == LutMethod::Quadrature ? "quadrature" : "sampled"}};
    writeLutKtx2(out.file, host, params);
    return out;
}

}  // namespace heliograph::bake
