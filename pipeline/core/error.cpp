#include "pipeline/core/error.h"

#include <algorithm>

namespace heliograph {

std::string formatDiagnostic(const SourceLocation& where, const std::string& message) {
    std::string out = where.file.empty() ? std::string("<input>") : where.file;
    if (where.line > 0) {
        out += ":" + std::to_string(where.line);
        if (where.column > 0) out += ":" + std::to_string(where.column);
    }
    out += ": " + message;
    // A diagnostic is one line: fold any newline a library handed us.
    std::replace(out.begin(), out.end(), '\n', ' ');
    return out;
}

InputError::InputError(SourceLocation where, const std::string& message)
    : std::runtime_error(formatDiagnostic(where, message)), where_(std::move(where)), message_(message) {}

}  // namespace heliograph
