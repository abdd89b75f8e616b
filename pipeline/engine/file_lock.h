// Advisory whole-file locks (flock) between heliograph processes sharing one cache. A lock is
// held by the open file description, so two threads of one process that each open the file
// exclude each other as two processes do. Released by the destructor, and by the kernel when
// the process dies (kill -9 never leaves a cache locked).
#pragma once

#include <filesystem>

namespace heliograph::engine {

class FileLock {
public:
    enum class Mode { Shared, Exclusive };
    FileLock() = default;
    // Blocks until the lock is granted; creates the lock file (and its directory) if needed.
    static FileLock acquire(const std::filesystem::path& file, Mode mode);
    // Returns an unlocked FileLock (locked() false) instead of waiting.
    static FileLock tryAcquire(const std::filesystem::path& file, Mode mode);
    ~FileLock();
    FileLock(FileLock&& other) noexcept;
    FileLock& operator=(FileLock&& other) noexcept;
    FileLock(const FileLock&) = delete;
    FileLock& operator=(const FileLock&) = delete;

    bool locked() const { return fd_ >= 0; }
    void release();

private:
    int fd_ = -1;
};

}  // namespace heliograph::engine
