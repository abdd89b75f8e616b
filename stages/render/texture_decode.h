// Material textures decoded for upload: any image OpenImageIO reads (a file, or bytes embedded
// in a .glb or .usdz), as RGBA8 (grey replicated, alpha 1 where the image has none), row 0 at
// the top; float images (EXR, HDR, and what formats/colour converted: linear, values past 0..1
// meaningful) as RGBA16F instead, so they are not clamped to 8 bits. Images larger than the renderer keeps are box-reduced while they are read, a band of
// rows at a time, so a 16k x 16k texture never exists in memory whole.
#pragma once

#include <cstdint>
#include <vector>

#include "formats/scene.h"

namespace heliograph::render {

// The largest side a texture keeps: a 1024^2 turntable frame samples far less, and 4096^2 RGBA8
// with mips is 85 MiB of lavapipe's 2 GiB heap.
inline constexpr std::uint32_t kMaxTextureSide = 4096;
// Larger headers are refused before any pixel is read (a corrupt or hostile file).
inline constexpr std::uint64_t kMaxTextureSourcePixels = 32768ull * 32768ull;

struct DecodedImage {
    std::uint32_t width = 0, height = 0;              // as decoded (after any reduction)
    std::uint32_t sourceWidth = 0, sourceHeight = 0;  // as stored
    std::vector<std::uint8_t> rgba8;     // 8-bit and 16-bit integer sources
    std::vector<std::uint16_t> rgba16f;  // floating-point sources (half floats), instead of rgba8
};

// Decodes `ref`, reduced by the smallest integer factor that brings both sides within maxSide
// (averaging in linear light for sRGB images, as the mips are). Throws InputError naming the
// image when it cannot be read.
DecodedImage decodeTexture(const scene::TextureRef& ref, std::uint32_t maxSide = kMaxTextureSide);

}  // namespace heliograph::render
