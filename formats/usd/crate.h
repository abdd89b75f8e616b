// Binary USD layers ("crate", .usdc, and .usd files that start with PXR-USDC), read into the same
// Layer as usda text (layer.h), so composition, variants, payloads and bindings need not know
// which they came from. The format is OpenUSD's (pxr/usd/sdf/crateFile.cpp); files of crate
// versions 0.0.1 to 0.11.0 read. The structural sections are read when the layer opens; numeric
// arrays are decoded when first used.
#pragma once

#include "formats/usd/layer.h"
#include "formats/usd/shared_bytes.h"

#include <memory>
#include <string>
#include <string_view>

namespace heliograph::usd {

// Whether `bytes` start with the crate magic: the test that decides crate versus text, never the
// file's extension.
inline bool isCrate(std::string_view bytes) { return bytes.substr(0, 8) == "PXR-USDC"; }

// Reads a crate layer. `identifier` names it in errors and becomes Layer::path. Throws InputError
// ("corrupt binary USD (crate) file: ..." saying what and at which byte, or "unsupported ..." for
// a newer version). The layer keeps `bytes` alive.
std::shared_ptr<Layer> readCrate(SharedBytes bytes, const std::string& identifier);

}  // namespace heliograph::usd
