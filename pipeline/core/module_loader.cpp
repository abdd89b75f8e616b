#include "pipeline/core/module_loader.h"

#include <dlfcn.h>

#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "pipeline/core/error.h"

namespace heliograph {
namespace fs = std::filesystem;

namespace {

void* openModule(const std::string& fileName, std::string& failure) {
    std::error_code ec;
    std::vector<fs::path> candidates;
    fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        candidates.push_back(exe.parent_path() / fileName);
        // An installed layout: PREFIX/bin/heliograph and PREFIX/lib/heliograph/*.so.
        candidates.push_back((exe.parent_path() / HELIOGRAPH_INSTALLED_MODULE_DIR / fileName).lexically_normal());
    }
    candidates.push_back(fs::path(HELIOGRAPH_MODULE_DIR) / fileName);
    for (const auto& path : candidates) {
        if (!fs::exists(path, ec)) continue;
        if (void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL)) return handle;
        failure = dlerror();
    }
    if (failure.empty())
        failure = "not found beside the executable, in " HELIOGRAPH_INSTALLED_MODULE_DIR " from it or in " +
                  std::string(HELIOGRAPH_MODULE_DIR) + " (a broken installation: build or install heliograph again)";
    return nullptr;
}

}  // namespace

void* moduleSymbol(const std::string& fileName, const std::string& symbol) {
    static std::mutex mutex;
    static std::map<std::string, void*> handles;
    std::lock_guard lock(mutex);
    auto [it, inserted] = handles.try_emplace(fileName, nullptr);
    std::string failure;
    if (inserted) it->second = openModule(fileName, failure);
    if (!it->second) {
        handles.erase(it);
        // An InputError (one line naming the module, exit status 2): the user can fix it, and no
        // command should die on it with a backtrace-less 'internal error'.
        throw InputError(fileName, "cannot load module: " + failure);
    }
    void* address = dlsym(it->second, symbol.c_str());
    if (!address) throw std::runtime_error(fileName + " has no " + symbol);
    return address;
}

}  // namespace heliograph
