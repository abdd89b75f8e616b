#include "formats/ktx2/vk_format.h"

#include <algorithm>
#include <array>
#include <bit>
#include <stdexcept>

#include "formats/ktx2/size_math.h"

namespace heliograph::ktx2 {
namespace {

constexpr std::array<FormatInfo, 10> kFormats = {{
    {format::R8G8B8A8_UNORM, "R8G8B8A8_UNORM", 4, 1, false, false},
    {format::R8G8B8A8_SRGB, "R8G8B8A8_SRGB", 4, 1, false, true},
    {format::R16_SFLOAT, "R16_SFLOAT", 1, 2, true, false},
    {format::R16G16_SFLOAT, "R16G16_SFLOAT", 2, 2, true, false},
    {format::R16G16B16_SFLOAT, "R16G16B16_SFLOAT", 3, 2, true, false},
    {format::R16G16B16A16_SFLOAT, "R16G16B16A16_SFLOAT", 4, 2, true, false},
    {format::R32_SFLOAT, "R32_SFLOAT", 1, 4, true, false},
    {format::R32G32_SFLOAT, "R32G32_SFLOAT", 2, 4, true, false},
    {format::R32G32B32_SFLOAT, "R32G32B32_SFLOAT", 3, 4, true, false},
    {format::R32G32B32A32_SFLOAT, "R32G32B32A32_SFLOAT", 4, 4, true, false},
}};

}  // namespace

std::optional<FormatInfo> findFormat(std::uint32_t vkFormat) {
    auto it = std::find_if(kFormats.begin(), kFormats.end(),
                           [&](const FormatInfo& f) { return f.vkFormat == vkFormat; });
    if (it == kFormats.end()) return std::nullopt;
    return *it;
}

const FormatInfo& formatInfo(std::uint32_t vkFormat) {
    for (const FormatInfo& f : kFormats)
        if (f.vkFormat == vkFormat) return f;
    throw std::invalid_argument("unsupported vkFormat " + formatName(vkFormat));
}

std::uint32_t bytesPerTexel(std::uint32_t vkFormat) { return formatInfo(vkFormat).bytesPerTexel(); }

std::string formatName(std::uint32_t vkFormat) {
    if (auto f = findFormat(vkFormat)) return f->name;
    return "VK_FORMAT_" + std::to_string(vkFormat);
}

std::uint64_t levelByteSize(std::uint32_t vkFormat, std::uint32_t width, std::uint32_t height,
                            std::uint32_t faces, std::uint32_t level) {
    auto size = detail::levelByteSize128(bytesPerTexel(vkFormat), width, height, faces, level);
    if (!size) throw std::overflow_error("KTX2 level size does not fit in 64 bits");
    return *size;
}

std::uint32_t maxLevelCount(std::uint32_t width, std::uint32_t height) {
    const std::uint32_t largest = std::max({width, height, 1u});
    return static_cast<std::uint32_t>(std::bit_width(largest));
}

}  // namespace heliograph::ktx2
