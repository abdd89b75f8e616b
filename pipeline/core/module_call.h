// Calls into a module (module_loader.h). A module's functions catch every exception and hand
// back a ModuleError; the binary turns it back into the exception it was. Nothing then unwinds
// through code loaded with dlopen and built with hidden visibility, and a bad input found inside
// a module stays a bad input (exit status 2, the file named) on the binary's side.
#pragma once

#include <exception>
#include <string>

#include "pipeline/core/error.h"

namespace heliograph {

struct ModuleError {
    bool failed = false;
    bool input = false;     // an InputError about `where`
    SourceLocation where;   // set when `input`
    std::string message;    // InputError::message(), or what() of any other exception
};

// Runs f(), catching everything it throws.
template <typename F>
ModuleError guarded(F&& f) noexcept {
    try {
        f();
        return {};
    } catch (const InputError& e) {
        return {true, true, e.where(), e.message()};
    } catch (const std::exception& e) {
        return {true, false, {}, e.what()};
    } catch (...) {
        return {true, false, {}, "unknown exception"};
    }
}

// Throws what `error` holds: InputError (input) or std::runtime_error; nothing when it did not fail.
void rethrow(const ModuleError& error);

}  // namespace heliograph
