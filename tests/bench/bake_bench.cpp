// Bake benchmark (not a test): the full set of products from a lat-long, run several times,
// reporting the median and spread of each pass's GPU time and of the whole bake's wall time.
// Links only the bake (Vulkan loader, libstdc++, fmt, xxhash, Imath), so it runs on the GPU
// machine too. Input: a raw float file written by `bake_bench --dump IN.hdr OUT.rgba32f`
// elsewhere, or the built-in synthetic sun environment.
//   bake_bench [--input FILE.rgba32f | --synthetic WIDTH] [--runs 5] [--cube N] [--preset seed]
#include "stages/bake/baker.h"
#include "stages/bake/lut_cache.h"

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
    }
    Image img = input.empty() ? synthetic(synth) : readRaw(input);
    auto device = gpu::Device::create({});
    auto pool = std::make_shared<gpu::TexturePool>(device);
    bake::Baker baker(device, pool);
    bake::BakeSettings s = preset == "seed" ? bake::BakeSettings::seed() : bake::BakeSettings{};
    s.cubeSize = cube;
    // "LUT from cache": the LUT is baked once up front and not timed (heliograph bake reads it
    // from the cache; the cache code is not linked here, to keep OpenImageIO out of the binary).
    bake::LutLookup lut;
    lut.lut = baker.bakeBrdfLut(s, &lut.timing);
    std::map<std::string, std::vector<double>> gpuMs;
    std::vector<double> wall;
    for (std::uint32_t r = 0; r <= runs; ++r) {
        auto start = std::chrono::steady_clock::now();
        auto res = baker.bakeLatLong(img.rgba.data(), img.width, img.height, s, lut.lut, input.empty() ? "synthetic" : input);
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
