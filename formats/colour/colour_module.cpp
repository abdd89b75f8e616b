// The colour module: OpenColorIO behind a table of functions that catch every exception.
// Configs are read once per path and kept; OCIO caches the processors of each config.
#include "formats/colour/colour_module.h"

#include <map>
#include <mutex>
#include <stdexcept>

#include "formats/colour/builtin_config.h"
#include "formats/colour/colour_space.h"

namespace heliograph::colour {
namespace {
using namespace detail;

OCIO::ConstConfigRcPtr configFor(const std::string& path) {
    if (path.empty()) return builtinConfig();
    static std::mutex mutex;
    static std::map<std::string, OCIO::ConstConfigRcPtr> configs;
    std::lock_guard lock(mutex);
    auto& c = configs[path];
    if (!c) {
        c = OCIO::Config::CreateFromFile(path.c_str());
        c->validate();
    }
    return c;
}

// The config's linear Rec.709: the rendering space every conversion ends in.
std::string renderingSpace(const OCIO::ConstConfigRcPtr& c, const std::string& path) {
    for (const char* name : {"lin_rec709", "Linear Rec.709 (sRGB)", "Utility - Linear - sRGB", "lin_srgb",
                             "Linear - sRGB", "scene-linear Rec.709-sRGB"})
        if (auto cs = c->getColorSpace(name)) return cs->getName();
    throw std::runtime_error(path + ": the config has no linear Rec.709 colour space (lin_rec709, "
                                    "\"Linear Rec.709 (sRGB)\" or \"Utility - Linear - sRGB\"), the rendering space");
}

void apply(const OCIO::ConstProcessorRcPtr& p, float* rgba, std::size_t pixels) {
    auto cpu = p->getDefaultCPUProcessor();
    // Rows of at most 2^20 pixels: PackedImageDesc takes long widths, but keep the rows modest.
    constexpr std::size_t kRow = 1 << 20;
    for (std::size_t at = 0; at < pixels; at += kRow) {
        const long n = long(std::min(kRow, pixels - at));
        OCIO::PackedImageDesc img(rgba + 4 * at, n, 1, 4);
        cpu->apply(img);
    }
}

ModuleError describe(const std::string& path, ConfigInfo& out) {
    return guarded([&] {
        auto c = configFor(path);
        out = {};
        out.renderingSpace = renderingSpace(c, path);
        out.defaultDisplay = c->getDefaultDisplay();
        out.defaultView = c->getDefaultView(out.defaultDisplay.c_str());
        for (int d = 0; d < c->getNumDisplays(); ++d) {
            const char* display = c->getDisplay(d);
            std::vector<std::string> views;
            for (int v = 0; v < c->getNumViews(display); ++v) views.emplace_back(c->getView(display, v));
            out.displays.emplace_back(display, std::move(views));
        }
        for (int i = 0; i < c->getNumColorSpaces(); ++i) out.colorSpaces.emplace_back(c->getColorSpaceNameByIndex(i));
        out.cacheId = c->getCacheID();
    });
}

ModuleError toRendering(const std::string& path, const std::string& space, float* rgba, std::size_t pixels) {
    return guarded([&] {
        auto c = configFor(path);
        auto src = c->getColorSpace(space.c_str());
        if (!src) throw std::runtime_error("no colour space '" + space + "' in " + (path.empty() ? "the built-in config" : path));
        apply(c->getProcessor(src->getName(), renderingSpace(c, path).c_str()), rgba, pixels);
    });
}

OCIO::ConstProcessorRcPtr displayProcessor(const std::string& path, const std::string& display,
                                           const std::string& view) {
    auto c = configFor(path);
    return c->getProcessor(renderingSpace(c, path).c_str(), display.c_str(), view.c_str(),
                           OCIO::TRANSFORM_DIR_FORWARD);
}

ModuleError toDisplay(const std::string& path, const std::string& display, const std::string& view, float* rgba,
                      std::size_t pixels) {
    return guarded([&] { apply(displayProcessor(path, display, view), rgba, pixels); });
}

ModuleError displayCacheId(const std::string& path, const std::string& display, const std::string& view,
                           std::string& out) {
    return guarded([&] { out = displayProcessor(path, display, view)->getCacheID(); });
}

}  // namespace
}  // namespace heliograph::colour

extern "C" __attribute__((visibility("default"))) const heliograph::colour::ColourModule* heliograph_colour_module() {
    using namespace heliograph::colour;
    // OCIO's own warnings would be extra stderr lines; what matters reaches the caller as errors.
    static const bool quiet = (OCIO_NAMESPACE::SetLoggingLevel(OCIO_NAMESPACE::LOGGING_LEVEL_NONE), true);
    (void)quiet;
    static const ColourModule table{kColourModuleAbi, describe, toRendering, toDisplay, displayCacheId};
    return &table;
}
