// Not a test: times the turntable benchmark in one process, the way `heliograph render`
// runs it (device, SkyLight bake, refinement and upload, N frames each tone mapped and written as
// PNG), on a generated 96 x 48-quad Catmull-Clark torus cage (4608 quads; --complexity
// veryhigh = level 3 = 589,824 triangles). Prints one JSON line: phase times, median frame GPU
// time, peak RSS and the machine's load average (the machine is shared). png_ms sums the
// encoding time of the frames, which overlaps the rendering (two writer tasks).
//   render_bench [--frames 36] [--size 1024] [--msaa 4] [--level 3] [--out DIR] [--no-env]
//                [--no-shadows] [--no-key-light] [--spin-camera] [--shadow-map N] [--full-shadow-casters]
//                [--forward]
#include <fmt/format.h>
#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "formats/image/image_writers.h"
#include "pipeline/core/background_tasks.h"
#include "stages/bake/baker.h"
#include "stages/render/turntable.h"
#include "tests/stages/render/test_scenes.h"

using namespace heliograph;
using Clock = std::chrono::steady_clock;

static double msSince(Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

int main(int argc, char** argv) {
    auto start = Clock::now();
    render::RenderSettings s;
    s.frames = 36;
    s.complexity = 3;
    std::string out;
    bool env = true;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto next = [&]() { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
        if (a == "--frames")
            s.frames = std::stoul(next());
        else if (a == "--size")
            s.width = s.height = std::stoul(next());
        else if (a == "--msaa")
            s.msaa = std::stoul(next());
        else if (a == "--level")
            s.complexity = std::stoi(next());
        else if (a == "--out")
            out = next();
        else if (a == "--no-env")
            env = false;
        else if (a == "--no-shadows")
            s.shadows = false;
        else if (a == "--no-key-light")
            s.keyLight = false;
        else if (a == "--spin-camera")
            s.spin = render::RenderSettings::Spin::Camera;
        else if (a == "--full-shadow-casters")
            s.coarseShadowCasters = false;
        else if (a == "--forward")
            s.visibilityBuffer = false;
        else if (a == "--shadow-map")
            s.shadowMapSize = std::stoul(next());
        else {
            std::cerr << "unknown argument " << a << "\n";
            return 2;
        }
    }
    scene::Scene scene;
    scene.sourcePath = "torus.usda";
    test::addObject(scene, test::torusCage(96, 48, 1.0f, 0.35f), test::gold());

    auto t = Clock::now();
    auto device = gpu::Device::create({});
    auto pool = std::make_shared<gpu::TexturePool>(device);
    const double deviceMs = msSince(t);
    t = Clock::now();
    EnvironmentPtr environment;
    if (env) {
        bake::Baker baker(device, pool);
        bake::BakeSettings bs;
        environment = baker.bakeSky(bake::SkyParams{}, bs, baker.bakeBrdfLut(bs, nullptr)).environment;
    }
    const double bakeMs = msSince(t);
    t = Clock::now();
    render::TurntableRenderer renderer(device, pool);
    renderer.setScene(scene, s);
    const double setupMs = msSince(t);
    t = Clock::now();
    std::vector<double> gpu;
    std::atomic<double> encodeMs{0};
    // As `heliograph render` does: each frame's PNG is written while the next one renders.
    BackgroundTasks writes(2);
    if (!out.empty()) std::filesystem::create_directories(out);
    for (std::uint32_t i = 0; i < s.frames; ++i) {
        auto f = std::make_shared<render::RenderedFrame>(renderer.renderFrame(i, s, environment, /*keepLinear=*/false));
        gpu.push_back(f->gpuMs);
        if (out.empty()) continue;
        writes.submit([&, f, i] {
            auto te = Clock::now();
            image::writePng(std::filesystem::path(out) / fmt::format("frame_{:04d}.png", i + 1), f->srgba8,
                            int(f->width), int(f->height), 4);
            encodeMs.fetch_add(msSince(te));
        });
    }
    writes.wait();
    const double framesMs = msSince(t);
    std::sort(gpu.begin(), gpu.end());
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    double load[3] = {0, 0, 0};
    getloadavg(load, 3);
    std::cout << fmt::format(
        "{{\"frames\": {}, \"size\": {}, \"msaa\": {}, \"level\": {}, \"device_ms\": {:.0f}, \"bake_ms\": {:.0f}, "
        "\"setup_ms\": {:.0f}, \"frames_ms\": {:.0f}, \"png_ms\": {:.0f}, \"median_frame_gpu_ms\": {:.1f}, "
        "\"total_wall_s\": {:.2f}, \"peak_rss_mb\": {:.0f}, \"loadavg_1m\": {:.2f}, \"main_pass\": \"{}\"}}\n",
        s.frames, s.width, renderer.effectiveMsaa(s.msaa), s.complexity, deviceMs, bakeMs, setupMs, framesMs,
        encodeMs.load(), gpu[gpu.size() / 2], msSince(start) / 1000.0, ru.ru_maxrss / 1024.0, load[0],
        render::describe(renderer.mainPass(s)));
    return 0;
}
