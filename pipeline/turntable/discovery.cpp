#include "pipeline/turntable/discovery.h"

#include "pipeline/core/edit_distance.h"
#include "pipeline/core/error.h"
#include "pipeline/turntable/asset_scan.h"
#include "stages/publish/output_dir.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <functional>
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

using RefsOf = std::function<const std::vector<fs::path>&(const fs::path&)>;

// Depth first over the layers each file names; images are not layers (they are keyed where
// they are read).
LayerClosure layerClosure(const fs::path& scene, const RefsOf& refsOf) {
    LayerClosure out;
    std::error_code ec;
    std::set<fs::path> seen;
    std::vector<fs::path> stack{scene};
    while (!stack.empty()) {
        fs::path f = stack.back();
        stack.pop_back();
        if (!seen.insert(f).second) continue;
        if (!fs::is_regular_file(f, ec)) {
            out.missing.push_back(f.lexically_relative(scene.parent_path()).string());
            continue;
        }
        out.layers.emplace_back(f.lexically_relative(scene.parent_path()).string(), f);
        for (const auto& r : refsOf(f))
            if (isLayerExtension(r)) stack.push_back(r);
    }
    std::sort(out.layers.begin(), out.layers.end());
    return out;
}

// Each scene's OUT/<stem>/: its file's stem; where two scenes share one, the path from DIR
// (directories joined by '_'); where even that is shared (a.gltf beside a.usda), the path with
// its extension ("a_gltf", "a_usda"). Stable: it depends on the names alone.
std::map<fs::path, std::string> uniqueStems(const std::vector<fs::path>& candidates,
                                            const std::map<fs::path, fs::path>& referencedBy, const fs::path& dir) {
    auto joined = [&](const fs::path& c, bool withExtension) {
        fs::path rel = c.lexically_relative(dir);
        std::string s = withExtension ? rel.string() : rel.replace_extension().string();
        std::replace(s.begin(), s.end(), '/', '_');
        if (withExtension) std::replace(s.begin(), s.end(), '.', '_');
        return s;
    };
    std::map<std::string, int> byStem, byPath;
    for (const auto& c : candidates)
        if (!referencedBy.count(c)) ++byStem[c.stem().string()], ++byPath[joined(c, false)];
    std::map<fs::path, std::string> out;
    for (const auto& c : candidates) {
        if (referencedBy.count(c)) continue;
        std::string stem = c.stem().string();
        if (byStem[stem] > 1) stem = byPath[joined(c, false)] > 1 ? joined(c, true) : joined(c, false);
        out[c] = stem;
    }
    return out;
}

}  // namespace

LayerClosure layerClosure(const fs::path& sceneIn, engine::FileIndex& index) {
    const fs::path scene = fs::absolute(sceneIn).lexically_normal();
    std::map<fs::path, std::vector<fs::path>> refs;
    RefsOf refsOf = [&](const fs::path& f) -> const std::vector<fs::path>& {
        auto it = refs.find(f);
        if (it != refs.end()) return it->second;
        std::vector<fs::path> r;
        std::error_code ec;
        if (fs::is_regular_file(f, ec))
            for (const auto& a : assetPathsCached(f, index)) r.push_back(resolveAsset(f, a));
        return refs.emplace(f, std::move(r)).first->second;
    };
    return layerClosure(scene, refsOf);
}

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
    std::vector<NotAScene> outputs;
    for (auto it = fs::recursive_directory_iterator(dir, fs::directory_options::skip_permission_denied, ec);
         it != fs::recursive_directory_iterator(); it.increment(ec)) {
        const fs::path p = it->path().lexically_normal();
        std::string name = p.filename().string();
        if (it->is_directory(ec)) {
            if (name.starts_with(".") || (!skip.empty() && p == skip)) {
                it.disable_recursion_pending();
            } else if (auto m = publish::outputManifest(p)) {
                // Heliograph's own outputs, wherever they are, are never scenes.
                it.disable_recursion_pending();
                outputs.push_back({p, "a Heliograph " + m->kind + " output (" + m->file.filename().string() +
                                          "): not scanned for scenes"});
            }
            continue;
        }
        if (isSceneExtension(p) && !name.starts_with(".")) candidates.push_back(p);
    }
    std::sort(candidates.begin(), candidates.end());

    // Who references whom, among the candidates (and beyond, for closures).
    std::map<fs::path, std::vector<fs::path>> refs;
    std::map<fs::path, fs::path> referencedBy;
    RefsOf refsOf = [&](const fs::path& f) -> const std::vector<fs::path>& {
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
    out.others = std::move(outputs);
    const std::map<fs::path, std::string> stems = uniqueStems(candidates, referencedBy, dir);
    for (const auto& c : candidates) {
        if (auto it = referencedBy.find(c); it != referencedBy.end()) {
            out.others.push_back({c, "referenced by " + it->second.lexically_relative(dir).string() +
                                         " (a layer it composes, not a scene of its own)"});
            continue;
        }
        DiscoveredScene s;
        s.path = c;
        s.stem = stems.at(c);
        LayerClosure closure = layerClosure(c, refsOf);
        s.layers = std::move(closure.layers);
        s.missing = std::move(closure.missing);
        out.scenes.push_back(std::move(s));
    }
    return out;
}

std::vector<DiscoveredScene> selectScenes(const Discovery& found, const std::vector<std::string>& names,
                                          const fs::path& dirIn) {
    const fs::path dir = fs::absolute(dirIn).lexically_normal();
    auto relative = [&](const fs::path& p) { return p.lexically_relative(dir).generic_string(); };
    std::set<std::string> wanted;
    for (const auto& name : names) {
        auto matches = [&](const fs::path& p, const std::string& stem) {
            return name == stem || name == relative(p) || name == p.filename().string();
        };
        bool known = false;
        for (const auto& s : found.scenes)
            if (matches(s.path, s.stem)) known = true, wanted.insert(s.stem);
        if (known) continue;
        for (const auto& o : found.others)
            if (matches(o.path, "")) throw InputError("--only", "'" + name + "' is not a scene: " + o.reason);
        std::vector<std::string> stems;
        for (const auto& s : found.scenes) stems.push_back(s.stem);
        const std::string hint = nearestName(name, stems);
        throw InputError("--only", "no scene '" + name + "' in " + dirIn.string() +
                                       (hint.empty() ? std::string(" (plan lists its scenes)")
                                                     : " (did you mean '" + hint + "'?)"));
    }
    std::vector<DiscoveredScene> out;
    for (const auto& s : found.scenes)
        if (wanted.count(s.stem)) out.push_back(s);
    return out;
}

}  // namespace heliograph::turntable
