// Paths tests need: the shared assets folder (optional), the project's own test data, and a
// fresh scratch directory per test.
#pragma once

#include <filesystem>
#include <optional>

namespace heliograph::test {

// ../shared/assets (or $HELIOGRAPH_SHARED_DIR/assets) when present, else nullopt.
std::optional<std::filesystem::path> sharedAssets();

// tests/data in the source tree.
std::filesystem::path testData();

// An empty directory unique to the running test case, under the system temp dir.
std::filesystem::path scratchDir();

}  // namespace heliograph::test

// Skips the current test when ../shared/assets is absent; binds `var` to its path otherwise.
#define HELIOGRAPH_REQUIRE_SHARED_ASSETS(var)                                   \
    auto var##_opt = ::heliograph::test::sharedAssets();                        \
    if (!var##_opt) GTEST_SKIP() << "../shared/assets is absent";               \
    const std::filesystem::path var = *var##_opt
