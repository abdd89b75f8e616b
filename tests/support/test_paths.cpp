#include "tests/support/test_paths.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;

namespace heliograph::test {

std::optional<fs::path> sharedAssets() {
    fs::path root = HELIOGRAPH_SHARED_DIR;
    if (const char* env = std::getenv("HELIOGRAPH_SHARED_DIR")) root = env;
    fs::path assets = root / "assets";
    std::error_code ec;
    if (fs::is_directory(assets, ec)) return fs::weakly_canonical(assets);
    return std::nullopt;
}

fs::path testData() { return HELIOGRAPH_TEST_DATA_DIR; }

fs::path scratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "heliograph";
    for (char& c : name)
        if (c == '/') c = '_';
    fs::path dir = fs::temp_directory_path() / ("heliograph-test-" + std::to_string(::getpid())) / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

}  // namespace heliograph::test
