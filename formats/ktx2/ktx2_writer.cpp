#include "formats/ktx2/ktx2_writer.h"

#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "formats/ktx2/byte_io.h"
#include "formats/ktx2/dfd.h"
#include "formats/ktx2/ktx2_layout.h"
#include "formats/ktx2/size_math.h"
#include "formats/ktx2/vk_format.h"
#include "pipeline/core/atomic_file.h"

#ifndef HELIOGRAPH_VERSION
#define HELIOGRAPH_VERSION "unknown"
#endif

namespace heliograph::ktx2 {
namespace {

using namespace detail;

void validate(const Texture& t) {
    auto fail = [](const std::string& why) { throw std::invalid_argument("cannot encode KTX2: " + why); };
    if (!findFormat(t.vkFormat)) fail("unsupported vkFormat " + formatName(t.vkFormat));
    if (t.width == 0 || t.height == 0) fail(fmt::format("zero size {}x{}", t.width, t.height));
    if (t.faceCount != 1 && t.faceCount != 6) fail(fmt::format("faceCount {} (must be 1 or 6)", t.faceCount));
    if (t.faceCount == 6 && t.width != t.height)
        fail(fmt::format("cube faces must be square, not {}x{}", t.width, t.height));
    if (t.levelCount == 0 || t.levelCount > maxLevelCount(t.width, t.height))
        fail(fmt::format("levelCount {} for {}x{}", t.levelCount, t.width, t.height));
    if (t.levels.size() != t.levelCount)
        fail(fmt::format("{} levels given, levelCount is {}", t.levels.size(), t.levelCount));
    for (std::uint32_t i = 0; i < t.levelCount; ++i) {
        const std::uint64_t want = levelByteSize(t.vkFormat, t.width, t.height, t.faceCount, i);
        if (t.levels[i].size() != want)
            fail(fmt::format("level {} has {} bytes, {} expected", i, t.levels[i].size(), want));
    }
    for (const auto& [key, value] : t.keyValues) {
        if (key.empty() || key.find('\0') != std::string::npos) fail("empty key or key containing NUL");
        if (key == "KTXcubemapIncomplete") fail("KTXcubemapIncomplete: only complete cubes are written");
    }
}

void padTo(std::vector<std::uint8_t>& out, std::uint64_t alignment) {
    out.resize(alignUp(out.size(), alignment), 0);
}

// keyAndValueByteLength, "key\0value\0", padding to 4; std::map already orders keys byte-wise,
// which is the order the spec requires.
std::vector<std::uint8_t> makeKeyValueData(std::map<std::string, std::string> keyValues) {
    keyValues["KTXwriter"] = writerName();
    std::vector<std::uint8_t> out;
    for (const auto& [key, value] : keyValues) {
        putU32(out, static_cast<std::uint32_t>(key.size() + 1 + value.size() + 1));
        out.insert(out.end(), key.begin(), key.end());
        out.push_back(0);
        out.insert(out.end(), value.begin(), value.end());
        out.push_back(0);
        padTo(out, 4);
    }
    return out;
}

}  // namespace

const char* writerName() { return "heliograph " HELIOGRAPH_VERSION; }

std::vector<std::uint8_t> encode(const Texture& t) {
    validate(t);
    const FormatInfo& format = formatInfo(t.vkFormat);
    const std::vector<std::uint8_t> dfdBytes = makeBasicDfd(format);
    const std::vector<std::uint8_t> kvdBytes = makeKeyValueData(t.keyValues);

    std::vector<std::uint8_t> out(kIdentifier.begin(), kIdentifier.end());
    putU32(out, t.vkFormat);
    putU32(out, format.componentBytes);  // typeSize
    putU32(out, t.width);
    putU32(out, t.height);
    putU32(out, 0);  // pixelDepth: not a 3D texture
    putU32(out, 0);  // layerCount: not an array
    putU32(out, t.faceCount);
    putU32(out, t.levelCount);
    putU32(out, 0);  // supercompressionScheme: none

    const std::uint64_t dfdOffset = kHeaderBytes + kLevelIndexEntryBytes * t.levelCount;
    const std::uint64_t kvdOffset = dfdOffset + dfdBytes.size();
    putU32(out, static_cast<std::uint32_t>(dfdOffset));
    putU32(out, static_cast<std::uint32_t>(dfdBytes.size()));
    putU32(out, static_cast<std::uint32_t>(kvdOffset));
    putU32(out, static_cast<std::uint32_t>(kvdBytes.size()));
    putU64(out, 0);  // sgdByteOffset: no supercompression global data
    putU64(out, 0);  // sgdByteLength

    const std::size_t levelIndexAt = out.size();
    out.resize(out.size() + kLevelIndexEntryBytes * t.levelCount, 0);  // patched below
    out.insert(out.end(), dfdBytes.begin(), dfdBytes.end());
    out.insert(out.end(), kvdBytes.begin(), kvdBytes.end());

    // Smallest mip first: a streaming reader can show a coarse image before the rest arrives.
    const std::uint64_t alignment = levelAlignment(format.bytesPerTexel());
    for (std::uint32_t i = t.levelCount; i-- > 0;) {
        padTo(out, alignment);
        const std::uint64_t offset = out.size();
        const std::uint64_t length = t.levels[i].size();
        out.insert(out.end(), t.levels[i].begin(), t.levels[i].end());
        const std::size_t entry = levelIndexAt + kLevelIndexEntryBytes * i;
        patchU64(out, entry, offset);
        patchU64(out, entry + 8, length);
        patchU64(out, entry + 16, length);  // uncompressedByteLength == byteLength without supercompression
    }
    return out;
}

void writeFile(const std::filesystem::path& path, const Texture& texture) {
    writeFileAtomic(path, encode(texture));
}

}  // namespace heliograph::ktx2
