// The real environments in ../shared/assets/hdri: every one is a clean 1024x512 lat-long.
#include <gtest/gtest.h>

#include <cmath>

#include "formats/image/latlong_loader.h"
#include "tests/support/test_paths.h"

namespace heliograph::image {
namespace {

TEST(SharedHdri, EachLoadsAs1024x512WithNoRepairs) {
    HELIOGRAPH_REQUIRE_SHARED_ASSETS(assets);
    const auto dir = assets / "hdri";
    if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << dir << " is absent";
    int count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() != ".hdr") continue;
        SCOPED_TRACE(entry.path().string());
        ++count;
        LatLongImage env = loadLatLong(entry.path());
        EXPECT_EQ(env.image.width, 1024);
        EXPECT_EQ(env.image.height, 512);
        EXPECT_EQ(env.image.channels, 4);
        EXPECT_EQ(env.repairs.total(), 0u);
        double sum = 0;
        for (std::size_t i = 0; i < env.image.pixels.size(); i += 4) sum += env.image.pixels[i];
        EXPECT_GT(sum, 0.0);  // not a black image: pixels were really read
    }
    EXPECT_GT(count, 0) << "no .hdr files in " << dir;
}

}  // namespace
}  // namespace heliograph::image
