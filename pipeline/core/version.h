// The version every output names ("heliograph" in manifests and reports, --version): CMake's
// PROJECT_VERSION, compiled into version.cpp alone (so a new version rebuilds one file), never
// written by hand.
#pragma once

namespace heliograph {
extern const char* const kVersion;
}  // namespace heliograph
