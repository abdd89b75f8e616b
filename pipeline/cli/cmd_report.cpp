// heliograph report: error against run time for every bake method and sample count.
#include <fmt/format.h>

#include <chrono>
#include <iostream>

#include "formats/image/latlong_loader.h"
#include "pipeline/cli/commands.h"
#include "pipeline/core/atomic_file.h"
#include "pipeline/core/error.h"
#include "stages/bake/baker.h"
#include "stages/report/render_report.h"
#include "stages/report/bake_report.h"
#include "stages/report/preset_comparison.h"

namespace heliograph::cli {
namespace fs = std::filesystem;

Command registerReport(CLI::App& app) {
    auto* cmd = app.add_subcommand("report",
                                   "measure each bake pass's error against its run time for every method "
                                   "and sample count; writes report.md, report.json and PNG plots");
    struct Args {
        std::vector<std::string> envs;
        std::string out = "report";
        bool quick = false;
        bool compareSeed = false;
        bool render = false;
        std::uint32_t runs = 5;
        std::uint32_t cubeSize = 0;
        std::uint32_t upsample = 1;
        std::uint32_t errorTexels = 64;
        GpuOptions gpu;
    };
    auto a = std::make_shared<Args>();
    cmd->add_option("--env", a->envs, "lat-long HDR / EXR environments (default: synthetic sun and gradient)");
    cmd->add_option("-o,--output", a->out, "output directory (default ./report)");
    cmd->add_flag("--quick", a->quick, "one small environment and fewer points (under a minute on lavapipe)");
    cmd->add_flag("--compare-seed", a->compareSeed,
                  "instead: the default bake and --preset seed side by side on the first --env (full-set wall time, "
                  "per-pass GPU time, error per mip, load average), writing comparison.md and comparison.json");
    cmd->add_flag("--render", a->render,
                  "instead: the renderer's IBL against an exact sphere reference (brute force over the environment) "
                  "per roughness x metallic x NdotV band, for --shading seed and the default, against frame time; "
                  "writes render_report.md and render_report.json");
    cmd->add_option("--runs", a->runs, "--compare-seed: timed runs per preset, interleaved, after a warm-up (5)");
    cmd->add_option("--cube-size", a->cubeSize, "--compare-seed: cube face size (default: source height / 2)");
    cmd->add_option("--upsample", a->upsample,
                    "--compare-seed: repeat each source pixel N x N first (e.g. 2: a 1024x512 HDR as 2048x1024)")
        ->check(CLI::Range(1u, 8u));
    cmd->add_option("--error-texels", a->errorTexels, "--compare-seed: texels per product in the error estimate (64)")
        ->check(CLI::Range(1u, 100000u));
    addGpuOptions(*cmd, a->gpu);
    return [a]() {
        auto start = std::chrono::steady_clock::now();
        std::vector<report::NamedEnvironment> envs;
        for (const auto& e : a->envs) {
            image::LatLongImage img = image::loadLatLong(e);
            envs.push_back(
                {fs::path(e).stem().string(),
                 {std::uint32_t(img.image.width), std::uint32_t(img.image.height), std::move(img.image.pixels)}});
        }
        if (envs.empty()) envs = report::syntheticEnvironments(a->quick);
        if (a->render) {
            if (envs.empty() || a->envs.empty())
                throw InputError("--render", "needs at least one --env (a lat-long HDR or EXR)");
            auto device = gpu::Device::create({a->gpu.device, a->gpu.validation});
            auto pool = std::make_shared<gpu::TexturePool>(device);
            bake::Baker baker(device, pool);
            std::vector<std::pair<std::string, bake::reference::LatLong>> named;
            for (auto& e : envs) named.emplace_back(e.name, std::move(e.image));
            report::RenderReportOptions options;
            options.out = a->out;
            if (a->quick) options.roughnesses = {0.3, 0.9};
            report::runRenderReport(device, pool, baker, named, options);
            std::cout << fmt::format("wrote {}/render_report.md and render_report.json\n", a->out);
            return gpuExitStatus(*device);
        }
        if (a->compareSeed) {
            if (a->cubeSize && (a->cubeSize & (a->cubeSize - 1)))
                throw InputError("--cube-size", fmt::format("{} is not a power of two", a->cubeSize));
            report::NamedEnvironment& env = envs.front();
            if (a->upsample > 1) env.image = report::upsampleNearest(env.image, a->upsample);
            std::vector<report::NamedSettings> configs{{"default", bake::BakeSettings{}},
                                                       {"seed", bake::BakeSettings::seed()}};
            for (auto& c : configs) c.settings.cubeSize = a->cubeSize;
            auto device = gpu::Device::create({a->gpu.device, a->gpu.validation});
            auto pool = std::make_shared<gpu::TexturePool>(device);
            bake::Baker baker(device, pool);
            report::ComparisonOptions options;
            options.runs = a->runs;
            options.errorTexels = a->errorTexels;
            std::string name = a->upsample > 1 ? fmt::format("{} upsampled {}x", env.name, a->upsample) : env.name;
            auto doc = report::comparePresets(baker, env.image, name, configs, options,
                                              [](const std::string& line) { std::cerr << "  " << line << "\n"; });
            std::string md = report::comparisonMarkdown(doc);
            fs::create_directories(a->out);
            writeFileAtomic(fs::path(a->out) / "comparison.md", md);
            writeFileAtomic(fs::path(a->out) / "comparison.json", doc.dump(2) + "\n");
            std::cout << md;
            return gpuExitStatus(*device);
        }
        if (a->quick && envs.size() > 1) envs.resize(1);
        auto device = gpu::Device::create({a->gpu.device, a->gpu.validation});
        auto pool = std::make_shared<gpu::TexturePool>(device);
        bake::Baker baker(device, pool);
        auto doc = report::runReport(baker, envs, {a->quick, a->out},
                                     [](const std::string& line) { std::cerr << "  " << line << "\n"; });
        double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::cout << fmt::format("wrote {}/report.md, report.json and {} plots ({} points) in {:.1f} s on {}\n", a->out,
                                 doc["plots"].size(), doc["points"].size(), s, device->info().name);
        return 0;
    };
}

}  // namespace heliograph::cli
