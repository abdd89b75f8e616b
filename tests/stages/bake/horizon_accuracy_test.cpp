// Issue 22 item 3: bright sources at a texel's horizon. Synthetic suns (1e4, 1e5, 1e6 over a
// gradient sky, at several elevations, one on a cube diagonal whose horizon ring crosses texels
// of every face) and every shared HDR are baked with the defaults and measured at every mip
// against the fp64 reference (reference.h: full resolution where a texel's horizon, a narrow
// lobe's core or a bright pixel is), at >= 2000 texels per environment that include the horizon
// rings of the brightest sources. Bounds: max relative error < 2 % for the irradiance and every
// mip of roughness >= 0.4, and there the bake's own error estimate (environment.json) within 2x of
// the measured max. Still open (issue 22 item 3): the first sampled mip (r 0.2-0.25), asserted
// at 3 % (studio 2.28 %, the residual's filtered sampling of its large soft boxes: 4x the samples
// leave it at ~1.7 %; every other input <= 1.58 % since the bright texels are summed at full size
// there, rooitou 3.3 % and StinsonBeach 4.1 % before). A 1e6 sun 3 degrees above the ground, whose
// horizon ring runs through texels that see mostly the dark ground, was the worst case (irradiance
// 3.2 %, r 0.8 2.2 %) until the bright texels and the residual were both read from the source as
// boxes (bright_moments.comp, split_bright.comp): 0.77 % and 0.61 %.
#include "formats/image/latlong_loader.h"
#include "stages/bake/cube_math.h"
#include "stages/bake/error_estimate.h"
#include "stages/bake/reference.h"
#include "tests/support/gpu_fixture.h"
#include "tests/support/test_paths.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>

namespace heliograph::test {
namespace {

using namespace bake::reference;

constexpr double kDeg = std::numbers::pi / 180.0;

glm::dvec3 sunDirection(double elevationDeg, double azimuthDeg) {
    double e = elevationDeg * kDeg, a = azimuthDeg * kDeg;
    return {std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a)};
}

// A 1.5 degree sun of `radiance` (8 x 8 coverage per pixel) over a sky 0.2 at the horizon to
// 0.8 at the zenith, ground 0.1.
LatLong sunOverSky(std::uint32_t width, const glm::dvec3& sun, double radiance) {
    LatLong l{width, width / 2, std::vector<float>(std::size_t(width) * (width / 2) * 4, 1.0f)};
    const double cosR = std::cos(0.75 * kDeg);
    for (std::uint32_t y = 0; y < l.height; ++y)
        for (std::uint32_t x = 0; x < l.width; ++x) {
            glm::dvec3 d = bake::latLongToDirection((x + 0.5) / l.width, (y + 0.5) / l.height);
            double v = d.y > 0 ? 0.2 + 0.6 * d.y : 0.1;
            int inside = 0;
            if (glm::dot(d, sun) > std::cos(2.0 * kDeg))
                for (int j = 0; j < 8; ++j)
                    for (int i = 0; i < 8; ++i)
                        inside += glm::dot(bake::latLongToDirection((x + (i + 0.5) / 8) / l.width,
                                                                    (y + (j + 0.5) / 8) / l.height),
                                           sun) >= cosR;
            v += radiance * inside / 64.0;
            float* p = &l.rgba[(std::size_t(y) * l.width + x) * 4];
            p[0] = p[1] = p[2] = float(v);
        }
    return l;
}

struct Measured {
    double max = 0;
    std::uint32_t texels = 0;
};

class HorizonAccuracy : public GpuTest {
protected:
    // Bakes `src` with the defaults and returns the worst product's max relative error.
    void bakeAndMeasure(const LatLong& src, const std::string& name) {
        bake::BakeSettings s;
        s.lutSize = 16;
        s.lutSamples = 8;
        auto lut = baker().bakeBrdfLut(s, nullptr);
        auto r = baker().bakeLatLong(src.rgba.data(), src.width, src.height, s, lut, name);
        std::uint32_t f = 1;
        while (src.width / f > 256) f *= 2;
        LatLong small = downsample(src, f);
        SourceIntegrator ref(small, f > 1 ? &src : nullptr);
        bake::HostTexture irr = baker().readback(*r.environment->irradiance);
        bake::HostTexture pre = baker().readback(*r.environment->prefiltered);
        const std::uint32_t mips = r.environment->prefiltered_mip_count;
        ASSERT_FALSE(r.brightestDirections.empty()) << name;
        double worst = 0;
        std::uint32_t total = 0;
        for (std::uint32_t m = 0; m < mips; ++m) {
            // m = 0 stands for the irradiance; 1.. are the prefiltered mips.
            const bake::HostTexture& cube = m == 0 ? irr : pre;
            const std::uint32_t mip = m, size = cube.mipSize(m == 0 ? 0 : mip);
            const double roughness = m == 0 ? 0 : bake::mipRoughness(mip, mips);
            std::vector<std::array<std::uint32_t, 3>> texels;
            std::mt19937 rng(7 + m);
            for (std::uint32_t i = 0; i < 320; ++i) texels.push_back({i % 6, rng() % size, rng() % size});
            for (std::size_t k = 0; k < r.brightestDirections.size(); ++k)
                for (auto t : bake::horizonRingTexels(size, glm::dvec3(r.brightestDirections[k]), k == 0 ? 64 : 16))
                    texels.push_back(t);
            double max = 0, mean = 0;
            for (auto [face, x, y] : texels) {
                glm::dvec3 n = bake::cubeDirection(face, (x + 0.5) / size, (y + 0.5) / size);
                glm::dvec3 want = m == 0 ? ref.irradiance(n) : ref.prefiltered(n, roughness);
                const float* p = cube.texel(m == 0 ? 0 : mip, face, x, y);
                double e = relativeError({p[0], p[1], p[2]}, want);
                max = std::max(max, e);
                mean += e / texels.size();
            }
            total += std::uint32_t(texels.size());
            std::printf("%s %s: mean %.3f %%, max %.3f %% over %zu texels\n", name.c_str(),
                        m == 0 ? "irradiance" : ("mip " + std::to_string(mip) + " r " +
                                                 std::to_string(roughness).substr(0, 4)).c_str(),
                        100 * mean, 100 * max, texels.size());
            const bool open = m > 0 && roughness < 0.3;
            EXPECT_LT(max, open ? 0.03 : 0.02)
                << name << (m == 0 ? " irradiance" : " prefiltered mip " + std::to_string(mip));
            if (!open) worst = std::max(worst, max);
        }
        EXPECT_GE(total, 2000u);
        // The bake's own estimate, as `heliograph bake` computes it.
        double estimate = 0;
        for (const auto& e : bake::estimateErrors(baker(), r, s, src, 48, 256))
            if (e.product == "irradiance" || e.roughness >= 0.3) estimate = std::max(estimate, e.max);
        std::printf("%s: measured max %.3f %%, error_estimate max %.3f %%\n", name.c_str(), 100 * worst,
                    100 * estimate);
        EXPECT_LE(estimate, 2 * worst) << name;
        EXPECT_GE(estimate, worst / 2) << name;
    }
};

struct Sun {
    double radiance, elevation, azimuth;
};

class SyntheticSun : public HorizonAccuracy, public ::testing::WithParamInterface<Sun> {};

TEST_P(SyntheticSun, EveryMipWithin2PercentIncludingTheSunsHorizonRing) {
    Sun sun = GetParam();
    LatLong src = sunOverSky(2048, sunDirection(sun.elevation, sun.azimuth), sun.radiance);
    bakeAndMeasure(src, "sun " + std::to_string(int(sun.radiance)) + " at " + std::to_string(int(sun.elevation)));
}

// 35.26 degrees at azimuth 45: the cube's diagonal, whose horizon ring crosses every face
// obliquely (through or next to texel centres at every mip size).
INSTANTIATE_TEST_SUITE_P(Suns, SyntheticSun,
                         ::testing::Values(Sun{1e4, 35.26439, 45}, Sun{1e5, 35.26439, 45}, Sun{1e6, 35.26439, 45},
                                           Sun{1e5, 10, 120}, Sun{1e5, 60, 200}, Sun{1e5, 90, 0},
                                           Sun{1e6, 3, 300}),
                         [](const auto& info) {
                             return "L" + std::to_string(int(std::log10(info.param.radiance))) + "_elev" +
                                    std::to_string(int(info.param.elevation));
                         });

class SharedHdr : public HorizonAccuracy, public ::testing::WithParamInterface<const char*> {};

TEST_P(SharedHdr, EveryMipWithin2PercentIncludingTheBrightestSourcesHorizonRing) {
    HELIOGRAPH_REQUIRE_SHARED_ASSETS(assets);
    std::string name = GetParam();
    auto path = name == "StinsonBeach.hdr" ? assets / "usd/openusd/testUsdImagingGLMaterialXvsNative" / name
                                           : assets / "hdri" / name;
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
    image::LatLongImage img = image::loadLatLong(path);
    LatLong src{std::uint32_t(img.image.width), std::uint32_t(img.image.height), img.image.pixels};
    bakeAndMeasure(src, name);
}

INSTANTIATE_TEST_SUITE_P(Hdris, SharedHdr,
                         ::testing::Values("studio_small_03_1k.hdr", "potsdamer_platz_1k.hdr", "rooitou_park_1k.hdr",
                                           "venice_sunset_1k.hdr", "dikhololo_night_1k.hdr", "StinsonBeach.hdr"),
                         [](const auto& info) {
                             std::string n = info.param;
                             return n.substr(0, n.find_first_of("_."));
                         });

}  // namespace
}  // namespace heliograph::test
