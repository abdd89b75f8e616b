// `heliograph inspect` on binary USD (crate) files it must refuse, each made from a real file
// OpenUSD wrote (TextureTransformTest.usdc, crate 0.8.0, compressed sections; and a crate 0.0.1
// file with plain ones) by one fault: truncations, offsets and sizes past the end, counts that
// overflow, bad LZ4 streams, cycles and bad indices in the path tree, bad specs, and values that
// point outside the file or contain themselves. Each is refused with exit status 2 and one stderr
// line naming the file, nothing on stdout.
#include <gtest/gtest.h>

#include <functional>

#include "tests/robustness/bad_files.h"
#include "tests/robustness/crate_surgery.h"
#include "tests/robustness/refusal.h"
#include "tests/support/test_paths.h"

namespace heliograph::robustness {
namespace {

namespace fs = std::filesystem;

struct BadCrate {
    std::string name;
    std::string bytes;
    std::string needle;  // a phrase the message must contain
    std::string file = "scene.usdc";
};
void PrintTo(const BadCrate& c, std::ostream* os) { *os << c.name; }

constexpr std::uint64_t kHuge = 1ull << 62;

// Value type numbers (OU crateDataTypes.h).
enum : int { Int = 3, String = 10, Token = 11, Vec3f = 24, Dictionary = 31, PathListOp = 34, ReferenceListOp = 35,
             TokenVector = 41, TimeSamples = 46, DoubleVector = 48, Spline = 59 };

int repType(std::uint64_t rep) { return static_cast<int>(rep >> 48 & 0xff); }
bool repArray(std::uint64_t rep) { return rep >> 63; }

class Cases {
public:
    Cases(const fs::path& assets) {
        const fs::path crate = assets / "usd" / "crate";
        modern_ = readBytes(crate / "TextureTransformTest" / "TextureTransformTest.usdc");
        old_ = readBytes(crate / "openusd" / "usdImaging__bin__testusdview__testUsdviewFileArguments__test.usdc");
    }

    std::vector<BadCrate> all() {
        whole();
        structure();
        tokensAndFields();
        pathsAndSpecs();
        values();
        oldFormat();
        return std::move(cases_);
    }

private:
    void add(std::string name, std::string bytes, std::string needle = "") {
        cases_.push_back({std::move(name), std::move(bytes), std::move(needle)});
    }
    void edit(std::string name, const std::function<void(CrateImage&)>& f, std::string needle = "",
              const std::string& from = "") {
        CrateImage c = CrateImage::parse(from.empty() ? modern_ : from);
        f(c);
        add(std::move(name), std::move(c.bytes), std::move(needle));
    }

    // The file cut short, or its bootstrap and table of contents wrong.
    void whole() {
        const auto toc = CrateImage::parse(modern_).tocOffset;
        add("TruncatedBootstrap", modern_.substr(0, 40), "too small");
        add("BootstrapOnly", modern_.substr(0, 88), "table of contents");
        add("TruncatedBeforeToc", modern_.substr(0, toc), "table of contents");
        add("TruncatedMidToc", modern_.substr(0, toc + 20), "table of contents");
        edit("TocPastEnd", [](CrateImage& c) { c.put<std::int64_t>(16, c.bytes.size() + 100); }, "table of contents");
        edit("TocNegative", [](CrateImage& c) { c.put<std::int64_t>(16, -1); }, "table of contents");
        edit("TocInBootstrap", [](CrateImage& c) { c.put<std::int64_t>(16, 8); }, "table of contents");
        edit("TocCountOverflows", [](CrateImage& c) { c.put<std::uint64_t>(c.tocOffset, kHuge + 3); }, "table of contents");
        edit("NewerVersion", [](CrateImage& c) { c.bytes[9] = 12; }, "newer");
    }

    // Sections cut in half, out of the file, or missing.
    void structure() {
        for (const char* s : {"TOKENS", "STRINGS", "FIELDS", "FIELDSETS", "PATHS", "SPECS"})
            edit(std::string("Truncated") + s, [s](CrateImage& c) {
                std::string half(c.content(s).substr(0, c.section(s).size / 2));
                c.replaceSection(s, half);
            });
        edit("SectionStartPastEnd", [](CrateImage& c) { c.setSection("TOKENS", c.bytes.size() + 1, 10); }, "outside the file");
        edit("SectionSizeHuge", [](CrateImage& c) { c.setSection("FIELDS", c.section("FIELDS").start, kHuge); }, "outside the file");
        edit("SectionStartNegative", [](CrateImage& c) { c.setSection("SPECS", -5, 10); }, "outside the file");
        edit("SectionMissing", [](CrateImage& c) { c.renameSection("PATHS", "PATHZ"); }, "PATHS section is missing");
    }

    void tokensAndFields() {
        auto tokens = [this](std::string name, std::size_t at, auto v, std::string needle) {
            edit(std::move(name), [at, v](CrateImage& c) { c.put(c.section("TOKENS").start + at, v); }, std::move(needle));
        };
        tokens("TokensCountOverflows", 0, std::uint64_t{kHuge}, "tokens");
        tokens("TokensSizeHuge", 8, std::uint64_t{kHuge}, "TOKENS");
        tokens("TokensCompressedPastEnd", 16, std::uint64_t{kHuge}, "past the end");
        tokens("TokensLz4ChunkCount", 24, std::uint8_t{9}, "LZ4");
        edit("TokensBadLz4", [](CrateImage& c) {
            const auto start = c.section("TOKENS").start;
            for (std::size_t i = 25; i < 60; ++i) c.bytes[start + i] = static_cast<char>(0xff);
        });
        edit("FieldsCountOverflows", [](CrateImage& c) { c.put(c.section("FIELDS").start, kHuge); }, "FIELDS");
        edit("FieldsBadLz4", [](CrateImage& c) {
            CrateFields f = readFields(c);
            c.replaceSection("FIELDS", f.tokenPart + bytesOf(std::uint64_t{20}) + '\0' + garbage(19, 21));
        }, "FIELDS");
        edit("FieldSetsBadLz4", [](CrateImage& c) {
            const auto count = c.get<std::uint64_t>(c.section("FIELDSETS").start);
            c.replaceSection("FIELDSETS", bytesOf(count) + bytesOf(std::uint64_t{16}) + '\0' + garbage(15, 22));
        }, "FIELDSETS");
    }

    // Replacement PATHS trees (three entries under a table of three paths) and SPECS lists.
    void pathsAndSpecs() {
        auto paths = [this](std::string name, std::vector<std::int32_t> indexes, std::vector<std::int32_t> tokens,
                            std::vector<std::int32_t> jumps, std::string needle) {
            edit(std::move(name), [=](CrateImage& c) {
                c.replaceSection("PATHS", bytesOf(std::uint64_t{3}) + bytesOf(std::uint64_t{3}) + codedInts(indexes) +
                                              codedInts(tokens) + codedInts(jumps));
            }, std::move(needle));
        };
        // Entry 0 has a child and a sibling, both at entry 1: entry 1 is reached twice.
        paths("PathTreeCycle", {0, 1, 2}, {0, 1, 1}, {1, -2, -2}, "cycle");
        paths("PathTreeJumpPastEnd", {0, 1, 2}, {0, 1, 1}, {1000, -1, -2}, "jumps to entry");
        paths("PathIndexOutOfRange", {0, 99999, 2}, {0, 1, 1}, {-1, 0, -2}, "path 99999");
        paths("PathTokenOutOfRange", {0, 1, 2}, {0, 99999, 1}, {-1, 0, -2}, "token 99999");
        paths("PathAssignedTwice", {0, 1, 1}, {0, 1, 1}, {-1, 0, -2}, "twice");
        auto specs = [this](std::string name, std::int32_t path, std::int32_t type, std::string needle) {
            edit(std::move(name), [=](CrateImage& c) {
                c.replaceSection("SPECS", bytesOf(std::uint64_t{1}) + codedInts({path}) + codedInts({0}) + codedInts({type}));
            }, std::move(needle));
        };
        specs("SpecTypeInvalid", 0, 99, "spec type");
        specs("SpecTypeUnknown", 0, 0, "spec type");
        specs("SpecPathOutOfRange", 99999, 6, "path 99999");
        edit("SpecsCountOverflows", [](CrateImage& c) { c.put(c.section("SPECS").start, kHuge); }, "SPECS");
    }

    // Field values rewritten to point at bad bytes appended to the file. One STRINGS entry is
    // added first so dictionary keys and asset paths have a string to name.
    void values() {
        auto patch = [this](std::string name, const std::function<void(CrateImage&, std::uint64_t&)>& f,
                            std::string needle, bool all) {
            edit(std::move(name), [=](CrateImage& c) {
                c.replaceSection("STRINGS", bytesOf(std::uint64_t{1}) + bytesOf(std::uint32_t{0}));
                CrateFields fields = readFields(c);
                for (auto& rep : fields.reps) {
                    if (all || (repType(rep) == Token && !repArray(rep))) {
                        f(c, rep);
                        if (!all) break;
                    }
                }
                writeFields(c, fields);
            }, std::move(needle));
        };
        // Numeric arrays are read when the importer first uses them (points, face counts).
        patch("PointsPastEnd", [](CrateImage& c, std::uint64_t& rep) {
            if (repArray(rep) && repType(rep) == Vec3f) rep = valueRep(Vec3f, c.bytes.size() + 4096, true);
        }, "past the end", true);
        patch("PointsCountOverflows", [](CrateImage& c, std::uint64_t& rep) {
            if (repArray(rep) && repType(rep) == Vec3f) rep = valueRep(Vec3f, c.append(bytesOf(kHuge)), true);
        }, "array", true);
        patch("IntArrayBadLz4", [](CrateImage& c, std::uint64_t& rep) {
            if (!(repArray(rep) && repType(rep) == Int)) return;
            const auto at = c.append(bytesOf(std::uint64_t{64}) + bytesOf(std::uint64_t{12}) + '\0' + garbage(11, 23));
            rep = valueRep(Int, at, true, false, true);
        }, "", true);
        patch("DictionaryContainsItself", [](CrateImage& c, std::uint64_t& rep) {
            const std::uint64_t at = c.bytes.size();
            c.append(bytesOf(std::uint64_t{1}) + bytesOf(std::uint32_t{0}) + bytesOf(std::int64_t{8}) +
                     bytesOf(valueRep(Dictionary, at)));
            rep = valueRep(Dictionary, at);
        }, "contains itself", false);
        patch("ValueOffsetLeavesFile", [](CrateImage& c, std::uint64_t& rep) {
            const auto at = c.append(bytesOf(std::uint64_t{1}) + bytesOf(std::uint32_t{0}) + bytesOf(-(std::int64_t{1} << 40)));
            rep = valueRep(Dictionary, at);
        }, "leaves the file", false);
        patch("TimeSamplesCountsDisagree", [](CrateImage& c, std::uint64_t& rep) {
            const auto times = c.append(bytesOf(std::uint64_t{3}) + bytesOf(1.0) + bytesOf(2.0) + bytesOf(3.0));
            std::string samples = bytesOf(std::int64_t{8}) + bytesOf(valueRep(DoubleVector, times)) +
                                  bytesOf(std::int64_t{8}) + bytesOf(std::uint64_t{5});
            for (int i = 0; i < 5; ++i) samples += bytesOf(valueRep(Token, 0, false, true));
            rep = valueRep(TimeSamples, c.append(samples));
        }, "sample values", false);
        patch("TimeSamplesOffsetPastEnd", [](CrateImage& c, std::uint64_t& rep) {
            rep = valueRep(TimeSamples, c.append(bytesOf(std::int64_t{1} << 40)));
        }, "leaves the file", false);
        patch("ArrayEditInOldFile", [](CrateImage&, std::uint64_t& rep) { rep |= 1ull << 60; }, "array edit", false);
        patch("UnknownValueType", [](CrateImage&, std::uint64_t& rep) { rep = valueRep(77, 0, false, true); },
              "unknown value type", false);
        patch("SplineInOldFile", [](CrateImage& c, std::uint64_t& rep) { rep = valueRep(Spline, c.append("xxxx")); },
              "spline", false);
        patch("TokenIndexOutOfRange", [](CrateImage&, std::uint64_t& rep) { rep = valueRep(Token, 99999, false, true); },
              "token index 99999", false);
        patch("StringIndexOutOfRange", [](CrateImage&, std::uint64_t& rep) { rep = valueRep(String, 99999, false, true); },
              "string index 99999", false);
        patch("ListOpPathOutOfRange", [](CrateImage& c, std::uint64_t& rep) {
            const auto at = c.append(std::string(1, '\3') + bytesOf(std::uint64_t{1}) + bytesOf(std::uint32_t{99999}));
            rep = valueRep(PathListOp, at);
        }, "path index 99999", false);
        // A child list naming a prim "0/TextureTransformTest Arrow....png" (a token the file has, an
        // asset path): composition would append it to a path.
        edit("ChildNameIsNotAnElement", [](CrateImage& c) {
            const std::vector<std::string> tokens = readTokens(c);
            std::uint32_t slashed = 0;
            while (slashed < tokens.size() && tokens[slashed].find('/') == std::string::npos) ++slashed;
            const auto at = c.append(bytesOf(std::uint64_t{1}) + bytesOf(slashed));
            CrateFields fields = readFields(c);
            for (auto& rep : fields.reps)
                if (repType(rep) == TokenVector && !repArray(rep)) rep = valueRep(TokenVector, at);
            writeFields(c, fields);
        }, "invalid name");
        patch("ReferenceCustomDataOverflows", [](CrateImage& c, std::uint64_t& rep) {
            const auto at = c.append(std::string(1, '\3') + bytesOf(std::uint64_t{1}) + bytesOf(std::uint32_t{0}) +
                                     bytesOf(std::uint32_t{0}) + bytesOf(0.0) + bytesOf(1.0) + bytesOf(kHuge));
            rep = valueRep(ReferenceListOp, at);
        }, "dictionary", false);
    }

    // Crate 0.0.1: plain sections, edited in place (and a path tree whose sibling offset points
    // back at its root).
    void oldFormat() {
        auto old = [this](std::string name, const std::function<void(CrateImage&)>& f, std::string needle) {
            edit(std::move(name), f, std::move(needle), old_);
        };
        old("OldPathSiblingCycle", [](CrateImage& c) {
            const std::string_view p = c.content("PATHS");
            const std::uint64_t at = c.bytes.size();
            std::string second(p.substr(8 + 16, 16));
            second[12] = static_cast<char>(second[12] | 3);  // has a child and a sibling
            c.replaceSection("PATHS", std::string(p.substr(0, 8 + 16)) + second + bytesOf(at + 8) +
                                          std::string(p.substr(8 + 32)));
        }, "cycle");
        old("OldSpecRepeated", [](CrateImage& c) {
            const auto s = c.section("SPECS").start + 8;
            c.put(s + 3 * 16 + 4, c.get<std::uint32_t>(s + 2 * 16 + 4));  // /a.y's spec at /a.x
        }, "repeated");
        old("OldSpecTypeInvalid", [](CrateImage& c) { c.put<std::uint32_t>(c.section("SPECS").start + 8 + 16 + 12, 42); },
            "spec type 42");
        old("OldSpecFieldSetOutOfRange",
            [](CrateImage& c) { c.put<std::uint32_t>(c.section("SPECS").start + 8 + 16 + 8, 9999); }, "field set 9999");
        old("OldFieldSetsUnterminated", [](CrateImage& c) {
            const auto& s = c.section("FIELDSETS");
            c.put<std::uint32_t>(s.start + s.size - 4, 0);
        }, "not terminated");
        old("OldFieldSetOutOfRange", [](CrateImage& c) { c.put<std::uint32_t>(c.section("FIELDSETS").start + 8, 9999); },
            "field 9999");
        old("OldFieldTokenOutOfRange", [](CrateImage& c) { c.put<std::uint32_t>(c.section("FIELDS").start + 8 + 4, 9999); },
            "token 9999");
        old("OldFieldValueTypeUnknown", [](CrateImage& c) {
            c.put<std::uint8_t>(c.section("FIELDS").start + 8 + 8 + 6, 200);
        }, "unknown value type 200");
        old("OldTokensNotTerminated", [](CrateImage& c) {
            const auto& s = c.section("TOKENS");
            c.bytes[s.start + s.size - 1] = 'x';
        }, "null-terminated");
        old("OldTokensCountTooLarge", [](CrateImage& c) { c.put<std::uint64_t>(c.section("TOKENS").start, 1000); },
            "tokens");
        old("OldFieldsCountOverflows", [](CrateImage& c) { c.put(c.section("FIELDS").start, kHuge); }, "FIELDS");
    }

    std::string modern_, old_;
    std::vector<BadCrate> cases_;
};

class BadCrateTest : public ::testing::TestWithParam<BadCrate> {};

TEST_P(BadCrateTest, IsRefusedWithOneLine) {
    const BadCrate& c = GetParam();
    const fs::path dir = test::scratchDir();
    const fs::path file = dir / c.file;
    writeBytes(file, c.bytes);
    Diagnostic d = expectInspectRefuses(file);
    EXPECT_NE(d.message.find("binary USD (crate)"), std::string::npos) << d.message;
    if (!c.needle.empty()) {
        EXPECT_NE(d.message.find(c.needle), std::string::npos) << d.message;
    }
}

std::vector<BadCrate> badCrates() {
    auto assets = test::sharedAssets();
    if (!assets || !fs::exists(*assets / "usd" / "crate" / "TextureTransformTest")) return {};
    return Cases(*assets).all();
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadCrateTest, ::testing::ValuesIn(badCrates()),
                         [](const auto& info) { return info.param.name; });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(BadCrateTest);

// The corpus is as large as the issue asks; without the shared files it is empty and says so.
TEST(BadCrateCorpus, HasThirtyOrMoreInputs) {
    if (!test::sharedAssets()) GTEST_SKIP() << "../shared/assets is absent";
    EXPECT_GE(badCrates().size(), 30u);
}

// A package whose crate root is corrupt names the member.
TEST(BadCrateCorpus, CorruptCrateRootOfAPackage) {
    auto assets = test::sharedAssets();
    if (!assets) GTEST_SKIP() << "../shared/assets is absent";
    const fs::path dir = test::scratchDir();
    std::string crate = readBytes(*assets / "usd" / "crate" / "TextureTransformTest" / "TextureTransformTest.usdc");
    writeBytes(dir / "scene.usdz", usdzArchive({{"root.usdc", crate.substr(0, crate.size() / 2)}}));
    Diagnostic d = expectInspectRefuses(dir / "scene.usdz", Location::Optional, {}, dir / "scene.usdz[root.usdc]");
    EXPECT_NE(d.message.find("binary USD (crate)"), std::string::npos) << d.message;
}

}  // namespace
}  // namespace heliograph::robustness
