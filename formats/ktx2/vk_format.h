// The Vulkan formats Heliograph stores in KTX2 files, and the facts about each that the
// container needs: texel size, component size (the header's typeSize), channel layout, transfer.
// Values are VkFormat numbers; this header deliberately does not include Vulkan (formats/ never
// does), so the few we use are spelled out here.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace heliograph::ktx2 {

namespace format {
inline constexpr std::uint32_t R8G8B8A8_UNORM = 37;
inline constexpr std::uint32_t R8G8B8A8_SRGB = 43;
inline constexpr std::uint32_t R16_SFLOAT = 76;
inline constexpr std::uint32_t R16G16_SFLOAT = 83;
inline constexpr std::uint32_t R16G16B16_SFLOAT = 90;
inline constexpr std::uint32_t R16G16B16A16_SFLOAT = 97;
inline constexpr std::uint32_t R32_SFLOAT = 100;
inline constexpr std::uint32_t R32G32_SFLOAT = 103;
inline constexpr std::uint32_t R32G32B32_SFLOAT = 106;
inline constexpr std::uint32_t R32G32B32A32_SFLOAT = 109;
}  // namespace format

// Uncompressed formats only: every texel is one block of 1x1x1, components in R, G, B, A order.
struct FormatInfo {
    std::uint32_t vkFormat = 0;
    const char* name = "";             // without the VK_FORMAT_ prefix
    std::uint32_t channels = 0;        // 1..4, in R G B A order
    std::uint32_t componentBytes = 0;  // the header's typeSize
    bool isFloat = false;              // SFLOAT; otherwise UNORM
    bool isSrgb = false;               // colour channels sRGB-encoded, alpha linear
    std::uint32_t bytesPerTexel() const { return channels * componentBytes; }
};

// nullopt when Heliograph does not handle the format.
std::optional<FormatInfo> findFormat(std::uint32_t vkFormat);

// The format's description; throws std::invalid_argument for an unsupported format.
const FormatInfo& formatInfo(std::uint32_t vkFormat);

// Bytes of one texel, e.g. 8 for R16G16B16A16_SFLOAT; throws std::invalid_argument if unsupported.
std::uint32_t bytesPerTexel(std::uint32_t vkFormat);

// "R16G16B16A16_SFLOAT"; "VK_FORMAT_<n>" for a number we do not know (never throws: used in messages).
std::string formatName(std::uint32_t vkFormat);

// Bytes of mip `level` (0 = full size) of a width x height texture with `faces` faces, tightly
// packed as KTX2 stores it (no row or face padding). Throws std::invalid_argument for an
// unsupported format and std::overflow_error if the size does not fit 64 bits.
std::uint64_t levelByteSize(std::uint32_t vkFormat, std::uint32_t width, std::uint32_t height,
                            std::uint32_t faces, std::uint32_t level);

// floor(log2(max(width, height))) + 1: the length of a full mip chain.
std::uint32_t maxLevelCount(std::uint32_t width, std::uint32_t height);

}  // namespace heliograph::ktx2
