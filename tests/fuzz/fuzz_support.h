// What the fuzz targets share: a private scratch directory (on tmpfs when there is one) for the
// one reader that still takes only a path (the lat-long loader; the others are given bytes in
// memory, see fuzz_stage.h), and the rule every target enforces: bad input may throw InputError,
// and nothing else. Any other exception escapes the target, and libFuzzer reports it as a crash
// (in the CLI it would be "internal error", exit 1: the wrong status for bad input).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "formats/scene.h"

namespace heliograph::fuzz {

// A directory unique to this process, created on first use and reused for every input.
const std::filesystem::path& scratch();

// Writes `bytes` to scratch()/name and returns the path.
std::filesystem::path writeScratch(const std::string& name, std::string_view bytes);

// Refines every small mesh of `scene` at level 0 (and level 1 when tiny), as inspect and render
// do, so the fuzzers reach subdivision through real imported topology. Large meshes are skipped:
// they are slow, not interesting.
void refineSmallMeshes(const scene::Scene& scene);

inline std::string_view asText(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

// The targets. Each returns 0; see fuzz_*.cpp.
int usda(const std::uint8_t* data, std::size_t size);
int compose(const std::uint8_t* data, std::size_t size);
int usdz(const std::uint8_t* data, std::size_t size);
int usdc(const std::uint8_t* data, std::size_t size);
int gltf(const std::uint8_t* data, std::size_t size);
int latlong(const std::uint8_t* data, std::size_t size);
int ktx2(const std::uint8_t* data, std::size_t size);
int ktx2RoundTrip(const std::uint8_t* data, std::size_t size);
int mtlx(const std::uint8_t* data, std::size_t size);

}  // namespace heliograph::fuzz

// Defines libFuzzer's entry point for one target in the fuzzer builds (HELIOGRAPH_LIBFUZZER);
// in the regression-replay test the targets are plain functions.
#ifdef HELIOGRAPH_LIBFUZZER
#define HELIOGRAPH_FUZZ_ENTRY(target)                                                  \
    extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { \
        return ::heliograph::fuzz::target(data, size);                                 \
    }
#else
#define HELIOGRAPH_FUZZ_ENTRY(target)
#endif
