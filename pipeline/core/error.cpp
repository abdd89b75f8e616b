#include "pipeline/core/error.h"

#include <fmt/format.h>

#include <algorithm>

namespace heliograph {

std::string formatDiagnostic(const SourceLocation& where, const std::string& message) {
    // fmt rather than string concatenation: g++ 12 warns falsely (-Wrestrict) on the latter.
    std::string out = where.file.empty() ? std::string("<input>") : where.file;
    if (where.line > 0 && where.column > 0)
        out = fmt::format("{}:{}:{}: {}", out, where.line, where.column, message);
    else if (where.line > 0)
        out = fmt::format("{}:{}: {}", out, where.line, message);
    else
        out = fmt::format("{}: {}", out, message);
    // A diagnostic is one line: fold any newline a library handed us.
    std::replace(out.begin(), out.end(), '\n', ' ');
    return out;
}

InputError::InputError(SourceLocation where, const std::string& message)
    : std::runtime_error(formatDiagnostic(where, message)), where_(std::move(where)), message_(message) {}

}  // namespace heliograph
