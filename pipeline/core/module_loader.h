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

// The function table a module exports: `entrySymbol` is a `const Table* ()`, and the table is
// this build's when its `abi` equals `abi`. Null when the module is from another build (each
// caller says so in its own terms); InputError as moduleSymbol when it cannot be loaded.
template <typename Table>
const Table* moduleTable(const std::string& fileName, const std::string& entrySymbol, int abi) {
    using Entry = const Table* (*)();
    const Table* table = reinterpret_cast<Entry>(moduleSymbol(fileName, entrySymbol))();
    return table && table->abi == abi ? table : nullptr;
}

}  // namespace heliograph
