// Stage keys: a hash of everything that decides a stage's output, and nothing else:
//   (stage name, stage version, parameters, input keys, the SPIR-V it runs, output format version).
// The builder keeps the canonical text it hashes, so `plan --json` can show why two keys differ.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace heliograph::engine {

class KeyBuilder {
public:
    // One "name=value" line; names are the stage's parameter names, values canonical text.
    KeyBuilder& add(std::string_view name, std::string_view value);
    KeyBuilder& add(std::string_view name, const char* value) { return add(name, std::string_view(value)); }
    KeyBuilder& add(std::string_view name, double value);  // %.17g: exact round trip
    KeyBuilder& add(std::string_view name, std::int64_t value);
    KeyBuilder& add(std::string_view name, std::uint32_t value) { return add(name, std::int64_t(value)); }
    KeyBuilder& add(std::string_view name, int value) { return add(name, std::int64_t(value)); }
    KeyBuilder& add(std::string_view name, bool value) { return add(name, value ? "true" : "false"); }
    // The embedded SPIR-V module's content hash (shaders::spirvHash); throws for an unknown name.
    KeyBuilder& addSpirv(std::string_view module);
    // Every embedded module whose name starts with `prefix` (e.g. "render/"), in name order.
    KeyBuilder& addSpirvPrefix(std::string_view prefix);

    const std::string& text() const { return text_; }
    std::string hash() const;  // 32 hex digits (XXH3-128 of text())

private:
    std::string text_;
};

std::string hashText(std::string_view text);

}  // namespace heliograph::engine
