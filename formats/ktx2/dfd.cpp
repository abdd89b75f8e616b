#include "formats/ktx2/dfd.h"

#include <fmt/format.h>

#include "formats/ktx2/byte_io.h"
#include "pipeline/core/error.h"

namespace heliograph::ktx2 {
namespace {

constexpr std::uint8_t kChannelIds[4] = {dfd::kChannelR, dfd::kChannelG, dfd::kChannelB, dfd::kChannelA};

struct Sample {
    std::uint32_t bitOffset;
    std::uint32_t bitLength;   // the real length; stored as length - 1
    std::uint8_t channelType;  // channel id | qualifiers
    std::uint32_t lower, upper;
};

Sample expectedSample(const FormatInfo& format, std::uint32_t channel) {
    Sample s{};
    s.bitOffset = channel * format.componentBytes * 8;
    s.bitLength = format.componentBytes * 8;
    s.channelType = kChannelIds[channel];
    if (format.isFloat) {
        s.channelType |= dfd::kQualifierFloat | dfd::kQualifierSigned;
        s.lower = 0xBF800000u;  // -1.0f: the DFD's "normalised" range of a float channel
        s.upper = 0x3F800000u;  // +1.0f
    } else {
        s.lower = 0;
        s.upper = (1u << s.bitLength) - 1;
    }
    // In an sRGB format only colour is sRGB-encoded; the alpha sample says it is linear.
    if (format.isSrgb && kChannelIds[channel] == dfd::kChannelA) s.channelType |= dfd::kQualifierLinear;
    return s;
}

}  // namespace

std::vector<std::uint8_t> makeBasicDfd(const FormatInfo& format) {
    using namespace detail;
    const std::uint32_t blockBytes = dfd::kBasicBlockHeaderBytes + dfd::kSampleBytes * format.channels;
    std::vector<std::uint8_t> out;
    putU32(out, 4 + blockBytes);                            // dfdTotalSize includes itself
    putU32(out, 0);                                         // vendorId 0 (Khronos), descriptorType 0 (basic)
    putU32(out, dfd::kVersionNumber | (blockBytes << 16));  // versionNumber, descriptorBlockSize
    putU8(out, dfd::kModelRgbsda);
    putU8(out, dfd::kPrimariesBt709);
    putU8(out, format.isSrgb ? dfd::kTransferSrgb : dfd::kTransferLinear);
    putU8(out, dfd::kFlagsAlphaStraight);
    putU32(out, 0);  // texelBlockDimension0..3: 1x1x1x1, stored minus 1
    putU8(out, static_cast<std::uint8_t>(format.bytesPerTexel()));  // bytesPlane0
    for (int i = 1; i < 8; ++i) putU8(out, 0);                      // bytesPlane1..7
    for (std::uint32_t c = 0; c < format.channels; ++c) {
        Sample s = expectedSample(format, c);
        putU32(out,
               s.bitOffset | ((s.bitLength - 1) << 16) | (static_cast<std::uint32_t>(s.channelType) << 24));
        putU32(out, 0);  // samplePosition0..3: every sample at the texel's origin
        putU32(out, s.lower);
        putU32(out, s.upper);
    }
    return out;
}

void checkDfd(std::span<const std::uint8_t> bytes, const FormatInfo& format, const std::string& file) {
    using detail::getU32;
    auto fail = [&](const std::string& why) { throw InputError(file, "bad data format descriptor: " + why); };
    if (bytes.size() < 4 + dfd::kBasicBlockHeaderBytes) fail("too short for a basic block");
    if (getU32(bytes, 0) != bytes.size())
        fail(fmt::format("dfdTotalSize {} differs from dfdByteLength {}", getU32(bytes, 0), bytes.size()));
    const std::uint32_t word0 = getU32(bytes, 4), word1 = getU32(bytes, 8);
    if ((word0 & 0x1FFFFu) != 0 || (word0 >> 17) != 0) fail("first block is not a Khronos basic block");
    if ((word1 & 0xFFFFu) != dfd::kVersionNumber)
        fail(fmt::format("basic block version {} (expected {})", word1 & 0xFFFFu, dfd::kVersionNumber));
    const std::uint32_t blockBytes = word1 >> 16;
    if (blockBytes < dfd::kBasicBlockHeaderBytes || blockBytes > bytes.size() - 4 ||
        (blockBytes - dfd::kBasicBlockHeaderBytes) % dfd::kSampleBytes != 0)
        fail(fmt::format("descriptorBlockSize {} is inconsistent", blockBytes));
    const std::uint32_t samples = (blockBytes - dfd::kBasicBlockHeaderBytes) / dfd::kSampleBytes;

    const std::size_t block = 4;
    const std::uint8_t model = bytes[block + 8], transfer = bytes[block + 10];
    if (model != dfd::kModelRgbsda) fail(fmt::format("colour model {} (expected RGBSDA)", model));
    const std::uint8_t wantTransfer = format.isSrgb ? dfd::kTransferSrgb : dfd::kTransferLinear;
    if (transfer != wantTransfer)
        fail(fmt::format("transfer function {} does not match {} (expected {})", transfer, format.name,
                         wantTransfer));
    if (getU32(bytes, block + 12) != 0) fail("texel blocks larger than 1x1 are not supported");
    if (bytes[block + 16] != format.bytesPerTexel())
        fail(fmt::format("bytesPlane0 {} does not match {} ({} bytes per texel)", bytes[block + 16],
                         format.name, format.bytesPerTexel()));
    if (samples != format.channels)
        fail(fmt::format("{} samples for {}, which has {} channels", samples, format.name, format.channels));

    for (std::uint32_t c = 0; c < samples; ++c) {
        const std::size_t at = block + dfd::kBasicBlockHeaderBytes + c * dfd::kSampleBytes;
        const std::uint32_t w = getU32(bytes, at);
        const Sample want = expectedSample(format, c);
        const std::uint32_t bitOffset = w & 0xFFFFu, bitLength = ((w >> 16) & 0xFFu) + 1;
        const std::uint8_t channelType = static_cast<std::uint8_t>(w >> 24);
        const bool isFloat = (channelType & dfd::kQualifierFloat) != 0;
        if (bitOffset != want.bitOffset || bitLength != want.bitLength ||
            (channelType & 0x0F) != kChannelIds[c] || isFloat != format.isFloat)
            fail(fmt::format("sample {} (channel {}, bits {}+{}{}) does not match {}", c, channelType & 0x0F,
                             bitOffset, bitLength, isFloat ? ", float" : "", format.name));
    }
}

}  // namespace heliograph::ktx2
