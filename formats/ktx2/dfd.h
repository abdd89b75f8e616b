// The Data Format Descriptor (Khronos Data Format Specification 1.3) that a KTX2 file carries:
// one Basic descriptor block describing each channel of a texel. Readers that do not know the
// vkFormat (or distrust it) interpret texels from this, so it must agree with vkFormat exactly.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "formats/ktx2/vk_format.h"

namespace heliograph::ktx2 {

namespace dfd {
inline constexpr std::uint8_t kModelRgbsda = 1;     // KHR_DF_MODEL_RGBSDA
inline constexpr std::uint8_t kPrimariesBt709 = 1;  // KHR_DF_PRIMARIES_BT709
inline constexpr std::uint8_t kTransferLinear = 1;  // KHR_DF_TRANSFER_LINEAR
inline constexpr std::uint8_t kTransferSrgb = 2;    // KHR_DF_TRANSFER_SRGB
inline constexpr std::uint8_t kFlagsAlphaStraight = 0;
inline constexpr std::uint8_t kChannelR = 0, kChannelG = 1, kChannelB = 2, kChannelA = 15;
inline constexpr std::uint8_t kQualifierLinear = 0x10, kQualifierExponent = 0x20, kQualifierSigned = 0x40,
                              kQualifierFloat = 0x80;
inline constexpr std::uint32_t kBasicBlockHeaderBytes = 24;
inline constexpr std::uint32_t kSampleBytes = 16;
inline constexpr std::uint16_t kVersionNumber = 2;  // KHR_DF_VERSIONNUMBER_1_3
}  // namespace dfd

// The whole DFD as stored in the file: dfdTotalSize followed by one Basic block.
std::vector<std::uint8_t> makeBasicDfd(const FormatInfo& format);

// Throws InputError naming `file` unless `bytes` (the file's DFD, dfdTotalSize included) starts
// with a Basic block whose texel layout matches `format`: model RGBSDA, transfer sRGB exactly
// for *_SRGB formats, texel size, and per sample its channel, bit offset, bit length and
// float-ness. Primaries, alpha flags and sample ranges are not judged: they do not change how
// the bytes decode, and other writers fill them differently.
void checkDfd(std::span<const std::uint8_t> bytes, const FormatInfo& format, const std::string& file);

}  // namespace heliograph::ktx2
