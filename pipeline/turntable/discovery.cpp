#include "pipeline/turntable/discovery.h"

#include "pipeline/core/error.h"
#include "pipeline/turntable/asset_scan.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace heliograph::turntable {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

bool isLayerExtension(const fs::path& p) {
    std::string e = lower(p.extension().string());
    return isSceneExtension(p) || e == ".usdc" || e == ".bin" || e == ".mtlx";
}

bool isTextLayer(const fs::path& p) {
    std::string e = lower(p.extension().string());
    if (e == ".usda") return true;
    if (e != ".usd") return false;
    std::ifstream in(p, std::ios::binary);
    char head[5] = {};
    in.read(head, 5);
    return std::string(head, 5) == "#usda";
}

std::string readText(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// The path part of an asset path: "./a.usda" from "./a.usda", package members dropped.
fs::path resolveAsset(const fs::path& from, const std::string& asset) {
    std::string a = asset;
    if (auto br = a.find('['); br != std::string::npos) a = a.substr(0, br);
    fs::path p(a);
    if (p.is_relative()) p = from.parent_path() / p;
    return p.lexically_normal();
}

// Scan facts are cached in the index by the file's stat: an unchanged file is never read.
std::vector<std::string> assetPathsCached(const fs::path& file, engine::FileIndex& index) {
    json cached = index.facts(file, "asset_paths");
    if (cached.is_array()) return cached.get<std::vector<std::string>>();
    auto paths = scanAssetPaths(file);
    index.setFacts(file, "asset_paths", paths);
    return paths;
}

}  // namespace

bool isSceneExtension(const fs::path& p) {
    std::string e = lower(p.extension().string());
    return e == ".usda" || e == ".usd" || e == ".usdc" || e == ".usdz" || e == ".gltf" || e == ".glb";
}

std::vector<std::string> scanAssetPaths(const fs::path& file) {
    std::vector<std::string> out;
    std::string e = lower(file.extension().string());
    // Crate layers (by their first bytes, whatever the extension), packages and .glb files.
    if (auto binary = binaryAssetPaths(file)) return *binary;
    if (isTextLayer(file)) {
        out = textAssetPaths(readText(file));
    } else if (e == ".gltf") {
        json j = json::parse(readText(file), nullptr, false);
        if (j.is_object())
            for (const char* list : {"buffers", "images"})
                if (j.contains(list) && j[list].is_array())
                    for (const auto& b : j[list])
                        if (b.is_object() && b.contains("uri") && b["uri"].is_string()) {
                            std::string uri = b["uri"];
                            if (!uri.starts_with("data:")) out.push_back(uri);
                        }
    }
    return out;
}

Discovery discoverScenes(const fs::path& dirIn, engine::FileIndex& index, const fs::path& skipIn) {
    std::error_code ec;
    if (!fs::is_directory(dirIn, ec)) throw InputError(dirIn.string(), "not a directory");
    const fs::path dir = fs::absolute(dirIn).lexically_normal();
    const fs::path skip = skipIn.empty() ? fs::path() : fs::absolute(skipIn).lexically_normal();

    std::vector<fs::path> candidates;
    for (auto it = fs::recursive_directory_iterator(dir, fs::directory_options::skip_permission_denied, ec);
         it != fs::recursive_directory_iterator(); it.increment(ec)) {
        const fs::path p = it->path().lexically_normal();
        std::string name = p.filename().string();
        if (it->is_directory(ec)) {
            if (name.starts_with(".") || (!skip.empty() && p == skip)) it.disable_recursion_pending();
            continue;
        }
        if (isSceneExtension(p) && !name.starts_with(".")) candidates.push_back(p);
    }
    std::sort(candidates.begin(), candidates.end());

    // Who references whom, among the candidates (and beyond, for closures).
    std::map<fs::path, std::vector<fs::path>> refs;
    std::map<fs::path, fs::path> referencedBy;
    std::function<const std::vector<fs::path>&(const fs::path&)> refsOf = [&](const fs::path& f) -> const std::vector<fs::path>& {
        auto it = refs.find(f);
        if (it != refs.end()) return it->second;
        std::vector<fs::path> r;
        if (fs::is_regular_file(f, ec))
            for (const auto& a : assetPathsCached(f, index)) r.push_back(resolveAsset(f, a));
        return refs.emplace(f, std::move(r)).first->second;
    };
    for (const auto& c : candidates)
        for (const auto& r : refsOf(c))
            if (r != c && isSceneExtension(r) && !referencedBy.count(r)) referencedBy[r] = c;

    Discovery out;
    std::map<std::string, int> stems;
    for (const auto& c : candidates)
        if (!referencedBy.count(c)) ++stems[c.stem().string()];
    for (const auto& c : candidates) {
        if (auto it = referencedBy.find(c); it != referencedBy.end()) {
            out.others.push_back({c, "referenced by " + it->second.lexically_relative(dir).string() +
                                         " (a layer it composes, not a scene of its own)"});
            continue;
        }
        DiscoveredScene s;
        s.path = c;
        s.stem = c.stem().string();
        if (stems[s.stem] > 1) {
            // Two scenes share a stem: qualify it by the directory so OUT/<stem>/ stays unique.
            std::string rel = c.lexically_relative(dir).replace_extension().string();
            std::replace(rel.begin(), rel.end(), '/', '_');
            s.stem = rel;
        }
        // The layer closure, depth first.
        std::set<fs::path> seen;
        std::vector<fs::path> stack{c};
        while (!stack.empty()) {
            fs::path f = stack.back();
            stack.pop_back();
            if (!seen.insert(f).second) continue;
            if (!fs::is_regular_file(f, ec)) {
                s.missing.push_back(f.lexically_relative(c.parent_path()).string());
                continue;
            }
            s.layers.emplace_back(f.lexically_relative(c.parent_path()).string(), f);
            for (const auto& r : refsOf(f))
                if (isLayerExtension(r)) stack.push_back(r);
        }
        std::sort(s.layers.begin(), s.layers.end());
        out.scenes.push_back(std::move(s));
    }
    return out;
}

}  // namespace heliograph::turntable
