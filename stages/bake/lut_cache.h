// The BRDF LUT depends on no scene: it is baked once per LUT parameters (size, samples, method,
// and the SPIR-V of the shader that computes it) and kept in the cache directory as KTX2.
// A cached file that fails to decode or whose payload hash does not match is rebuilt, never used.
#pragma once

#include "stages/bake/baker.h"

#include <filesystem>
#include <string>

namespace heliograph::bake {

// $XDG_CACHE_HOME/heliograph, else ~/.cache/heliograph.
std::filesystem::path defaultCacheDir();

// The key of a LUT bake: hex hash of its parameters and shader.
std::string lutKey(const BakeSettings& settings);

struct LutLookup {
    std::shared_ptr<const gpu::Texture> lut;
    bool fromCache = false;
    std::string key;
    std::filesystem::path file;
    PassTiming timing;
};

LutLookup loadOrBakeLut(Baker& baker, const BakeSettings& settings, const std::filesystem::path& cacheDir);

}  // namespace heliograph::bake
