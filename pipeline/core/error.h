// Errors that reach the user. Bad input (a file we cannot read, a value out of range) is an
// InputError: the CLI prints its one-line message and exits with status 2. Anything else is an
// internal failure (status 1).
#pragma once

#include <stdexcept>
#include <string>

namespace heliograph {

struct SourceLocation {
    std::string file;
    int line = 0;    // 1-based; 0 = no line
    int column = 0;  // 1-based; 0 = no column
};

class InputError : public std::runtime_error {
public:
    InputError(SourceLocation where, const std::string& message);
    InputError(const std::string& file, const std::string& message)
        : InputError(SourceLocation{file, 0, 0}, message) {}
    const SourceLocation& where() const { return where_; }
    const std::string& message() const { return message_; }

private:
    SourceLocation where_;
    std::string message_;
};

// "file:line:column: message" (omitting what is unknown), always one line.
std::string formatDiagnostic(const SourceLocation& where, const std::string& message);

}  // namespace heliograph
