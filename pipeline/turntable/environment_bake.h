// `heliograph bake`: one environment as a graph of two nodes (LoadEnvironment or SkyLight, and
// BrdfLut) through the executor and the artifact cache that `run` uses, then its products
// written from those cache entries: environment.ktx2, irradiance.ktx2, prefiltered.ktx2
// (RGBA16F unless a value exceeds half range, then RGBA32F), brdf_lut.ktx2, environment.json and
// (exr) lat-long EXRs, replacing `out` atomically (only when it holds nothing but an earlier
// bake's files: publish/output_dir.h). Baking the same input twice bakes it once.
#pragma once

#include "pipeline/gpu/device.h"
#include "pipeline/turntable/turntable_config.h"
#include "stages/bake/bake_settings.h"
#include "stages/environment/environment_stages.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace heliograph::turntable {

struct EnvironmentBakeRequest {
    EnvironmentSpec environment;  // a File (absolute path) or a Sky (canonical parameters)
    bake::BakeSettings settings;  // intensity included: it scales the baked radiance
    std::uint32_t errorTexels = 48;  // 0: no error estimate
    bool exr = false;
    std::filesystem::path out;
    bool force = false;  // replace `out` even when it holds files Heliograph did not write there
    std::filesystem::path cache;  // empty: engine::defaultCacheDir()
    gpu::DeviceOptions device;
};

struct EnvironmentBake {
    nlohmann::json manifest;           // environment.json as written
    std::vector<std::string> warnings;  // from the bake (repaired pixels)
    bool fromCache = false;             // the environment's products were in the cache
    bool lutFromCache = false;
    std::shared_ptr<gpu::Device> device;  // null when everything came from the cache
};

EnvironmentBake bakeEnvironment(const EnvironmentBakeRequest& request);

}  // namespace heliograph::turntable
