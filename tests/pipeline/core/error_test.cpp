#include "pipeline/core/error.h"

#include <gtest/gtest.h>

namespace heliograph {
namespace {

TEST(Diagnostics, NameTheFileAndWhereTheyKnowItOnOneLine) {
    EXPECT_EQ(formatDiagnostic({"a.usda", 3, 14}, "unterminated string"), "a.usda:3:14: unterminated string");
    EXPECT_EQ(formatDiagnostic({"a.hdr", 0, 0}, "truncated"), "a.hdr: truncated");
    EXPECT_EQ(formatDiagnostic({"b", 7, 0}, "x\ny"), "b:7: x y");
    InputError e("studio.hdr", "not 2:1");
    EXPECT_STREQ(e.what(), "studio.hdr: not 2:1");
    EXPECT_EQ(e.where().file, "studio.hdr");
}

}  // namespace
}  // namespace heliograph
