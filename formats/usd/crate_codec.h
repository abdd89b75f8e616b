// The two compression schemes of the crate format (OU pxr/base/tf/fastCompression.cpp,
// pxr/usd/sdf/integerCoding.cpp): LZ4 blocks framed by a chunk count, and crate's integer
// coding of the later versions (differences, a most common value, 2-bit codes, 8/16/32-bit or
// 16/32/64-bit values), LZ4-compressed. Both decoders check every byte they read.
#pragma once

#include "formats/usd/crate_cursor.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace heliograph::usd {

// TfFastCompression: byte 0 is the chunk count (0: the rest is one LZ4 block; else that many
// blocks, each after its int32 size). Decompresses into at most `maxOutput` bytes. Throws
// CrateFormatError naming `what` on a corrupt stream.
std::string decompressLz4(std::string_view compressed, std::uint64_t maxOutput, const char* what);

// The most bytes `compressedBytes` of LZ4 can expand to (a match adds at most 255 bytes per input
// byte), so sizes declared in a file can be checked before anything is allocated.
std::uint64_t lz4ExpansionBound(std::uint64_t compressedBytes);

// Decodes `count` integers of crate's integer coding from `encoded` (already decompressed).
void decodeIntegers(std::string_view encoded, std::uint32_t* out, std::uint64_t count, const char* what);
void decodeIntegers(std::string_view encoded, std::uint64_t* out, std::uint64_t count, const char* what);

// At the cursor: a uint64 compressed size, then that many bytes of LZ4-compressed integer coding
// for `count` integers (OU _CompressedIntsReader). `count` is checked against what the compressed
// size can hold before it sizes the result.
std::vector<std::uint32_t> readCompressedInts32(CrateCursor& at, std::uint64_t count, const char* what);
std::vector<std::uint64_t> readCompressedInts64(CrateCursor& at, std::uint64_t count, const char* what);

}  // namespace heliograph::usd
