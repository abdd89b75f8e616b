#include "formats/usd/parser_integers.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cstdint>

namespace heliograph::usd {

namespace {
struct IntRange {
    std::uint64_t below = 0;  // the magnitude allowed under zero
    std::uint64_t above = 0;  // and over it
    const char* text = "";
};

IntRange rangeOf(IntKind kind) {
    switch (kind) {
        case IntKind::UChar:
            return {0, 255, "0..255"};
        case IntKind::Int:
            return {1ull << 31, (1ull << 31) - 1, "-2147483648..2147483647"};
        case IntKind::UInt:
            return {0, 0xffffffffull, "0..4294967295"};
        case IntKind::Int64:
            return {1ull << 63, (1ull << 63) - 1, "-9223372036854775808..9223372036854775807"};
        case IntKind::UInt64:
            return {0, ~0ull, "0..18446744073709551615"};
        case IntKind::None:
            break;
    }
    return {};
}
}  // namespace

std::string integerLiteralError(std::string_view literal, IntKind kind, const std::string& name,
                                const std::string& typeName) {
    if (kind == IntKind::None) return {};
    std::string_view s = literal;
    bool negative = false;
    if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
        negative = s[0] == '-';
        s.remove_prefix(1);
    }
    const bool digits = !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (!digits) return fmt::format("expected an integer for '{}' ({}), got {}", name, typeName, literal);
    const IntRange range = rangeOf(kind);
    std::uint64_t magnitude = 0;
    auto r = std::from_chars(s.data(), s.data() + s.size(), magnitude);
    if (r.ec != std::errc() || magnitude > (negative ? range.below : range.above))
        return fmt::format("integer {} is out of range for '{}' ({}: {})", literal, name, typeName, range.text);
    return {};
}

}  // namespace heliograph::usd
