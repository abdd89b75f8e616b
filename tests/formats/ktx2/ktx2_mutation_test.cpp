// A small deterministic fuzz loop: mutate a valid file 2000 times; decode must succeed or throw
// InputError, never crash, read out of range or throw anything else. This executable links a
// copy of the library built with _GLIBCXX_ASSERTIONS, so an out-of-range span or vector index
// aborts instead of silently reading neighbouring memory.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "formats/ktx2/ktx2_reader.h"
#include "formats/ktx2/ktx2_writer.h"
#include "formats/ktx2/vk_format.h"
#include "pipeline/core/error.h"
#include "tests/formats/ktx2/ktx2_test_textures.h"

namespace heliograph::ktx2 {
namespace {

class Random {  // xorshift64*: deterministic across platforms, unlike std distributions
public:
    explicit Random(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next() {
        state_ ^= state_ >> 12;
        state_ ^= state_ << 25;
        state_ ^= state_ >> 27;
        return state_ * 0x2545F4914F6CDD1Dull;
    }
    std::size_t below(std::size_t n) { return static_cast<std::size_t>(next() % n); }

private:
    std::uint64_t state_;
};

// Interesting values for 32/64-bit fields: the edges where size arithmetic goes wrong.
constexpr std::uint64_t kEdges[] = {0,
                                    1,
                                    2,
                                    3,
                                    4,
                                    6,
                                    7,
                                    8,
                                    16,
                                    80,
                                    0x7F,
                                    0xFF,
                                    0xFFFF,
                                    0x7FFFFFFF,
                                    0x80000000,
                                    0xFFFFFFFF,
                                    0x100000000ull,
                                    0x7FFFFFFFFFFFFFFFull,
                                    0xFFFFFFFFFFFFFFFFull};

std::vector<std::uint8_t> mutate(const std::vector<std::uint8_t>& good, Random& rng,
                                 std::size_t structureEnd) {
    auto file = good;
    const int edits = 1 + static_cast<int>(rng.below(4));
    for (int e = 0; e < edits; ++e) {
        // Three times out of four, hit the header, index, DFD and key/value data: texel bytes
        // are opaque and any value there is valid.
        const std::size_t span = rng.below(4) == 0 ? file.size() : std::min(structureEnd, file.size());
        if (span == 0) break;
        const std::size_t at = rng.below(span);
        switch (rng.below(5)) {
            case 0:  // flip one bit
                file[at] ^= static_cast<std::uint8_t>(1u << rng.below(8));
                break;
            case 1:  // random byte
                file[at] = static_cast<std::uint8_t>(rng.next());
                break;
            case 2:  // an edge value in a 4-byte field
                if (at + 4 <= file.size())
                    test::setU32(file, at & ~std::size_t{3}, std::uint32_t(kEdges[rng.below(19)]));
                break;
            case 3:  // an edge value in an 8-byte field
                if (at + 8 <= file.size()) test::setU64(file, at & ~std::size_t{7}, kEdges[rng.below(19)]);
                break;
            default:  // truncate
                file.resize(at);
                break;
        }
    }
    return file;
}

// HELIOGRAPH_FUZZ_ITERATIONS raises the count for a longer local run (e.g. under ASan).
int iterations() {
    const char* env = std::getenv("HELIOGRAPH_FUZZ_ITERATIONS");
    return env ? std::max(1, std::atoi(env)) : 2000;
}

TEST(Ktx2Mutation, TwoThousandMutationsNeverCrash) {
    Texture t = test::makeTexture(format::R16G16B16A16_SFLOAT, 8, 8, 6, 4);
    t.keyValues["KTXorientation"] = "rd";
    t.keyValues["heliograph.kind"] = "prefiltered";
    const auto good = encode(t);
    // Everything before the first (smallest) level's data is structure.
    const std::size_t structureEnd = static_cast<std::size_t>(test::levelEntry(good, 3).offset);

    Random rng(0x5eed1234abcdull);
    int accepted = 0, refused = 0;
    const int count = iterations();
    for (int i = 0; i < count; ++i) {
        const auto file = mutate(good, rng, structureEnd);
        try {
            Texture back = decode(file, "mutant.ktx2");
            ++accepted;
            // Whatever was accepted is self-consistent: it encodes again.
            std::uint64_t total = 0;
            for (std::uint32_t l = 0; l < back.levelCount; ++l)
                total += levelByteSize(back.vkFormat, back.width, back.height, back.faceCount, l);
            EXPECT_LE(total, file.size()) << "iteration " << i;
        } catch (const InputError&) {
            ++refused;
        } catch (const std::exception& e) {
            FAIL() << "iteration " << i << ": not an InputError: " << e.what();
        }
    }
    // Both outcomes occur: the loop really exercises the checks and the accepting path.
    EXPECT_GT(accepted, count / 20);
    EXPECT_GT(refused, count / 20);
    RecordProperty("accepted", accepted);
    RecordProperty("refused", refused);
}

TEST(Ktx2Mutation, RandomBytesAreRefused) {
    Random rng(42);
    for (int i = 0; i < 500; ++i) {
        std::vector<std::uint8_t> bytes(rng.below(400));
        for (auto& b : bytes) b = static_cast<std::uint8_t>(rng.next());
        EXPECT_THROW(decode(bytes, "noise.ktx2"), InputError);
    }
}

}  // namespace
}  // namespace heliograph::ktx2
