// Writing a bake to disk: the four products as KTX2 (and EXR on request) plus the
// environment.json manifest. The whole directory is staged under a temporary name and renamed
// into place, so a failed bake leaves no partial output and keeps any earlier result intact.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "formats/image/pixel_repair.h"
#include "stages/bake/baker.h"

namespace heliograph::bake {

struct SourceInfo {
    std::string type;  // "latlong" | "sky" | "texture"
    std::string path;  // file for latlong
    std::string contentHash;
    std::uint32_t width = 0, height = 0;
    nlohmann::json repairs = nlohmann::json::object();  // counts of repaired pixels
    std::string skyParameters;                          // canonical SkyParams for "sky"
};

// The manifest's source.repairs: how many values of each kind the loader replaced.
nlohmann::json repairsJson(const image::PixelRepairs& repairs);

struct WriteOptions {
    bool exr = false;  // also write lat-long EXR images of every product
};

// Chooses the KTX2 format for a float product: RGBA16F unless a value exceeds half range
// (65504), then RGBA32F so a bright sun neither saturates nor overflows.
std::uint32_t chooseRadianceFormat(const HostTexture& t);

nlohmann::json settingsJson(const BakeSettings& s, const BakePlan& plan);

// A bake's products on the host (read back from the GPU, or decoded from a cache entry) with
// what the manifest says about the bake that made them.
struct HostProducts {
    HostTexture environment, irradiance, prefiltered;
    HostTexture brdfLut;  // RG, 2 channels
    nlohmann::json parameters;  // settingsJson(settings, plan) of the bake
    std::vector<PassTiming> passes;
    nlohmann::json device;  // {name, type, driver} of the device that baked them
};

// Writes products + manifest into `outDir` (replacing it atomically). Returns the manifest.
nlohmann::json writeBakeProducts(const std::filesystem::path& outDir, const HostProducts& products,
                                 const SourceInfo& source, const WriteOptions& options,
                                 nlohmann::json extra = nlohmann::json::object());
// The same from a bake still on the GPU (reads its products back).
nlohmann::json writeBakeProducts(const std::filesystem::path& outDir, const Baker& baker, const BakeResult& result,
                                 const BakeSettings& settings, const SourceInfo& source, const WriteOptions& options,
                                 nlohmann::json extra = nlohmann::json::object());
// {name, type, driver} of a device, as manifests record it.
nlohmann::json deviceJson(const gpu::Device& device);

// The BRDF LUT as a KTX2 texture (R16G16_SFLOAT) and back.
void writeLutKtx2(const std::filesystem::path& path, const HostTexture& lut, const nlohmann::json& parameters);

}  // namespace heliograph::bake
