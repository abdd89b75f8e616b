// Optional parts of heliograph built as modules (shared objects loaded with dlopen on first use):
// image files (OpenImageIO), the video encoder (FFmpeg) and colour management (OpenColorIO).
// Linking those libraries into the binary would load them, and everything they depend on, at
// every process start; as modules they cost nothing until a command reads or writes an image,
// makes a video or asks for a managed colour space.
#pragma once

#include <string>

namespace heliograph {

// The address of `symbol` in module `fileName` (e.g. "libheliograph_video.so"), looked for beside
// the running executable, then in ../lib/heliograph from it (an installed layout), then in the
// build directory heliograph was built in. Loaded once per process and never unloaded.
// InputError naming the module when it cannot be found or loaded (see module_call.h for calls).
void* moduleSymbol(const std::string& fileName, const std::string& symbol);

}  // namespace heliograph
