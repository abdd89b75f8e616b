// heliograph bake: one environment (an HDR / EXR lat-long, or a procedural SkyLight) into the
// four IBL products, a manifest, and optionally EXR previews.
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <iostream>

#include "formats/image/latlong_loader.h"
#include "pipeline/cli/commands.h"
#include "pipeline/core/error.h"
#include "pipeline/core/hash.h"
#include "stages/bake/bake_products.h"
#include "stages/bake/baker.h"
#include "stages/bake/error_estimate.h"
#include "stages/bake/lut_cache.h"
#include "stages/bake/sky_params.h"

namespace heliograph::cli {
namespace fs = std::filesystem;

namespace {

struct BakeArgs {
    std::string source;
    std::string sky;
    std::string output;
    std::string preset = "default";
    std::string lutMethod;
    std::string prefilterMethod;
    std::string irradianceMethod;
    std::string cache;
    bool exr = false;
    bool json = false;
    bool noErrorEstimate = false;
    bake::BakeSettings s;
    GpuOptions gpu;
};

bake::LutMethod parseLutMethod(const std::string& m) {
    if (m == "sampled") return bake::LutMethod::Sampled;
    if (m == "quadrature") return bake::LutMethod::Quadrature;
    throw InputError("--lut-method", "must be 'sampled' or 'quadrature', not '" + m + "'");
}

}  // namespace

Command registerBake(CLI::App& app) {
    auto* cmd = app.add_subcommand("bake", "bake an HDR environment or a procedural sky into IBL textures (KTX2)");
    auto a = std::make_shared<BakeArgs>();
    cmd->add_option("source", a->source, "lat-long environment image (.hdr, .exr; 2:1)");
    cmd->add_option("--sky", a->sky,
                    "procedural SkyLight instead of an image: \"sun=ELEV,AZIM zenith=R,G,B horizon=R,G,B "
                    "ground=R,G,B size=DEG intensity=L color=R,G,B\"");
    cmd->add_option("-o,--output", a->output, "output directory (replaced atomically)")->required();
    cmd->add_option("--preset", a->preset, "default | seed (the seed's plain importance sampling, kept as baseline)")
        ->check(CLI::IsMember({"default", "seed"}));
    auto* cube =
        cmd->add_option("--cube-size", a->s.cubeSize, "cube face size (power of two; default: source height / 2)");
    auto* isize = cmd->add_option("--irradiance-size", a->s.irradianceSize, "irradiance face size (default 32)");
    auto* isamp =
        cmd->add_option("--irradiance-samples", a->s.irradianceSamples, "irradiance samples per texel (2048)");
    auto* samp = cmd->add_option("--samples", a->s.prefilterSamples, "GGX samples per prefiltered texel (1024)");
    auto* mips = cmd->add_option("--mips", a->s.mips, "prefiltered mip count (default: down to 16x16, at least 5)");
    auto* lsize = cmd->add_option("--lut-size", a->s.lutSize, "BRDF LUT size (512)");
    auto* lsamp = cmd->add_option("--lut-samples", a->s.lutSamples,
                                  "BRDF LUT samples per texel (sampled) or nodes per axis (quadrature)");
    cmd->add_option("--lut-method", a->lutMethod, "sampled | quadrature");
    cmd->add_option("--prefilter", a->prefilterMethod,
                    "sampled (filtered importance sampling; default) | hybrid (exact sums where roughness >= 0.5)")
        ->check(CLI::IsMember({"sampled", "hybrid"}));
    cmd->add_option("--irradiance", a->irradianceMethod,
                    "exact (sum over the 32^2 mip; default) | sampled | sh (3-band spherical harmonics, deringed)")
        ->check(CLI::IsMember({"exact", "sampled", "sh"}));
    auto* light = cmd->add_option("--light-texels", a->s.maxLightTexels,
                                  "bright texels summed exactly in sampled mips (default 1024; 0 = off)");
    auto* lobe = cmd->add_option("--lobe-texels", a->s.lobeTexels,
                                 "sampled mips are evaluated on the coarsest cube where the GGX lobe's half width "
                                 "spans this many texels, then interpolated (default 2; 0 = at full size)");
    auto* inten = cmd->add_option("--intensity", a->s.intensity, "radiance multiplier (1)");
    auto* rot = cmd->add_option("--rotate", a->s.rotateDegrees, "rotate the environment about the up axis, degrees");
    cmd->add_flag("--exr", a->exr, "also write lat-long EXR images of each product");
    cmd->add_flag("--json", a->json, "print the manifest (environment.json) to stdout");
    cmd->add_flag("--no-error-estimate", a->noErrorEstimate,
                  "skip measuring the products against an fp64 reference (saves ~0.1 s)");
    cmd->add_option("--cache", a->cache, "cache directory for the BRDF LUT (default $XDG_CACHE_HOME/heliograph)");
    addGpuOptions(*cmd, a->gpu);

    return [a, cube, isize, isamp, samp, mips, lsize, lsamp, inten, rot, light, lobe]() {
        if (a->source.empty() == a->sky.empty())
            throw InputError("bake", "give exactly one of an environment image or --sky PARAMS");
        // The preset sets the methods; explicit flags then override single values.
        bake::BakeSettings s = a->preset == "seed" ? bake::BakeSettings::seed() : bake::BakeSettings{};
        auto take = [](CLI::Option* o, auto& dst, auto value) {
            if (o->count()) dst = value;
        };
        take(cube, s.cubeSize, a->s.cubeSize);
        take(isize, s.irradianceSize, a->s.irradianceSize);
        take(isamp, s.irradianceSamples, a->s.irradianceSamples);
        take(samp, s.prefilterSamples, a->s.prefilterSamples);
        take(mips, s.mips, a->s.mips);
        take(lsize, s.lutSize, a->s.lutSize);
        take(lsamp, s.lutSamples, a->s.lutSamples);
        take(inten, s.intensity, a->s.intensity);
        take(rot, s.rotateDegrees, a->s.rotateDegrees);
        take(light, s.maxLightTexels, a->s.maxLightTexels);
        take(lobe, s.lobeTexels, a->s.lobeTexels);
        if (!a->prefilterMethod.empty())
            s.prefilterMethod =
                a->prefilterMethod == "hybrid" ? bake::PrefilterMethod::Hybrid : bake::PrefilterMethod::Sampled;
        if (!a->irradianceMethod.empty())
            s.irradianceMethod = a->irradianceMethod == "exact" ? bake::IrradianceMethod::Exact
                                 : a->irradianceMethod == "sh"  ? bake::IrradianceMethod::SphericalHarmonics
                                                                : bake::IrradianceMethod::Sampled;
        if (!a->lutMethod.empty()) {
            s.lutMethod = parseLutMethod(a->lutMethod);
            if (!lsamp->count()) s.lutSamples = bake::BakeSettings::defaultLutSamples(s.lutMethod);
        }
        if (s.cubeSize && (s.cubeSize & (s.cubeSize - 1)))
            throw InputError("--cube-size", fmt::format("{} is not a power of two", s.cubeSize));
        if (s.irradianceSize == 0 || s.irradianceSamples == 0 || s.prefilterSamples == 0 || s.lutSize == 0 ||
            s.lutSamples == 0)
            throw InputError("bake", "sizes and sample counts must be positive");
        if (!(s.intensity >= 0.0f)) throw InputError("--intensity", "must be a non-negative number");

        auto wallStart = std::chrono::steady_clock::now();
        bake::SourceInfo info;
        std::optional<image::LatLongImage> latlong;
        std::optional<bake::SkyParams> sky;
        if (!a->source.empty()) {
            latlong = image::loadLatLong(a->source);
            info.type = "latlong";
            info.path = fs::absolute(a->source).lexically_normal().string();
            info.contentHash = hashFile(a->source);
            info.width = latlong->image.width;
            info.height = latlong->image.height;
            const auto& r = latlong->repairs;
            info.repairs = bake::repairsJson(r);
            if (r.total())
                std::fprintf(
                    stderr,
                    "warning: %s: replaced %llu bad pixel values (NaN %llu, +Inf %llu, -Inf %llu, negative %llu)\n",
                    a->source.c_str(), (unsigned long long)r.total(), (unsigned long long)r.nan,
                    (unsigned long long)r.posInf, (unsigned long long)r.negInf, (unsigned long long)r.negative);
        } else {
            try {
                sky = bake::parseSkyParams(a->sky);
            } catch (const std::invalid_argument& e) {
                throw InputError("--sky", e.what());
            }
            info.type = "sky";
            info.skyParameters = sky->canonical();
        }

        auto device = gpu::Device::create({a->gpu.device, a->gpu.validation});
        auto pool = std::make_shared<gpu::TexturePool>(device);
        bake::Baker baker(device, pool);
        fs::path cacheDir = a->cache.empty() ? bake::defaultCacheDir() : fs::path(a->cache);
        bake::LutLookup lut = bake::loadOrBakeLut(baker, s, cacheDir);
        bake::BakeResult result = latlong ? baker.bakeLatLong(latlong->image.pixels.data(), latlong->image.width,
                                                              latlong->image.height, s, lut.lut, a->source)
                                          : baker.bakeSky(*sky, s, lut.lut);
        result.passes.push_back(lut.timing);
        if (sky) {
            info.width = 4 * result.plan.cubeSize;
            info.height = 2 * result.plan.cubeSize;
        }
        nlohmann::json extra = {
            {"brdf_lut_cache", {{"key", lut.key}, {"hit", lut.fromCache}, {"file", lut.file.string()}}}};
        if (!a->noErrorEstimate) {
            auto start = std::chrono::steady_clock::now();
            bake::HostTexture src = baker.readback(*result.source);
            bake::reference::LatLong ll{src.width, src.height, std::move(src.levels[0])};
            // A 256-wide reference: 1.4 degree pixels resolve even the r = 0.25 lobe (7 degrees) and
            // cost a quarter of a 512-wide one.
            auto errors = bake::estimateErrors(baker, result, s, ll, 48, 256);
            extra["error_estimate"] = bake::errorsJson(errors, 256);
            extra["error_estimate"]["wall_ms"] =
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        }
        nlohmann::json manifest = bake::writeBakeProducts(a->output, baker, result, s, info, {a->exr}, extra);
        double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
        if (a->json) {
            manifest["timings"]["total_wall_s"] = wall;
            std::cout << manifest.dump(2) << "\n";
        } else {
            std::cout << fmt::format("baked {} -> {} on {} in {:.2f} s (cube {}, {} prefiltered mips, LUT {})\n",
                                     a->source.empty() ? "SkyLight" : a->source, a->output, device->info().name, wall,
                                     result.plan.cubeSize, result.plan.prefilteredMips,
                                     lut.fromCache ? "from cache" : "baked");
            for (const auto& p : result.passes)
                std::cout << fmt::format("  {:<24} gpu {:8.1f} ms   wall {:8.1f} ms\n", p.name, p.gpuMs, p.wallMs);
            if (manifest.contains("error_estimate"))
                for (const auto& e : manifest["error_estimate"]["products"])
                    std::cout << fmt::format("  error {:<12} mip {} (r {:.2f})  mean {:.2f}%  max {:.2f}%\n",
                                             e["product"].get<std::string>(), e["mip"].get<int>(),
                                             e["roughness"].get<double>(), 100 * e["mean_relative"].get<double>(),
                                             100 * e["max_relative"].get<double>());
        }
        return gpuExitStatus(*device);
    };
}

}  // namespace heliograph::cli
