// Reading KTX 2.0 files written by Heliograph or any conforming writer, within what Texture can
// hold: 2D or cube, no array layers, no depth, no supercompression, a format from vk_format.h.
// The reader trusts nothing in the file: every size and offset is checked (in 64/128-bit
// arithmetic) against the file before it is used, so garbage gives an InputError, never an
// out-of-range read or an allocation the file's own size does not justify. Parts may not overlap,
// levels must be aligned, and the DFD must describe vkFormat. Not judged, because they do not
// change what the bytes mean and other writers differ: key order, DFD primaries, sample ranges.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "formats/ktx2/texture.h"

namespace heliograph::ktx2 {

// bytes:         the whole file.
// nameForErrors: the file name the InputError messages start with.
// A file with levelCount 0 ("generate mips at load") comes back with levelCount 1.
Texture decode(std::span<const std::uint8_t> bytes, const std::string& nameForErrors);

// Reads and decodes a file; a missing or unreadable file is an InputError too.
Texture readFile(const std::filesystem::path& path);

}  // namespace heliograph::ktx2
