// Makers of small inputs, good and bad, that the robustness tests write into scratch directories:
// raw bytes, Radiance .hdr by hand, OpenEXR through formats/image, glb containers with any chunk
// lengths, usda text.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/test_bytes.h"

namespace heliograph::robustness {

using test::readBytes;
using test::writeBytes;
// The first `count` bytes of `path`, written to `to`.
void writePrefix(const std::filesystem::path& from, const std::filesystem::path& to, std::size_t count);

// A flat (not run-length encoded) Radiance header for `width` x `height`, rows top down.
std::string hdrHeader(long long width, long long height);
// A complete flat .hdr of a smooth gradient.
std::string hdrImage(int width, int height);
// A complete OpenEXR (RGB float, ZIP) of a smooth gradient, written through formats/image.
void writeExrImage(const std::filesystem::path& path, int width, int height);

// Finds the OpenEXR header attribute `name` ("dataWindow") and overwrites its box2i value.
// Returns false when the attribute is absent.
bool setExrBox(std::string& exr, const std::string& name, int xMin, int yMin, int xMax, int yMax);

// Offset just past the OpenEXR header (where the chunk offset table starts); 0 if unparsable.
std::size_t exrHeaderEnd(const std::string& exr);

// Declares `width` x `height` in the dataWindow of a ZIP-compressed scanline EXR written by
// writeExrImage, and grows its chunk offset table to match (every new entry pointing at the first
// chunk), so the header is self-consistent and only the size is wrong.
bool growExrWindow(std::string& exr, int width, int height);

// A binary glTF container. Lengths default to the true ones; override them to make it corrupt.
struct Glb {
    std::string json;
    std::string bin;                // empty: no BIN chunk
    std::uint32_t magic = 0x46546C67;  // "glTF"
    std::uint32_t version = 2;
    long long totalLength = -1;     // -1: the true length
    long long jsonLength = -1;      // -1: the true (padded) length
    long long binLength = -1;
    std::uint32_t jsonType = 0x4E4F534A;  // "JSON"
    std::uint32_t binType = 0x004E4942;   // "BIN\0"
    std::string bytes() const;
};

// A triangle list of `points` (xyz floats) and `indices` (uint16) as glb JSON + BIN, one mesh,
// one node. `accessorCountBoost` adds to the POSITION accessor's count (0: honest).
Glb triangleGlb(const std::vector<float>& points, const std::vector<std::uint16_t>& indices,
                int accessorCountBoost = 0);

// "#usda 1.0\n" + body.
std::string usda(const std::string& body);

// A Mesh prim "/M" with the given points, counts and indices (authored as text).
std::string usdaMesh(const std::string& points, const std::string& counts, const std::string& indices,
                     const std::string& extra = "");

// A stored zip (usdz) of the given members, each aligned to 64 bytes as USDZ requires.
std::string usdzArchive(const std::vector<std::pair<std::string, std::string>>& members);

// Deterministic pseudo-random bytes (xorshift).
inline std::string garbage(std::size_t count, unsigned seed) { return test::garbageBytes(count, seed); }

}  // namespace heliograph::robustness
