// A write that fails part way (a full disk, simulated with RLIMIT_FSIZE in a child process) is
// reported and leaves nothing behind: no partial file, no cache entry, no staging directory.
#include "pipeline/core/atomic_file.h"
#include "pipeline/engine/artifact_cache.h"
#include "tests/support/test_paths.h"

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <vector>

namespace fs = std::filesystem;

namespace heliograph::test {
namespace {

// Runs `body` in a child whose files may not grow past 64 KiB; returns its exit status.
template <typename F>
int withSmallFileLimit(F body) {
    pid_t pid = ::fork();
    if (pid == 0) {
        std::signal(SIGXFSZ, SIG_IGN);  // write() then fails with EFBIG instead of killing us
        rlimit r{64 * 1024, 64 * 1024};
        ::setrlimit(RLIMIT_FSIZE, &r);
        int status = 3;
        try {
            status = body();
        } catch (...) {
            status = 4;
        }
        ::_exit(status);
    }
    int raw = 0;
    ::waitpid(pid, &raw, 0);
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

std::size_t countEntries(const fs::path& dir) {
    std::size_t n = 0;
    for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it)
        if (it->is_regular_file()) ++n;
    return n;
}

TEST(WriteFailure, AtomicWriteThatRunsOutOfSpaceLeavesTheOldFileAndNoTemporary) {
    fs::path dir = scratchDir();
    writeFileAtomic(dir / "product.ktx2", std::string("old"));
    int status = withSmallFileLimit([&] {
        std::vector<std::uint8_t> big(1 << 20, 0x42);
        try {
            writeFileAtomic(dir / "product.ktx2", big);
        } catch (const std::system_error&) {
            return 0;  // reported
        }
        return 1;  // a silent short write
    });
    EXPECT_EQ(status, 0);
    EXPECT_EQ(countEntries(dir), 1u);
    EXPECT_EQ(fs::file_size(dir / "product.ktx2"), 3u);
}

TEST(WriteFailure, ACacheEntryThatFailsToWriteIsNeverCommitted) {
    fs::path root = scratchDir() / "cache";
    engine::ArtifactCache cache(root);
    const std::string key = "0123456789abcdef0123456789abcdef";
    int status = withSmallFileLimit([&] {
        engine::ArtifactCache child(root);
        auto writer = child.create(key);
        writer->write("small.json", std::string("{}"));
        std::vector<std::uint8_t> big(1 << 20, 0x42);
        try {
            writer->write("environment.ktx2", big);
        } catch (const std::system_error&) {
            return 0;  // the stage fails; its writer is dropped uncommitted
        }
        child.commit(*writer, {});
        return 1;
    });
    EXPECT_EQ(status, 0);
    EXPECT_FALSE(cache.contains(key));
    EXPECT_FALSE(cache.open(key).has_value());
    cache.cleanStaleTemps();
    EXPECT_TRUE(cache.verify().empty());
    EXPECT_TRUE(cache.entries().empty());
}

}  // namespace
}  // namespace heliograph::test
