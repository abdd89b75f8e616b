#include "pipeline/core/module_call.h"

#include <stdexcept>

namespace heliograph {

void rethrow(const ModuleError& error) {
    if (!error.failed) return;
    if (error.input) throw InputError(error.where, error.message);
    throw std::runtime_error(error.message);
}

}  // namespace heliograph
