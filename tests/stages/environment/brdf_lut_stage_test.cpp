// BrdfLut through the engine is the one BRDF LUT cache: baked once per parameters, read back
// from the artifact cache afterwards (verified), rebuilt (never used) when its entry is damaged.
#include "pipeline/engine/executor.h"
#include "stages/bake/baker.h"
#include "stages/environment/environment_stages.h"
#include "tests/support/test_paths.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace heliograph::test {
namespace {
namespace fs = std::filesystem;

struct LutRun {
    engine::Status status;
    std::string key;
    bake::HostTexture texels;
};

LutRun bakeLut(const fs::path& cacheDir, const bake::BakeSettings& s) {
    engine::ArtifactCache cache(cacheDir);
    engine::Graph g;
    auto lut = g.add(std::make_shared<environment::BrdfLutStage>(s), {});
    engine::GpuContext gpu;
    engine::Executor ex(g, cache, gpu, {});
    auto texture = ex.obtain(lut).get<gpu::Texture>();
    bake::Baker baker(gpu.device(), gpu.pool());
    LutRun r{ex.record(lut).status, g.node(lut).key, baker.readback(*texture)};
    EXPECT_EQ(gpu.device()->validationErrors(), 0u);
    return r;
}

TEST(BrdfLutStage, IsBakedOnceAndReusedFromTheCache) {
    const fs::path cache = scratchDir();
    bake::BakeSettings s = bake::BakeSettings::seed();
    s.lutSize = 64;
    s.lutSamples = 128;
    LutRun first = bakeLut(cache, s);
    EXPECT_EQ(first.status, engine::Status::Ran);
    LutRun second = bakeLut(cache, s);
    EXPECT_EQ(second.status, engine::Status::Cached);
    EXPECT_EQ(first.key, second.key);
    EXPECT_EQ(first.texels.levels[0], second.texels.levels[0]) << "the cached LUT is the baked one, texel for texel";

    // Other LUT parameters are another key; bake parameters of an environment are not.
    bake::BakeSettings other = s;
    other.lutSamples = 256;
    engine::Graph g;
    EXPECT_NE(g.node(g.add(std::make_shared<environment::BrdfLutStage>(other), {})).key, first.key);
    other = s;
    other.cubeSize = 512;
    other.prefilterSamples = 64;
    EXPECT_EQ(g.node(g.add(std::make_shared<environment::BrdfLutStage>(other), {})).key, first.key);

    // A damaged entry (same size, one byte flipped) is detected, rebuilt and never used.
    engine::ArtifactCache c(cache);
    const fs::path file = c.entryDir(first.key) / "brdf_lut.ktx2";
    {
        std::FILE* f = std::fopen(file.c_str(), "r+b");
        ASSERT_NE(f, nullptr);
        std::fseek(f, -7, SEEK_END);
        const int byte = std::fgetc(f);
        std::fseek(f, -7, SEEK_END);
        std::fputc(byte ^ 0x5a, f);
        std::fclose(f);
    }
    LutRun third = bakeLut(cache, s);
    EXPECT_EQ(third.status, engine::Status::Ran);
    EXPECT_EQ(third.texels.levels[0], first.texels.levels[0]);
    EXPECT_EQ(bakeLut(cache, s).status, engine::Status::Cached);
}

}  // namespace
}  // namespace heliograph::test
