// The options of every command that reads scenes, parsed one way: USD composition (--variant,
// --variant-fallback, --session-layer) and the asset root (--asset-root, --allow-outside-root).
#include "pipeline/cli/commands.h"
#include "pipeline/core/error.h"
#include "stages/import/import_scene.h"

#include <filesystem>

namespace heliograph::cli {
namespace fs = std::filesystem;

void addAssetRootOptions(CLI::App& cmd, AssetRootArgs& a, const std::string& defaultRoot) {
    cmd.add_option("--asset-root", a.roots,
                   "directory the scene's layers, textures and buffers must resolve inside (repeatable: any of "
                   "them; default: " + defaultRoot + ")");
    cmd.add_flag("--allow-outside-root", a.allowOutside, "read USD and glTF assets that resolve outside the asset root");
}

std::vector<std::string> checkedAssetRoots(const std::vector<std::string>& roots, const std::string& where) {
    std::vector<std::string> out;
    for (const auto& r : roots) {
        std::error_code ec;
        if (r.empty() || !fs::is_directory(r, ec)) throw InputError(r.empty() ? where : r, where + ": no such directory");
        out.push_back(fs::absolute(r).lexically_normal().string());
    }
    return out;
}

void addSceneReadOptions(CLI::App& cmd, SceneReadArgs& a) {
    cmd.add_option("--variant", a.variants, "USD variant selection SET=NAME (repeatable)");
    cmd.add_option("--variant-fallback", a.variantFallbacks,
                   "for variant set SET with no selection, the first of NAME,... it has: SET=NAME[,NAME...] "
                   "(repeatable; default none, as OpenUSD)");
    cmd.add_option("--session-layer", a.sessionLayer, "USD layer composed over the scene's layers (a session layer)");
    addAssetRootOptions(cmd, a.root,
                        "the current directory when the scene lies below it, else the scene file's directory");
}

import::ImportOptions importOptions(const SceneReadArgs& a, const std::string& scene) {
    import::ImportOptions options;
    for (const auto& v : a.variants) {
        auto [set, sel] = import::parseVariantSelection(v, "--variant");
        options.variantSelections[set] = sel;
    }
    for (const auto& v : a.variantFallbacks) {
        auto [set, names] = import::parseVariantFallback(v, "--variant-fallback");
        options.variantFallbacks[set] = names;
    }
    options.sessionLayer = a.sessionLayer;
    options.assetRoots = checkedAssetRoots(a.root.roots, "--asset-root");
    if (options.assetRoots.empty()) options.assetRoots.push_back(import::defaultAssetRoot(scene));
    options.allowOutsideRoot = a.root.allowOutside;
    return options;
}

}  // namespace heliograph::cli
