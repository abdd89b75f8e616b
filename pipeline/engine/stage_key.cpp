#include "pipeline/engine/stage_key.h"

#include "pipeline/core/hash.h"
#include "shaders/registry.h"

#include <fmt/format.h>

#include <algorithm>

namespace heliograph::engine {

std::string hashText(std::string_view text) {
    return hashBytes({reinterpret_cast<const std::uint8_t*>(text.data()), text.size()});
}

KeyBuilder& KeyBuilder::add(std::string_view name, std::string_view value) {
    // Values may hold anything (paths, JSON); escaping newlines keeps one field per line, so
    // no two different field lists produce the same text.
    text_.append(name);
    text_.push_back('=');
    for (char c : value) {
        if (c == '\n') text_ += "\\n";
        else if (c == '\\') text_ += "\\\\";
        else text_.push_back(c);
    }
    text_.push_back('\n');
    return *this;
}

KeyBuilder& KeyBuilder::add(std::string_view name, double value) { return add(name, fmt::format("{:.17g}", value)); }
KeyBuilder& KeyBuilder::add(std::string_view name, std::int64_t value) { return add(name, fmt::format("{}", value)); }

KeyBuilder& KeyBuilder::addSpirv(std::string_view module) {
    return add(fmt::format("spirv:{}", module), fmt::format("{:016x}", shaders::spirvHash(module)));
}

KeyBuilder& KeyBuilder::addSpirvPrefix(std::string_view prefix) {
    std::vector<std::string> names = shaders::names();
    std::sort(names.begin(), names.end());
    for (const auto& n : names)
        if (n.starts_with(prefix)) addSpirv(n);
    return *this;
}

std::string KeyBuilder::hash() const { return hashText(text_); }

}  // namespace heliograph::engine
