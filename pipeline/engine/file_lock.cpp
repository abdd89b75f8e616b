#include "pipeline/engine/file_lock.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <sys/file.h>
#include <unistd.h>

namespace heliograph::engine {

namespace {
int openLockFile(const std::filesystem::path& file, FileLock::Mode mode) {
    std::error_code ec;
    std::filesystem::create_directories(file.parent_path(), ec);
    int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    // A cache on a read-only filesystem (a warm cache mounted read-only) can still be read: a
    // shared lock needs no write access, and flock works on a descriptor opened read-only.
    if (fd < 0 && errno == EROFS && mode == FileLock::Mode::Shared) fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw std::runtime_error(fmt::format("{}: cannot open lock file: {}", file.string(), std::strerror(errno)));
    return fd;
}

int lockFd(const std::filesystem::path& file, FileLock::Mode mode, bool wait) {
    int fd = openLockFile(file, mode);
    int op = (mode == FileLock::Mode::Shared ? LOCK_SH : LOCK_EX) | (wait ? 0 : LOCK_NB);
    while (::flock(fd, op) != 0) {
        if (errno == EINTR) continue;
        int err = errno;
        ::close(fd);
        if (!wait && err == EWOULDBLOCK) return -1;
        throw std::runtime_error(fmt::format("{}: flock failed: {}", file.string(), std::strerror(err)));
    }
    return fd;
}
}  // namespace

FileLock FileLock::acquire(const std::filesystem::path& file, Mode mode) {
    FileLock l;
    l.fd_ = lockFd(file, mode, true);
    return l;
}

FileLock FileLock::tryAcquire(const std::filesystem::path& file, Mode mode) {
    FileLock l;
    l.fd_ = lockFd(file, mode, false);
    return l;
}

FileLock::~FileLock() { release(); }

FileLock::FileLock(FileLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }

FileLock& FileLock::operator=(FileLock&& other) noexcept {
    if (this != &other) {
        release();
        fd_ = other.fd_;
        other.fd_ = -1;
    }
    return *this;
}

void FileLock::release() {
    if (fd_ >= 0) {
        ::flock(fd_, LOCK_UN);
        ::close(fd_);
        fd_ = -1;
    }
}

}  // namespace heliograph::engine
