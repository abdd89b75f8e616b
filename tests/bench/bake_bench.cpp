// Bake benchmark (not a test): the full set of products from a lat-long, run several times,
// reporting the median and spread of each pass's GPU time and of the whole bake's wall time.
// Links only the bake (Vulkan loader, libstdc++, fmt, xxhash, Imath), so it runs on the GPU
// machine too. Input: a raw float file written by `bake_bench --dump IN.hdr OUT.rgba32f`
// elsewhere, or the built-in synthetic sun environment.
//   bake_bench [--input FILE.rgba32f | --synthetic WIDTH] [--runs 5] [--cube N] [--preset seed]
//   bake_bench --check   issue 22's bake checks on this device (the GPU machine has no test
//                        binaries): every LUT finite, the default LUT against the fp64
//                        reference, and a 1e5 sun's horizon ring against the fp64 sum; exit 1
//                        when a bound fails.
#include "stages/bake/baker.h"
#include "stages/bake/brdf_reference.h"
#include "stages/bake/cube_math.h"
#include "stages/bake/error_estimate.h"
#include "stages/bake/reference.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <numbers>
#include <string>
#include <vector>

using namespace heliograph;

namespace {

struct Image {
    std::uint32_t width = 0, height = 0;
    std::vector<float> rgba;
};

Image readRaw(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    Image img;
    in.read(reinterpret_cast<char*>(&img.width), 4);
    in.read(reinterpret_cast<char*>(&img.height), 4);
    img.rgba.resize(std::size_t(img.width) * img.height * 4);
    in.read(reinterpret_cast<char*>(img.rgba.data()), img.rgba.size() * 4);
    if (!in) throw std::runtime_error("cannot read " + path);
    return img;
}

Image synthetic(std::uint32_t width) {
    Image img{width, width / 2, std::vector<float>(std::size_t(width) * (width / 2) * 4, 1.0f)};
    const double sx = 0.4, sy = 0.6, sz = -0.5, sn = std::sqrt(sx * sx + sy * sy + sz * sz);
    for (std::uint32_t y = 0; y < img.height; ++y)
        for (std::uint32_t x = 0; x < width; ++x) {
            double phi = 2 * std::numbers::pi * (x + 0.5) / width - std::numbers::pi / 2,
                   theta = std::numbers::pi * (y + 0.5) / img.height;
            double dx = std::sin(theta) * std::cos(phi), dy = std::cos(theta), dz = std::sin(theta) * std::sin(phi);
            double sky = dy > 0 ? 0.2 + 0.6 * dy : 0.05;
            double v = sky + ((dx * sx + dy * sy + dz * sz) / sn > std::cos(0.01) ? 1e5 : 0.0);
            float* p = &img.rgba[(std::size_t(y) * width + x) * 4];
            p[0] = float(0.9 * v), p[1] = float(v), p[2] = float(1.1 * v);
        }
    return img;
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : (v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]));
}

// The checks of brdf_lut_test and horizon_accuracy_test that need no image files.
int runChecks(bake::Baker& baker) {
    int failures = 0;
    auto check = [&](bool ok, const std::string& what) {
        std::printf("%s %s\n", ok ? "PASS" : "FAIL", what.c_str());
        failures += !ok;
    };
    for (auto m : {bake::LutMethod::Quadrature, bake::LutMethod::Sampled})
        for (std::uint32_t size : {16u, 100u, 512u, 1024u}) {
            bake::BakeSettings s;
            s.lutMethod = m;
            s.lutSize = size;
            s.lutSamples = bake::BakeSettings::defaultLutSamples(m);
            bake::HostTexture h = baker.readback(*baker.bakeBrdfLut(s, nullptr));
            std::size_t bad = 0;
            for (float v : h.levels[0]) bad += !std::isfinite(v);
            check(bad == 0, fmt::format("LUT {} {}^2: {} non-finite texels", m == bake::LutMethod::Quadrature ? "quadrature" : "sampled", size, bad));
        }
    {
        bake::BakeSettings s;
        bake::HostTexture h = baker.readback(*baker.bakeBrdfLut(s, nullptr));
        double worst = 0;
        for (std::uint32_t j = 0; j < 32; ++j)
            for (std::uint32_t i = 0; i < 32; ++i) {
                std::uint32_t x = i * (h.width - 1) / 31, y = j * (h.width - 1) / 31;
                glm::dvec2 ref = bake::lutReferenceFp64((x + 0.5) / h.width, (y + 0.5) / h.width);
                const float* p = h.levels[0].data() + (std::size_t(y) * h.width + x) * 2;
                worst = std::max({worst, std::abs(p[0] - ref.x), std::abs(p[1] - ref.y)});
            }
        check(worst < 2e-3, fmt::format("default LUT vs fp64 at 1024 texels: worst {:.2e} (bound 2e-3)", worst));
    }
    {
        // The 1e5 sun on the cube diagonal over a gradient sky, 2048 x 1024, default settings.
        const glm::dvec3 sun = glm::normalize(glm::dvec3(1, 1, 1));
        bake::reference::LatLong src{2048, 1024, std::vector<float>(std::size_t(2048) * 1024 * 4, 1.0f)};
        const double cosR = std::cos(0.75 * std::numbers::pi / 180);
        for (std::uint32_t y = 0; y < src.height; ++y)
            for (std::uint32_t x = 0; x < src.width; ++x) {
                glm::dvec3 d = bake::latLongToDirection((x + 0.5) / src.width, (y + 0.5) / src.height);
                double v = d.y > 0 ? 0.2 + 0.6 * d.y : 0.1;
                int inside = 0;
                if (glm::dot(d, sun) > std::cos(0.04))
                    for (int jj = 0; jj < 8; ++jj)
                        for (int ii = 0; ii < 8; ++ii)
                            inside += glm::dot(bake::latLongToDirection((x + (ii + 0.5) / 8) / src.width,
                                                                        (y + (jj + 0.5) / 8) / src.height), sun) >= cosR;
                float* p = &src.rgba[(std::size_t(y) * src.width + x) * 4];
                p[0] = p[1] = p[2] = float(v + 1e5 * inside / 64.0);
            }
        bake::BakeSettings s;
        auto lut = baker.bakeBrdfLut(s, nullptr);
        auto r = baker.bakeLatLong(src.rgba.data(), src.width, src.height, s, lut, "sun");
        double worst = 0;
        for (const auto& e : bake::estimateErrors(baker, r, s, src, 64, 256, 64)) {
            std::printf("  %s mip %u: mean %.3f %%, max %.3f %% over %u texels\n", e.product.c_str(), e.mip, 100 * e.mean,
                        100 * e.max, e.texels);
            worst = std::max(worst, e.max);
        }
        check(worst < 0.02, fmt::format("1e5 sun, every mip incl. its horizon ring: max {:.3f} % (bound 2 %)", 100 * worst));
    }
    return failures ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
    std::string input;
    std::uint32_t synth = 1024, runs = 5, cube = 0;
    std::string preset = "default";
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto next = [&] { return std::string(i + 1 < argc ? argv[++i] : ""); };
        if (a == "--input") input = next();
        else if (a == "--synthetic") synth = std::stoul(next());
        else if (a == "--runs") runs = std::stoul(next());
        else if (a == "--cube") cube = std::stoul(next());
        else if (a == "--preset") preset = next();
        else if (a == "--check") {
            auto device = gpu::Device::create({});
            auto pool = std::make_shared<gpu::TexturePool>(device);
            bake::Baker baker(device, pool);
            std::printf("device: %s\n", device->info().name.c_str());
            return runChecks(baker);
        }
    }
    Image img = input.empty() ? synthetic(synth) : readRaw(input);
    auto device = gpu::Device::create({});
    auto pool = std::make_shared<gpu::TexturePool>(device);
    bake::Baker baker(device, pool);
    bake::BakeSettings s = preset == "seed" ? bake::BakeSettings::seed() : bake::BakeSettings{};
    s.cubeSize = cube;
    // "LUT from cache": the LUT is baked once up front and not timed (heliograph bake reads it
    // from the cache; the cache code is not linked here, to keep OpenImageIO out of the binary).
    const auto lut = baker.bakeBrdfLut(s, nullptr);
    std::map<std::string, std::vector<double>> gpuMs;
    std::vector<double> wall;
    for (std::uint32_t r = 0; r <= runs; ++r) {
        auto start = std::chrono::steady_clock::now();
        auto res = baker.bakeLatLong(img.rgba.data(), img.width, img.height, s, lut, input.empty() ? "synthetic" : input);
        double w = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (r == 0) continue;  // the first run includes shader compilation (LLVM on lavapipe)
        wall.push_back(w);
        for (const auto& p : res.passes) gpuMs[p.name].push_back(p.gpuMs);
    }
    std::printf("device: %s\ninput: %ux%u (%s), preset %s, %u runs after one warm-up\n", device->info().name.c_str(),
                img.width, img.height, input.empty() ? "synthetic sun" : input.c_str(), preset.c_str(), runs);
    for (auto& [name, v] : gpuMs)
        std::printf("  %-24s gpu median %8.2f ms  (min %.2f, max %.2f)\n", name.c_str(), median(v),
                    *std::min_element(v.begin(), v.end()), *std::max_element(v.begin(), v.end()));
    std::printf("  bake wall: median %.3f s (min %.3f, max %.3f)\n", median(wall), *std::min_element(wall.begin(), wall.end()),
                *std::max_element(wall.begin(), wall.end()));
    return 0;
}
