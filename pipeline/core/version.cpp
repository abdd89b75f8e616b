#include "pipeline/core/version.h"

#ifndef HELIOGRAPH_VERSION
#error "HELIOGRAPH_VERSION is CMake's PROJECT_VERSION (pipeline/core/CMakeLists.txt)"
#endif

namespace heliograph {
const char* const kVersion = HELIOGRAPH_VERSION;
}  // namespace heliograph
