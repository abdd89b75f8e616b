// Calls into modules: what a module throws comes back as the same kind of error, and a module
// that cannot be found is one line naming it, an InputError (exit status 2), not a crash.
#include <gtest/gtest.h>

#include <stdexcept>

#include "pipeline/core/module_call.h"
#include "pipeline/core/module_loader.h"

namespace heliograph {
namespace {

TEST(ModuleCall, AnInputErrorComesBackAsTheSameInputError) {
    ModuleError e = guarded([] { throw InputError(SourceLocation{"sky.hdr", 3, 7}, "bad exponent"); });
    ASSERT_TRUE(e.failed);
    try {
        rethrow(e);
        FAIL() << "rethrow threw nothing";
    } catch (const InputError& back) {
        EXPECT_EQ(back.where().file, "sky.hdr");
        EXPECT_EQ(back.where().line, 3);
        EXPECT_EQ(back.where().column, 7);
        EXPECT_EQ(back.message(), "bad exponent");
        EXPECT_STREQ(back.what(), "sky.hdr:3:7: bad exponent");
    }
}

TEST(ModuleCall, AnyOtherExceptionComesBackAsARuntimeErrorWithItsMessage) {
    ModuleError e = guarded([] { throw std::out_of_range("index 9 of 4"); });
    ASSERT_TRUE(e.failed);
    EXPECT_FALSE(e.input);
    try {
        rethrow(e);
        FAIL() << "rethrow threw nothing";
    } catch (const InputError&) {
        FAIL() << "an internal failure became bad input";
    } catch (const std::runtime_error& back) {
        EXPECT_STREQ(back.what(), "index 9 of 4");
    }
    // Even an exception with an empty message is a failure, and a non-exception too.
    EXPECT_TRUE(guarded([] { throw std::runtime_error(""); }).failed);
    EXPECT_TRUE(guarded([] { throw 42; }).failed);
}

TEST(ModuleCall, SuccessIsNoError) {
    int ran = 0;
    ModuleError e = guarded([&] { ++ran; });
    EXPECT_EQ(ran, 1);
    EXPECT_FALSE(e.failed);
    EXPECT_NO_THROW(rethrow(e));
}

TEST(ModuleLoader, AMissingModuleIsOneLineNamingIt) {
    try {
        moduleSymbol("libheliograph_no_such_module.so", "entry");
        FAIL() << "a missing module loaded";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_EQ(e.where().file, "libheliograph_no_such_module.so");
        EXPECT_NE(what.find("cannot load module"), std::string::npos) << what;
        EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
    // Asking again fails the same way (nothing half-loaded is remembered).
    EXPECT_THROW(moduleSymbol("libheliograph_no_such_module.so", "entry"), InputError);
}

}  // namespace
}  // namespace heliograph
