// The neutral scene model as bytes, for the Import and Subdivide artifacts: a versioned,
// little-endian, length-prefixed binary layout that round-trips every field of scene::Scene
// exactly (floats as their bits). decodeScene trusts nothing: every count is checked against
// the bytes left, so a damaged artifact throws instead of reading out of range.
#pragma once

#include "formats/scene.h"

#include <cstdint>
#include <span>
#include <vector>

namespace heliograph::turntable {

std::vector<std::uint8_t> encodeScene(const scene::Scene& scene);
// Throws std::runtime_error for truncated, oversized or foreign data.
scene::Scene decodeScene(std::span<const std::uint8_t> bytes);

}  // namespace heliograph::turntable
