// The SPIR-V modules compiled from shaders/ at build time and embedded in the binary.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace heliograph::shaders {

// The module compiled from shaders/<name> (e.g. "bake/irradiance.comp"). Throws if unknown.
std::span<const std::uint32_t> spirv(std::string_view name);

// Every embedded module's name, in build order.
std::vector<std::string> names();

// A stable 64-bit content hash of one module, for cache keys (a stage's key includes the SPIR-V
// it runs, so a shader change invalidates exactly the artifacts it produced).
std::uint64_t spirvHash(std::string_view name);

namespace detail {
struct EmbeddedModule {
    const char* name;
    std::span<const std::uint32_t> words;
};
const std::vector<EmbeddedModule>& modules();
}  // namespace detail

}  // namespace heliograph::shaders
