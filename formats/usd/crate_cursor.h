// Bounds-checked reading of a crate file's bytes. Every read the crate reader makes goes through a
// CrateCursor: a read, seek or count that would leave the file throws CrateFormatError, which the
// reader turns into one InputError naming the file. Nothing is read through a raw pointer.
#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

#include <fmt/format.h>

namespace heliograph::usd {

// A structural problem in crate bytes. The message says what and where (a byte offset); the file
// name is added by whoever catches it.
struct CrateFormatError : std::runtime_error {
    explicit CrateFormatError(const std::string& message, bool unsupported = false)
        : std::runtime_error(message), unsupported(unsupported) {}
    bool unsupported;  // a well-formed file this reader does not read (a newer version)
};

[[noreturn]] inline void crateCorrupt(const std::string& message) { throw CrateFormatError(message); }

// The one-line message an InputError carries for `e`.
inline std::string crateErrorMessage(const CrateFormatError& e) {
    return std::string(e.unsupported ? "unsupported binary USD (crate) file: " : "corrupt binary USD (crate) file: ") +
           e.what();
}

class CrateCursor {
public:
    CrateCursor(std::string_view file, std::uint64_t at) : file_(file) { seek(at); }

    std::uint64_t tell() const { return at_; }
    std::uint64_t size() const { return file_.size(); }
    std::uint64_t remaining() const { return file_.size() - at_; }

    void seek(std::uint64_t at) {
        if (at > file_.size())
            crateCorrupt(fmt::format("offset {} is past the end of the file ({} bytes)", at, file_.size()));
        at_ = at;
    }

    // `n` bytes from here, as a view into the file.
    std::string_view take(std::uint64_t n, const char* what) {
        if (n > remaining())
            crateCorrupt(fmt::format("{} ({} bytes at byte {}) runs past the end of the file ({} bytes)", what, n, at_,
                                     file_.size()));
        std::string_view v = file_.substr(at_, n);
        at_ += n;
        return v;
    }

    template <typename T>
    T read(const char* what) {
        static_assert(std::is_trivially_copyable_v<T>);
        std::string_view b = take(sizeof(T), what);
        T v;
        std::memcpy(&v, b.data(), sizeof(T));
        return v;
    }

    // Checks that `count` elements of `elementBytes` each fit in what is left, so a count read from
    // the file can be used to size an allocation. Returns `count`.
    std::uint64_t fits(std::uint64_t count, std::uint64_t elementBytes, const char* what) const {
        if (elementBytes && count > remaining() / elementBytes)
            crateCorrupt(fmt::format("{}: {} elements of {} bytes at byte {} run past the end of the file ({} bytes)",
                                     what, count, elementBytes, at_, file_.size()));
        return count;
    }

private:
    std::string_view file_;
    std::uint64_t at_ = 0;
};

}  // namespace heliograph::usd
