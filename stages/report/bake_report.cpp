#include "stages/report/bake_report.h"

#include <fmt/format.h>

#include <map>
#include <numbers>
#include <random>

#include "formats/image/image_writers.h"
#include "pipeline/core/atomic_file.h"
#include "stages/bake/brdf_reference.h"
#include "stages/bake/cube_math.h"
#include "stages/bake/error_estimate.h"
#include "stages/report/plot.h"

namespace heliograph::report {
namespace fs = std::filesystem;
using bake::BakeSettings;
using nlohmann::json;

namespace {

struct Point {
    std::string env, pass, method;
    std::uint32_t samples = 0;  // samples, nodes or sub-samples: the method's cost knob
    double ms = 0, mean = 0, max = 0;
    bool isDefault = false;
};

// Appended to a sampled method's name for its per-texel rotated variant.
constexpr const char* kRotatedSuffix = ", per-texel rotation";

struct Config {
    std::string label;
    BakeSettings s;
    std::string irradianceMethod;  // series names this bake contributes to ("" = none)
    std::string prefilterMethod;
    std::string equirectMethod;
    bool isDefault = false;
};

std::vector<Config> configurations(bool quick) {
    std::vector<Config> out;
    Config d{"default", BakeSettings{}, "exact sum + bright texels", "hybrid + bright texels", "supersampled", true};
    out.push_back(d);
    std::vector<std::uint32_t> counts =
        quick ? std::vector<std::uint32_t>{1024} : std::vector<std::uint32_t>{256, 1024, 4096};
    std::uint32_t sub = 1;
    for (std::uint32_t n : counts) {
        Config seed{fmt::format("seed N={}", n), BakeSettings::seed(), "seed importance sampling",
                    "seed importance sampling",  "supersampled",       false};
        seed.s.prefilterSamples = n;
        seed.s.irradianceSamples = 2 * n;
        seed.s.equirectSubsamples = sub;
        sub *= 2;
        out.push_back(seed);
        // Each sampled method twice at the same sample count: one Hammersley set shared by every
        // texel, and that set turned about each texel's N by a hashed angle (rotatePerTexel).
        for (bool rotate : {false, true}) {
            const std::string suffix = rotate ? std::string(kRotatedSuffix) : "";
            Config fis{fmt::format("FIS{} N={}", suffix, n),
                       BakeSettings{},
                       "filtered importance sampling" + suffix,
                       "filtered importance sampling" + suffix,
                       "",
                       false};
            fis.s.prefilterMethod = bake::PrefilterMethod::Sampled;
            fis.s.prefilterSamples = n;
            fis.s.maxLightTexels = 0;
            fis.s.irradianceMethod = bake::IrradianceMethod::Sampled;
            fis.s.irradianceSamples = 2 * n;
            fis.s.rotatePerTexel = rotate;
            out.push_back(fis);
            Config bright{fmt::format("FIS + bright texels{} N={}", suffix, n),
                          BakeSettings{},
                          "",
                          "FIS + bright texels" + suffix,
                          "",
                          false};
            bright.s.prefilterMethod = bake::PrefilterMethod::Sampled;
            bright.s.prefilterSamples = n;
            bright.s.rotatePerTexel = rotate;
            out.push_back(bright);
        }
        if (n != BakeSettings{}.prefilterSamples) {
            Config hybrid{fmt::format("hybrid N={}", n), BakeSettings{}, "", "hybrid + bright texels", "", false};
            hybrid.s.prefilterSamples = n;
            out.push_back(hybrid);
        }
        // The default's sampled mips evaluate a coarse cube matched to the lobe and interpolate
        // (BakeSettings::lobeTexels); this series evaluates every texel of every mip.
        Config full{fmt::format("hybrid, every texel N={}", n), BakeSettings{}, "",
                    "hybrid + bright texels, every texel evaluated", "", false};
        full.s.prefilterSamples = n;
        full.s.lobeTexels = 0.0f;
        out.push_back(full);
    }
    Config plainExact{
        "exact sums, no bright texels", BakeSettings{}, "exact sum", "exact sums, no bright texels", "", false};
    plainExact.s.maxLightTexels = 0;
    plainExact.s.maxExactOutputSize = 4096;
    out.push_back(plainExact);
    Config sh{"irradiance SH9", BakeSettings{}, "SH9 (deringed)", "", "", false};
    sh.s.irradianceMethod = bake::IrradianceMethod::SphericalHarmonics;
    out.push_back(sh);
    // The exact irradiance sum over other source sizes than the default's 16^2.
    Config mid{"irradiance 32^2", BakeSettings{}, "exact sum + bright texels", "", "supersampled", false};
    mid.s.irradianceSourceSize = 32;
    mid.s.equirectSubsamples = 8;
    out.push_back(mid);
    if (!quick) {
        Config high{"irradiance 64^2", BakeSettings{}, "exact sum + bright texels", "", "", false};
        high.s.irradianceSourceSize = 64;
        out.push_back(high);
    }
    return out;
}

double passMs(const bake::BakeResult& r, const std::string& name) {
    for (const auto& p : r.passes)
        if (p.name == name) return p.gpuMs > 0 ? p.gpuMs : p.wallMs;
    return 0;
}

// Error of the equirect -> cube pass at 64 fixed texels against the fp64 footprint average.
std::pair<double, double> equirectError(const bake::Baker& baker, const bake::BakeResult& r,
                                        const bake::reference::LatLong& src) {
    bake::HostTexture cube = baker.readback(*r.environment->env_cube);
    std::mt19937 rng(7);
    double mean = 0, max = 0;
    const int n = 64;
    for (int i = 0; i < n; ++i) {
        std::uint32_t face = i % 6, x = rng() % cube.width, y = rng() % cube.width;
        glm::dvec3 want = bake::reference::cubeTexelAverage(src, face, x, y, cube.width, 16);
        const float* p = cube.texel(0, face, x, y);
        double e = bake::reference::relativeError({p[0], p[1], p[2]}, want, 1e-3);
        mean += e / n;
        max = std::max(max, e);
    }
    return {mean, max};
}

bake::reference::LatLong sunEnvironment(std::uint32_t width) {
    bake::reference::LatLong l{width, width / 2, std::vector<float>(std::size_t(width) * (width / 2) * 4, 1.0f)};
    glm::dvec3 sun = glm::normalize(glm::dvec3(0.4, 0.6, -0.5));
    const double cosR = std::cos(0.6 * std::numbers::pi / 180.0);
    for (std::uint32_t y = 0; y < l.height; ++y)
        for (std::uint32_t x = 0; x < l.width; ++x) {
            glm::dvec3 d = bake::latLongToDirection((x + 0.5) / width, (y + 0.5) / l.height);
            double sky = d.y > 0 ? 0.2 + 0.6 * d.y : 0.05;
            double v = sky + (glm::dot(d, sun) > cosR ? 1e5 : 0.0);
            float* p = &l.rgba[(std::size_t(y) * width + x) * 4];
            p[0] = float(v * 0.9), p[1] = float(v), p[2] = float(v * 1.1);
        }
    return l;
}

bake::reference::LatLong linearEnvironment(std::uint32_t width) {
    bake::reference::LatLong l{width, width / 2, std::vector<float>(std::size_t(width) * (width / 2) * 4, 1.0f)};
    for (std::uint32_t y = 0; y < l.height; ++y)
        for (std::uint32_t x = 0; x < l.width; ++x) {
            glm::dvec3 d = bake::latLongToDirection((x + 0.5) / width, (y + 0.5) / l.height);
            float* p = &l.rgba[(std::size_t(y) * width + x) * 4];
            p[0] = float(1.0 + 0.5 * d.x), p[1] = float(1.0 + 0.8 * d.y), p[2] = float(1.0 - 0.6 * d.z);
        }
    return l;
}

const glm::vec3 kColours[] = {{0.85f, 0.2f, 0.15f}, {0.15f, 0.45f, 0.85f}, {0.2f, 0.65f, 0.25f}, {0.6f, 0.3f, 0.75f},
                              {0.9f, 0.6f, 0.1f},   {0.3f, 0.3f, 0.3f},    {0.1f, 0.7f, 0.75f},  {0.75f, 0.45f, 0.3f}};

// A method's name without the per-texel rotation suffix.
std::string baseMethod(const std::string& method) {
    const std::string suffix = kRotatedSuffix;
    if (method.size() > suffix.size() && method.compare(method.size() - suffix.size(), suffix.size(), suffix) == 0)
        return method.substr(0, method.size() - suffix.size());
    return method;
}

void writePlot(const fs::path& path, const std::string& title, const std::vector<Point>& points) {
    std::map<std::string, Series> series;
    for (const auto& p : points) {
        auto& s = series[p.method];
        s.name = p.method;
        if (p.isDefault) s.highlight = int(s.points.size());
        s.points.push_back({p.ms, std::max(p.mean, 1e-6)});
    }
    // A rotated variant shares its method's colour, drawn hollow and dashed.
    std::map<std::string, std::size_t> colourOf;
    std::vector<Series> list;
    for (auto& [name, s] : series) {
        const std::string base = baseMethod(name);
        auto [it, added] = colourOf.try_emplace(base, colourOf.size());
        s.color = kColours[it->second % std::size(kColours)];
        s.hollow = base != name;
        list.push_back(s);
    }
    auto rgba = plotErrorAgainstTime(list, title);
    image::writePng(path, rgba, 1000, 600, 4);
}

}  // namespace

std::vector<NamedEnvironment> syntheticEnvironments(bool quick) {
    std::vector<NamedEnvironment> out{{"sun-1e5", sunEnvironment(quick ? 512 : 1024)}};
    if (!quick) out.push_back({"linear", linearEnvironment(1024)});
    return out;
}

json runReport(bake::Baker& baker, const std::vector<NamedEnvironment>& envs, const ReportOptions& options,
               const std::function<void(const std::string&)>& progress) {
    std::vector<Point> points;
    for (const auto& env : envs) {
        for (const Config& c : configurations(options.quick)) {
            progress(fmt::format("{}: {}", env.name, c.label));
            auto lut = baker.bakeBrdfLut(
                [] {
                    BakeSettings s;
                    s.lutSize = 16;
                    s.lutSamples = 4;
                    return s;
                }(),
                nullptr);
            auto r = baker.bakeLatLong(env.image.rgba.data(), env.image.width, env.image.height, c.s, lut, env.name);
            auto errors = bake::estimateErrors(baker, r, c.s, env.image, options.quick ? 32 : 64);
            for (const auto& e : errors) {
                Point p{env.name, "", "", 0, 0, e.mean, e.max, c.isDefault};
                if (e.product == "irradiance") {
                    if (c.irradianceMethod.empty()) continue;
                    p.pass = "irradiance";
                    p.method = c.irradianceMethod;
                    p.samples = c.s.irradianceMethod == bake::IrradianceMethod::Exact ? c.s.irradianceSourceSize
                                                                                      : c.s.irradianceSamples;
                    p.ms = passMs(r, "irradiance");
                } else {
                    if (c.prefilterMethod.empty()) continue;
                    p.pass = fmt::format("prefilter r={:.2f}", e.roughness);
                    p.method = c.prefilterMethod;
                    p.samples = c.s.prefilterSamples;
                    p.ms = passMs(r, fmt::format("prefilter_mip{}", e.mip));
                    if (e.mip == 1) p.ms += passMs(r, "bright_texel_extraction");
                }
                points.push_back(p);
            }
            if (!c.equirectMethod.empty()) {
                auto [mean, max] = equirectError(baker, r, env.image);
                points.push_back({env.name, "equirect to cube", c.equirectMethod, r.plan.subsamples,
                                  passMs(r, "equirect_to_cube"), mean, max, c.isDefault});
            }
        }
    }
    // The LUT depends on no environment.
    std::vector<std::pair<bake::LutMethod, std::uint32_t>> lutPoints =
        options.quick ? std::vector<std::pair<bake::LutMethod, std::uint32_t>>{{bake::LutMethod::Sampled, 256},
                                                                               {bake::LutMethod::Sampled, 1024},
                                                                               {bake::LutMethod::Quadrature, 16},
                                                                               {bake::LutMethod::Quadrature, 32}}
                      : std::vector<std::pair<bake::LutMethod, std::uint32_t>>{
                            {bake::LutMethod::Sampled, 64},    {bake::LutMethod::Sampled, 256},
                            {bake::LutMethod::Sampled, 1024},  {bake::LutMethod::Sampled, 4096},
                            {bake::LutMethod::Quadrature, 8},  {bake::LutMethod::Quadrature, 16},
                            {bake::LutMethod::Quadrature, 32}, {bake::LutMethod::Quadrature, 64}};
    for (auto [method, n] : lutPoints) {
        BakeSettings s;
        s.lutMethod = method;
        s.lutSamples = n;
        s.lutSize = options.quick ? 256 : 512;
        progress(fmt::format("BRDF LUT {} {}", method == bake::LutMethod::Quadrature ? "quadrature" : "sampled", n));
        bake::PassTiming t;
        auto lut = baker.bakeBrdfLut(s, &t);
        bake::HostTexture h = baker.readback(*lut);
        double worst = bake::lutWorstError(h), mean = 0;
        for (const auto& ref : bake::kLutReference) {
            glm::dvec2 ab = bake::lookupLut(h, ref.NoV, ref.roughness);
            mean += std::max(std::abs(ab.x - ref.A), std::abs(ab.y - ref.B)) / bake::kLutReference.size();
        }
        bool isDefault = method == BakeSettings{}.lutMethod && n == BakeSettings{}.lutSamples;
        points.push_back(
            {"", "BRDF LUT",
             method == bake::LutMethod::Quadrature ? "Gauss-Legendre quadrature" : "Hammersley sampling (seed)", n,
             t.gpuMs, mean, worst, isDefault});
    }

    // Documents: JSON with every point, Markdown tables, one plot per (pass, environment).
    json doc = {{"device", baker.device().info().name}, {"quick", options.quick}, {"points", json::array()}};
    for (const auto& p : points)
        doc["points"].push_back({{"environment", p.env},
                                 {"pass", p.pass},
                                 {"method", p.method},
                                 {"samples", p.samples},
                                 {"gpu_ms", p.ms},
                                 {"mean_relative_error", p.mean},
                                 {"max_relative_error", p.max},
                                 {"default", p.isDefault}});
    std::map<std::pair<std::string, std::string>, std::vector<Point>> groups;
    for (const auto& p : points) groups[{p.pass, p.env}].push_back(p);
    std::string md = fmt::format(
        "# Heliograph bake report\n\nDevice: {}. Errors are relative to fp64 references "
        "(stages/bake/reference.h): mean and max over fixed texels; LUT errors are absolute "
        "against the fp64 table of ibl-methods.md. Time is the pass's GPU time.\n",
        baker.device().info().name);
    // The shared Hammersley set against per-texel rotation, point for point at equal sample counts.
    json rotation = json::array();
    std::string rotationMd;
    for (const auto& rotated : points) {
        const std::string base = baseMethod(rotated.method);
        if (base == rotated.method) continue;
        for (const auto& shared : points) {
            if (shared.env != rotated.env || shared.pass != rotated.pass || shared.samples != rotated.samples ||
                shared.method != base)
                continue;
            rotation.push_back(
                {{"environment", shared.env},
                 {"pass", shared.pass},
                 {"method", base},
                 {"samples", shared.samples},
                 {"shared",
                  {{"gpu_ms", shared.ms}, {"mean_relative_error", shared.mean}, {"max_relative_error", shared.max}}},
                 {"rotated",
                  {{"gpu_ms", rotated.ms},
                   {"mean_relative_error", rotated.mean},
                   {"max_relative_error", rotated.max}}}});
            rotationMd +=
                fmt::format("| {} | {} | {} | {} | {:.1f} | {:.3f} % / {:.3f} % | {:.1f} | {:.3f} % / {:.3f} % |\n",
                            shared.env, shared.pass, base, shared.samples, shared.ms, 100 * shared.mean,
                            100 * shared.max, rotated.ms, 100 * rotated.mean, 100 * rotated.max);
        }
    }
    doc["rotation_comparison"] = rotation;
    if (!rotationMd.empty())
        md +=
            "\n## Shared Hammersley set against per-texel rotation\n\nEach sampled method at the same sample count, "
            "with one sample set shared by every texel and with that set turned about each texel's N by a hashed "
            "angle (`rotatePerTexel`).\n\n| environment | pass | method | samples | shared GPU ms | shared mean / "
            "max | rotated GPU ms | rotated mean / max |\n|---|---|---|---|---|---|---|---|\n" +
            rotationMd;
    fs::create_directories(options.out);
    json plots = json::array();
    for (const auto& [key, group] : groups) {
        const auto& [pass, env] = key;
        std::string title = env.empty() ? pass : pass + " - " + env;
        md += fmt::format("\n## {}\n\n| method | samples | GPU ms | mean error | max error |\n|---|---|---|---|---|\n",
                          title);
        for (const auto& p : group)
            md += fmt::format("| {}{} | {} | {:.1f} | {:.3f} % | {:.3f} % |\n", p.method,
                              p.isDefault ? " **(default)**" : "", p.samples, p.ms, 100 * p.mean, 100 * p.max);
        std::string file = title;
        for (char& ch : file)
            if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
        file += ".png";
        writePlot(options.out / file, title + ": mean error against time", group);
        md += fmt::format("\n![{}]({})\n", title, file);
        plots.push_back(file);
    }
    doc["plots"] = plots;
    writeFileAtomic(options.out / "report.md", md);
    writeFileAtomic(options.out / "report.json", doc.dump(2) + "\n");
    return doc;
}

}  // namespace heliograph::report
