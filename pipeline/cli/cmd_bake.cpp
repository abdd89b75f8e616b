// heliograph bake: one environment (an HDR / EXR lat-long, or a procedural SkyLight) into the
// four IBL products, a manifest, and optionally EXR previews: the options parsed and checked
// here, the work done by pipeline/turntable/environment_bake.h through the engine and its cache.
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <iostream>

#include "pipeline/cli/commands.h"
#include "pipeline/core/error.h"
#include "pipeline/turntable/environment_bake.h"
#include "pipeline/turntable/turntable_config.h"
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
    bool force = false;
    bake::BakeSettings s;
    GpuOptions gpu;
};

bake::LutMethod parseLutMethod(const std::string& m) {
    if (m == "sampled") return bake::LutMethod::Sampled;
    if (m == "quadrature") return bake::LutMethod::Quadrature;
    throw InputError("--lut-method", "must be 'sampled' or 'quadrature', not '" + m + "'");
}

// Why the cube has its size, when the device budget chose it, and what the host reduced the
// source to, when it did (the manifest's "plan").
std::string planNote(const nlohmann::json& manifest) {
    if (!manifest.contains("plan")) return "";
    const nlohmann::json& p = manifest["plan"];
    std::string note;
    if (p.value("cube_size_from", "") == "device budget")
        note += fmt::format(": the largest that fits the device budget of {:.0f} MiB", p.value("budget_mib", 0.0));
    if (p.value("source_reduction", 1u) > 1)
        note += fmt::format("; source reduced {}x on the host to {}x{}", p["source_reduction"].get<std::uint32_t>(),
                            p["baked_width"].get<std::uint32_t>(), p["baked_height"].get<std::uint32_t>());
    return note;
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
                    "hybrid (exact sums over a 32^2 mip where the mip is at most 16^2, filtered importance sampling "
                    "elsewhere; default) | sampled (filtered importance sampling at every mip)")
        ->check(CLI::IsMember({"sampled", "hybrid"}));
    cmd->add_option("--irradiance", a->irradianceMethod,
                    "exact (sum over every texel of the 16^2 mip; default) | sampled | sh (3-band spherical "
                    "harmonics, deringed)")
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
    cmd->add_option("--cache", a->cache, "artifact cache directory (default $XDG_CACHE_HOME/heliograph)");
    cmd->add_flag("--force", a->force, "replace the output directory even if it holds files Heliograph did not write");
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
        // The same rules as run's and render's for the same options (turntable_config.h).
        if (cube->count()) turntable::checkCubeSize(s.cubeSize, "--cube-size");
        if (s.irradianceSize == 0 || s.irradianceSamples == 0 || s.prefilterSamples == 0 || s.lutSize == 0 ||
            s.lutSamples == 0)
            throw InputError("bake", "sizes and sample counts must be positive");
        turntable::checkFinite(s.intensity, "--intensity");
        if (!(s.intensity >= 0.0f)) throw InputError("--intensity", "must be a non-negative number");
        turntable::checkFinite(s.rotateDegrees, "--rotate");
        turntable::checkFinite(s.lobeTexels, "--lobe-texels");
        if (s.lobeTexels < 0) throw InputError("--lobe-texels", "must not be negative");

        auto wallStart = std::chrono::steady_clock::now();
        turntable::EnvironmentBakeRequest rq;
        if (!a->source.empty()) {
            rq.environment.kind = turntable::EnvironmentSpec::Kind::File;
            rq.environment.file = fs::absolute(a->source).lexically_normal();
            std::error_code ec;
            if (!fs::is_regular_file(rq.environment.file, ec)) throw InputError(a->source, "no such file");
        } else {
            rq.environment.kind = turntable::EnvironmentSpec::Kind::Sky;
            try {
                rq.environment.sky = bake::parseSkyParams(a->sky).canonical();
            } catch (const std::invalid_argument& e) {
                throw InputError("--sky", e.what());
            }
        }
        rq.settings = s;
        rq.errorTexels = a->noErrorEstimate ? 0 : 48;
        rq.exr = a->exr;
        rq.out = a->output;
        rq.force = a->force;
        rq.cache = a->cache;
        rq.device = {a->gpu.device, a->gpu.validation};
        turntable::EnvironmentBake result = turntable::bakeEnvironment(rq);
        for (const auto& w : result.warnings) std::fprintf(stderr, "heliograph: warning: %s\n", w.c_str());
        nlohmann::json& manifest = result.manifest;
        const std::uint32_t mipsBaked = manifest["parameters"]["prefiltered_mips"].get<std::uint32_t>();
        if (mips->count() && s.mips != mipsBaked)
            std::fprintf(stderr, "heliograph: warning: --mips %u: more prefiltered levels than a %u^2 cube has; baked %u\n",
                         s.mips, manifest["parameters"]["cube_size"].get<std::uint32_t>(), mipsBaked);
        double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
        if (a->json) {
            manifest["timings"]["total_wall_s"] = wall;
            std::cout << manifest.dump(2) << "\n";
        } else {
            std::cout << fmt::format(
                "baked {} -> {} on {} in {:.2f} s (cube {}{}, {} prefiltered mips, LUT {}){}\n",
                a->source.empty() ? "SkyLight" : a->source, a->output, manifest["device"]["name"].get<std::string>(),
                wall, manifest["parameters"]["cube_size"].get<std::uint32_t>(), planNote(manifest),
                manifest["parameters"]["prefiltered_mips"].get<std::uint32_t>(),
                result.lutFromCache ? "from cache" : "baked", result.fromCache ? " (products from the cache)" : "");
            for (const auto& p : manifest["timings"]["passes"])
                std::cout << fmt::format("  {:<24} gpu {:8.1f} ms   wall {:8.1f} ms\n", p["pass"].get<std::string>(),
                                         p["gpu_ms"].get<double>(), p["wall_ms"].get<double>());
            if (manifest.contains("error_estimate"))
                for (const auto& e : manifest["error_estimate"]["products"])
                    std::cout << fmt::format("  error {:<12} mip {} (r {:.2f})  mean {:.2f}%  max {:.2f}%\n",
                                             e["product"].get<std::string>(), e["mip"].get<int>(),
                                             e["roughness"].get<double>(), 100 * e["mean_relative"].get<double>(),
                                             100 * e["max_relative"].get<double>());
        }
        return result.device ? gpuExitStatus(*result.device) : 0;
    };
}

}  // namespace heliograph::cli
