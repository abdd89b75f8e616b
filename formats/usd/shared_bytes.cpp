#include "formats/usd/shared_bytes.h"

#include "pipeline/core/error.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace heliograph::usd {

namespace {
struct Mapping {
    void* address = nullptr;
    std::size_t size = 0;
    ~Mapping() {
        if (address) munmap(address, size);
    }
};
}  // namespace

SharedBytes SharedBytes::slice(std::size_t offset, std::size_t size) const {
    offset = std::min(offset, data.size());
    size = std::min(size, data.size() - offset);
    return {data.substr(offset, size), keepAlive};
}

SharedBytes mapFile(const std::string& path) {
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw InputError(path, std::string("cannot open: ") + std::strerror(errno));
    struct stat st {};
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(fd);
        throw InputError(path, "cannot open: not a regular file");
    }
    auto mapping = std::make_shared<Mapping>();
    mapping->size = static_cast<std::size_t>(st.st_size);
    if (mapping->size > 0) {
        void* p = mmap(nullptr, mapping->size, PROT_READ, MAP_PRIVATE, fd, 0);
        if (p == MAP_FAILED) {
            int e = errno;
            ::close(fd);
            throw InputError(path, std::string("cannot map the file: ") + std::strerror(e));
        }
        mapping->address = p;
    }
    ::close(fd);  // the mapping stays valid without the descriptor
    std::string_view view(static_cast<const char*>(mapping->address), mapping->size);
    return {view, std::move(mapping)};
}

SharedBytes ownBytes(std::string bytes) {
    auto owned = std::make_shared<const std::string>(std::move(bytes));
    return {std::string_view(*owned), owned};
}

}  // namespace heliograph::usd
