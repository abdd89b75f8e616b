#include "stages/bake/bake_products.h"

#include <fmt/format.h>

#include <chrono>

#include "formats/image/image_writers.h"
#include "formats/ktx2/ktx2_writer.h"
#include "formats/ktx2/texel_packing.h"
#include "formats/ktx2/vk_format.h"
#include "pipeline/core/atomic_file.h"
#include "pipeline/core/hash.h"
#include "pipeline/core/version.h"
#include "stages/bake/host_cube.h"

namespace heliograph::bake {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr float kHalfMax = 65504.0f;

const char* formatName(std::uint32_t vk) {
    switch (vk) {
        case 97:
            return "R16G16B16A16_SFLOAT";
        case 109:
            return "R32G32B32A32_SFLOAT";
        case 83:
            return "R16G16_SFLOAT";
        default:
            return "unknown";
    }
}

ktx2::Texture toKtx2(const HostTexture& t, std::uint32_t vkFormat) {
    ktx2::Texture k;
    k.vkFormat = vkFormat;
    k.width = t.width;
    k.height = t.height;
    k.faceCount = t.faces;
    k.levelCount = t.mips;
    const bool half = vkFormat == 97 || vkFormat == 83;
    for (const auto& level : t.levels) k.levels.push_back(half ? ktx2::packHalf(level) : ktx2::packFloat(level));
    return k;
}

json writeCube(const fs::path& dir, const std::string& stem, const HostTexture& t, const WriteOptions& options,
               const std::string& role) {
    std::uint64_t nonFinite = 0;
    float maxv = maxValue(t, &nonFinite);
    std::uint32_t format = maxv > kHalfMax ? 109u : 97u;
    ktx2::Texture k = toKtx2(t, format);
    k.keyValues["heliograph.role"] = role;
    std::vector<std::uint8_t> bytes = ktx2::encode(k);
    writeFileAtomic(dir / (stem + ".ktx2"), bytes);
    json j = {{"file", stem + ".ktx2"}, {"format", formatName(format)},
              {"width", t.width},       {"height", t.height},
              {"faces", t.faces},       {"mips", t.mips},
              {"max_value", maxv},      {"non_finite", nonFinite},
              {"bytes", bytes.size()}};
    if (options.exr) {
        json exrs = json::array();
        for (std::uint32_t m = 0; m < t.mips; ++m) {
            // Lat-long at twice the face width per hemisphere keeps the cube's detail.
            std::uint32_t w = std::max(8u, 4 * t.mipSize(m));
            image::FloatImage img{int(w), int(w / 2), 3, cubeToLatLong(t, m, w)};
            std::string name = t.mips == 1 ? stem + ".exr" : fmt::format("{}_mip{}.exr", stem, m);
            image::writeExr(dir / name, img);
            exrs.push_back(name);
            if (role == "environment") break;  // its mips are box filters: mip 0 is the product
        }
        j["exr"] = exrs;
    }
    return j;
}

}  // namespace

json repairsJson(const image::PixelRepairs& r) {
    return {{"nan", r.nan}, {"pos_inf", r.posInf}, {"neg_inf", r.negInf}, {"negative", r.negative}};
}

std::uint32_t chooseRadianceFormat(const HostTexture& t) { return maxValue(t) > kHalfMax ? 109u : 97u; }

json settingsJson(const BakeSettings& s, const BakePlan& plan) {
    return {{"preset", s.preset},
            {"cube_size", plan.cubeSize},
            {"environment_mips", plan.envMips},
            {"equirect_subsamples", plan.subsamples},
            {"irradiance_size", s.irradianceSize},
            {"irradiance_samples", s.irradianceSamples},
            {"prefilter_samples", s.prefilterSamples},
            {"prefiltered_mips", plan.prefilteredMips},
            {"lut_size", s.lutSize},
            {"lut_samples", s.lutSamples},
            {"lut_method", s.lutMethod == LutMethod::Quadrature ? "quadrature" : "sampled"},
            {"filtered_importance_sampling", s.filteredImportanceSampling},
            {"irradiance_method", s.irradianceMethod == IrradianceMethod::Exact                ? "exact"
                                  : s.irradianceMethod == IrradianceMethod::SphericalHarmonics ? "sh"
                                                                                               : "sampled"},
            {"irradiance_source_size", s.irradianceSourceSize},
            {"prefilter_method", s.prefilterMethod == PrefilterMethod::Hybrid ? "hybrid" : "sampled"},
            {"exact_output_max", s.maxExactOutputSize},
            {"light_texels_max", s.maxLightTexels},
            {"light_source_size", s.lightSourceSize},
            {"light_threshold", s.lightThreshold},
            {"rotate_per_texel", s.rotatePerTexel},
            {"intensity", s.intensity},
            {"rotate_degrees", s.rotateDegrees}};
}

void writeLutKtx2(const fs::path& path, const HostTexture& lut, const json& parameters) {
    ktx2::Texture k = toKtx2(lut, 83u);
    k.keyValues["heliograph.role"] = "brdf_lut";
    k.keyValues["heliograph.parameters"] = parameters.dump();
    // Lets a reader (the LUT cache) verify the payload, not just that the file decodes.
    k.keyValues["heliograph.payloadHash"] = hashBytes(k.levels[0]);
    writeFileAtomic(path, ktx2::encode(k));
}

json deviceJson(const gpu::Device& device) {
    const auto& info = device.info();
    return {{"name", info.name}, {"type", info.type}, {"driver", info.driverName + " " + info.driverInfo}};
}

json writeBakeProducts(const fs::path& outDir, const Baker& baker, const BakeResult& result,
                       const BakeSettings& settings, const SourceInfo& source, const WriteOptions& options,
                       json extra) {
    const Environment& env = *result.environment;
    HostProducts host;
    host.environment = baker.readback(*env.env_cube);
    host.irradiance = baker.readback(*env.irradiance);
    host.prefiltered = baker.readback(*env.prefiltered);
    host.brdfLut = baker.readback(*env.brdf_lut);
    host.parameters = settingsJson(settings, result.plan);
    host.passes = result.passes;
    host.device = deviceJson(baker.device());
    return writeBakeProducts(outDir, host, source, options, std::move(extra));
}

json writeBakeProducts(const fs::path& outDir, const HostProducts& host, const SourceInfo& source,
                       const WriteOptions& options, json extra) {
    auto start = std::chrono::steady_clock::now();
    StagedDirectory staged(outDir);
    json products;
    products["environment"] = writeCube(staged.path(), "environment", host.environment, options, "environment");
    products["irradiance"] = writeCube(staged.path(), "irradiance", host.irradiance, options, "irradiance");
    products["prefiltered"] = writeCube(staged.path(), "prefiltered", host.prefiltered, options, "prefiltered");
    {
        const HostTexture& lut = host.brdfLut;
        writeLutKtx2(staged.path() / "brdf_lut.ktx2", lut, host.parameters);
        products["brdf_lut"] = {{"file", "brdf_lut.ktx2"},
                                {"format", "R16G16_SFLOAT"},
                                {"width", lut.width},
                                {"height", lut.height},
                                {"faces", 1},
                                {"mips", 1}};
        if (options.exr) {
            image::FloatImage img{int(lut.width), int(lut.height), 3, {}};
            img.pixels.resize(std::size_t(lut.width) * lut.height * 3);
            // Row 0 of the LUT is roughness ~0; the EXR keeps texel order (row 0 on top).
            for (std::size_t i = 0; i < std::size_t(lut.width) * lut.height; ++i) {
                img.pixels[3 * i] = lut.levels[0][2 * i];
                img.pixels[3 * i + 1] = lut.levels[0][2 * i + 1];
            }
            image::writeExr(staged.path() / "brdf_lut.exr", img);
            products["brdf_lut"]["exr"] = {"brdf_lut.exr"};
        }
    }
    json roughness = json::array();
    for (std::uint32_t m = 0; m < host.prefiltered.mips; ++m) roughness.push_back(mipRoughness(m, host.prefiltered.mips));

    json timings = json::array();
    double gpuTotal = 0, wallTotal = 0;
    for (const auto& p : host.passes) {
        timings.push_back({{"pass", p.name}, {"gpu_ms", p.gpuMs}, {"wall_ms", p.wallMs}});
        gpuTotal += p.gpuMs;
        wallTotal += p.wallMs;
    }
    json src = {{"type", source.type}};
    if (!source.path.empty()) src["path"] = source.path;
    if (!source.contentHash.empty()) src["content_hash"] = source.contentHash;
    if (source.width) src["width"] = source.width, src["height"] = source.height;
    if (!source.repairs.empty()) src["repairs"] = source.repairs;
    if (!source.skyParameters.empty()) src["sky"] = source.skyParameters;

    json manifest = {
        {"heliograph", kVersion},
        {"kind", "environment"},
        {"source", src},
        {"parameters", host.parameters},
        {"conventions",
         {{"cube_faces", "Vulkan layers 0..5 = +X -X +Y -Y +Z -Z"},
          {"latlong", "USD DomeLight / OpenEXR: image centre +Z, u=0.25 -> +X, top row +Y"},
          {"irradiance", "E/pi (pre-divided by pi: multiply by albedo directly)"},
          {"roughness_mapping", "prefiltered mip i holds GGX roughness i/(mips-1); alpha = roughness^2"},
          {"brdf_lut",
           "x = NdotV, y = roughness at texel centres (i+0.5)/size; R = scale, G = bias; GGX D, "
           "height-correlated Smith visibility, Schlick Fresnel"}}},
        {"roughness", roughness},
        {"products", products},
        {"device", host.device},
        {"timings", {{"passes", timings}, {"gpu_ms", gpuTotal}, {"bake_wall_ms", wallTotal}}}};
    for (auto& [k, v] : extra.items()) manifest[k] = v;
    // Everything this directory holds, so a later bake knows what it may replace.
    json files = json::array({"environment.json"});
    for (const auto& [name, product] : products.items()) {
        files.push_back(product["file"]);
        if (product.contains("exr"))
            for (const auto& e : product["exr"]) files.push_back(e);
    }
    manifest["files"] = files;
    manifest["timings"]["write_wall_ms"] =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    writeFileAtomic(staged.path() / "environment.json", manifest.dump(2) + "\n");
    staged.commit();
    return manifest;
}

}  // namespace heliograph::bake
