#include "formats/ktx2/ktx2_reader.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <vector>

#include <fmt/format.h>

#include "formats/ktx2/byte_io.h"
#include "formats/ktx2/dfd.h"
#include "formats/ktx2/ktx2_layout.h"
#include "formats/ktx2/size_math.h"
#include "formats/ktx2/vk_format.h"
#include "pipeline/core/error.h"

namespace heliograph::ktx2 {
namespace {

using namespace detail;

struct Header {
    std::uint32_t vkFormat, typeSize, width, height, depth, layerCount, faceCount, levelCount,
        supercompression;
    std::uint32_t dfdOffset, dfdLength, kvdOffset, kvdLength;
    std::uint64_t sgdOffset, sgdLength;
};

class Reader {
public:
    Reader(std::span<const std::uint8_t> bytes, const std::string& name) : bytes_(bytes), name_(name) {}

    Texture run();

private:
    [[noreturn]] void fail(const std::string& why) const { throw InputError(name_, "bad KTX2 file: " + why); }

    // [offset, offset + length) lies inside the file; `what` names the region in the message.
    std::span<const std::uint8_t> region(std::uint64_t offset, std::uint64_t length, const char* what) const {
        auto end = checkedAdd(offset, length);
        if (!end || *end > bytes_.size())
            fail(fmt::format("{} (bytes {}..+{}) runs past the end of the {}-byte file", what, offset, length,
                             bytes_.size()));
        return bytes_.subspan(static_cast<std::size_t>(offset), static_cast<std::size_t>(length));
    }

    Header readHeader() const;
    const FormatInfo& checkHeader(const Header& h) const;
    std::map<std::string, std::string> readKeyValues(std::span<const std::uint8_t> kvd) const;
    std::span<const std::uint8_t> levelData(const Header& h, const FormatInfo& f, std::uint32_t level) const;
    void checkDisjoint(const Header& h, const std::vector<std::span<const std::uint8_t>>& levels) const;

    std::span<const std::uint8_t> bytes_;
    const std::string& name_;
};

Header Reader::readHeader() const {
    if (bytes_.size() < kHeaderBytes)
        fail(fmt::format("{} bytes is shorter than the {}-byte header", bytes_.size(), kHeaderBytes));
    if (!std::equal(kIdentifier.begin(), kIdentifier.end(), bytes_.begin()))
        fail("wrong file identifier (not a KTX 2.0 file)");
    Header h{};
    h.vkFormat = getU32(bytes_, kVkFormatAt);
    h.typeSize = getU32(bytes_, kTypeSizeAt);
    h.width = getU32(bytes_, kPixelWidthAt);
    h.height = getU32(bytes_, kPixelHeightAt);
    h.depth = getU32(bytes_, kPixelDepthAt);
    h.layerCount = getU32(bytes_, kLayerCountAt);
    h.faceCount = getU32(bytes_, kFaceCountAt);
    h.levelCount = getU32(bytes_, kLevelCountAt);
    h.supercompression = getU32(bytes_, kSupercompressionAt);
    h.dfdOffset = getU32(bytes_, kDfdOffsetAt);
    h.dfdLength = getU32(bytes_, kDfdLengthAt);
    h.kvdOffset = getU32(bytes_, kKvdOffsetAt);
    h.kvdLength = getU32(bytes_, kKvdLengthAt);
    h.sgdOffset = getU64(bytes_, kSgdOffsetAt);
    h.sgdLength = getU64(bytes_, kSgdLengthAt);
    return h;
}

const FormatInfo& Reader::checkHeader(const Header& h) const {
    if (!findFormat(h.vkFormat)) fail(fmt::format("unsupported vkFormat {}", formatName(h.vkFormat)));
    const FormatInfo& f = formatInfo(h.vkFormat);
    if (h.typeSize != f.componentBytes)
        fail(fmt::format("typeSize {} for {} (expected {})", h.typeSize, f.name, f.componentBytes));
    if (h.width == 0 || h.height == 0)
        fail(fmt::format("size {}x{}: 1D and empty textures are not supported", h.width, h.height));
    if (h.depth != 0) fail(fmt::format("pixelDepth {}: 3D textures are not supported", h.depth));
    if (h.layerCount != 0) fail(fmt::format("layerCount {}: array textures are not supported", h.layerCount));
    if (h.faceCount != 1 && h.faceCount != 6) fail(fmt::format("faceCount {} (must be 1 or 6)", h.faceCount));
    if (h.faceCount == 6 && h.width != h.height)
        fail(fmt::format("cube map faces are {}x{}, not square", h.width, h.height));
    if (h.levelCount > maxLevelCount(h.width, h.height))
        fail(fmt::format("levelCount {} exceeds the {} levels of a {}x{} mip chain", h.levelCount,
                         maxLevelCount(h.width, h.height), h.width, h.height));
    if (h.supercompression != 0)
        fail(fmt::format("supercompressionScheme {} is not supported", h.supercompression));
    if (h.sgdLength != 0 || h.sgdOffset != 0) fail("supercompression global data without supercompression");
    return f;
}

std::map<std::string, std::string> Reader::readKeyValues(std::span<const std::uint8_t> kvd) const {
    std::map<std::string, std::string> out;
    std::size_t at = 0;
    while (at < kvd.size()) {
        if (kvd.size() - at < 4) fail("key/value data ends inside a length field");
        const std::uint32_t length = getU32(kvd, at);
        at += 4;
        if (length > kvd.size() - at)
            fail(fmt::format("key/value entry of {} bytes runs past the key/value data", length));
        const auto entry = kvd.subspan(at, length);
        const auto nul = std::find(entry.begin(), entry.end(), std::uint8_t{0});
        if (nul == entry.end()) fail("key without terminating NUL");
        std::string key(entry.begin(), nul);
        if (key.empty()) fail("empty key in key/value data");
        std::string value(nul + 1, entry.end());
        if (!value.empty() && value.back() == '\0') value.pop_back();  // text values end in NUL
        if (!out.emplace(std::move(key), std::move(value)).second) fail("duplicate key in key/value data");
        // valuePadding to a multiple of 4 is part of kvdByteLength; tolerate a final entry
        // whose padding was left off, since nothing follows it.
        at = static_cast<std::size_t>(std::min<std::uint64_t>(alignUp(at + length, 4), kvd.size()));
    }
    return out;
}

std::span<const std::uint8_t> Reader::levelData(const Header& h, const FormatInfo& f,
                                                std::uint32_t level) const {
    const std::uint64_t entryAt = kHeaderBytes + kLevelIndexEntryBytes * level;  // checked by run()
    const std::uint64_t offset = getU64(bytes_, entryAt);
    const std::uint64_t length = getU64(bytes_, entryAt + 8);
    const std::uint64_t uncompressed = getU64(bytes_, entryAt + 16);
    // Compare the declared size with what the header implies before touching the data: a huge
    // declared size then fails here, or on the file-size check below, before anything is allocated.
    auto want = levelByteSize128(f.bytesPerTexel(), h.width, h.height, h.faceCount, level);
    if (!want || length != *want)
        fail(fmt::format("level {} byteLength {} differs from the {} bytes of a {}x{}x{} {} level", level,
                         length, want ? fmt::format("{}", *want) : std::string("2^64+"),
                         mipDimension(h.width, level), mipDimension(h.height, level), h.faceCount, f.name));
    if (uncompressed != length)
        fail(fmt::format("level {} uncompressedByteLength {} differs from byteLength {}", level, uncompressed,
                         length));
    if (offset % levelAlignment(f.bytesPerTexel()) != 0)
        fail(fmt::format("level {} offset {} is not aligned to {}", level, offset,
                         levelAlignment(f.bytesPerTexel())));
    return region(offset, length, "level data");
}

// Header + index, DFD, key/value data and levels are separate parts of the file. Overlapping
// ones would each pass the bounds checks yet mean the file is not what it claims to be (two
// levels sharing bytes, a level that is also the DFD), so they are refused.
void Reader::checkDisjoint(const Header& h, const std::vector<std::span<const std::uint8_t>>& levels) const {
    struct Part {
        std::uint64_t begin, end;
        std::string name;
    };
    std::vector<Part> parts;
    parts.push_back({0, kHeaderBytes + kLevelIndexEntryBytes * levels.size(), "the header and level index"});
    parts.push_back({h.dfdOffset, std::uint64_t(h.dfdOffset) + h.dfdLength, "the data format descriptor"});
    if (h.kvdLength != 0)
        parts.push_back({h.kvdOffset, std::uint64_t(h.kvdOffset) + h.kvdLength, "the key/value data"});
    for (std::size_t i = 0; i < levels.size(); ++i) {
        const auto begin = static_cast<std::uint64_t>(levels[i].data() - bytes_.data());
        if (!levels[i].empty())
            parts.push_back({begin, begin + levels[i].size(), fmt::format("level {}", i)});
    }
    std::sort(parts.begin(), parts.end(), [](const Part& a, const Part& b) { return a.begin < b.begin; });
    for (std::size_t i = 1; i < parts.size(); ++i)
        if (parts[i].begin < parts[i - 1].end)
            fail(fmt::format("{} (bytes {}..{}) overlaps {} (bytes {}..{})", parts[i].name, parts[i].begin,
                             parts[i].end, parts[i - 1].name, parts[i - 1].begin, parts[i - 1].end));
}

Texture Reader::run() {
    const Header h = readHeader();
    const FormatInfo& f = checkHeader(h);
    // levelCount 0 asks the loader to generate mips; exactly one level is stored.
    const std::uint32_t levels = std::max(h.levelCount, 1u);
    region(kHeaderBytes, kLevelIndexEntryBytes * levels, "level index");

    if (h.dfdLength == 0) fail("no data format descriptor");
    checkDfd(region(h.dfdOffset, h.dfdLength, "data format descriptor"), f, name_);

    Texture t;
    t.vkFormat = h.vkFormat;
    t.width = h.width;
    t.height = h.height;
    t.faceCount = h.faceCount;
    t.levelCount = levels;
    if (h.kvdLength != 0) t.keyValues = readKeyValues(region(h.kvdOffset, h.kvdLength, "key/value data"));
    if (t.keyValues.count("KTXcubemapIncomplete"))
        fail("incomplete cube maps (KTXcubemapIncomplete) are not supported");
    // Every level is validated before any is copied, so a bad last entry costs no allocation.
    std::vector<std::span<const std::uint8_t>> data;
    for (std::uint32_t i = 0; i < levels; ++i) data.push_back(levelData(h, f, i));
    checkDisjoint(h, data);
    t.levels.reserve(levels);
    for (auto level : data) t.levels.emplace_back(level.begin(), level.end());
    return t;
}

}  // namespace

Texture decode(std::span<const std::uint8_t> bytes, const std::string& nameForErrors) {
    return Reader(bytes, nameForErrors).run();
}

Texture readFile(const std::filesystem::path& path) {
    std::error_code ec;
    std::ifstream in;
    if (std::filesystem::is_regular_file(path, ec)) in.open(path, std::ios::binary);
    if (!in.is_open()) throw InputError(path.string(), "cannot open KTX2 file");
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw InputError(path.string(), "cannot read KTX2 file");
    return decode(bytes, path.string());
}

}  // namespace heliograph::ktx2
