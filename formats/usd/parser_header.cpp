#include "formats/usd/parser_header.h"

#include <fmt/format.h>

#include <charconv>

#include "pipeline/core/error.h"

namespace heliograph::usd {

namespace {
// MAJOR.MINOR[.PATCH] into `parts`; false when malformed.
bool parseVersion(std::string_view version, int (&parts)[3]) {
    int count = 0;
    for (std::size_t p = 0; p <= version.size();) {
        std::size_t dot = version.find('.', p);
        std::string_view part = version.substr(p, dot == std::string_view::npos ? std::string_view::npos : dot - p);
        unsigned value = 0;
        auto r = std::from_chars(part.data(), part.data() + part.size(), value);
        if (count >= 3 || part.empty() || r.ec != std::errc() || r.ptr != part.data() + part.size() || value > 255)
            return false;
        parts[count++] = static_cast<int>(value);
        if (dot == std::string_view::npos) break;
        p = dot + 1;
    }
    return count >= 2;
}
}  // namespace

void checkUsdaHeader(std::string_view text, const std::string& identifier) {
    const std::string_view line = text.substr(0, text.find_first_of("\r\n"));
    constexpr std::string_view kLegacy = "#sdf 1.4.32";
    if (line.substr(0, kLegacy.size()) == kLegacy &&
        (line.size() == kLegacy.size() || line[kLegacy.size()] == ' ' || line[kLegacy.size()] == '\t'))
        return;
    if (line.substr(0, 5) != "#usda" || (line.size() > 5 && line[5] != ' ' && line[5] != '\t'))
        throw InputError(SourceLocation{identifier, 1, 1}, "not a usda layer: expected '#usda 1.0' on the first line");
    std::size_t at = 5;
    while (at < line.size() && (line[at] == ' ' || line[at] == '\t')) ++at;
    const int column = static_cast<int>(at) + 1;
    std::size_t end = at;
    while (end < line.size() && line[end] != ' ' && line[end] != '\t') ++end;
    const std::string_view version = line.substr(at, end - at);
    if (version.empty())
        throw InputError(SourceLocation{identifier, 1, column}, "missing usda version: expected '#usda 1.0'");
    int parts[3] = {0, 0, 0};
    if (!parseVersion(version, parts))
        throw InputError(SourceLocation{identifier, 1, column},
                         fmt::format("malformed usda version '{}': expected MAJOR.MINOR such as 1.0", version));
    if (parts[0] != 1 || parts[1] > 1)
        throw InputError(
            SourceLocation{identifier, 1, column},
            fmt::format("unsupported usda version '{}': this reader (like OpenUSD) reads 1.0 and 1.1", version));
}

}  // namespace heliograph::usd
