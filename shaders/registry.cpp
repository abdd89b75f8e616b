#include "shaders/registry.h"

#include <stdexcept>
#include <xxhash.h>

namespace heliograph::shaders {

std::span<const std::uint32_t> spirv(std::string_view name) {
    for (const auto& m : detail::modules())
        if (name == m.name) return m.words;
    throw std::logic_error("no embedded shader named " + std::string(name));
}

std::vector<std::string> names() {
    std::vector<std::string> out;
    for (const auto& m : detail::modules()) out.emplace_back(m.name);
    return out;
}

std::uint64_t spirvHash(std::string_view name) {
    auto words = spirv(name);
    return XXH3_64bits(words.data(), words.size_bytes());
}

}  // namespace heliograph::shaders
