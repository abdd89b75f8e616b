#include "stages/publish/asset_layer.h"

#include "formats/usd/scene_layer.h"
#include "pipeline/core/error.h"
#include "pipeline/core/hash.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>

namespace heliograph::publish {
namespace fs = std::filesystem;

namespace {
std::string extensionOf(const std::string& mime) {
    if (mime == "image/png") return ".png";
    if (mime == "image/jpeg") return ".jpg";
    if (mime == "image/webp") return ".webp";
    if (mime == "image/ktx2") return ".ktx2";
    return ".bin";
}

std::vector<std::uint8_t> readAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "cannot open the texture asset.usda names");
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw InputError(path, "cannot read the texture asset.usda names");
    return bytes;
}

// One file per distinct texture content, named after its source file (or "image_<n>" for an
// embedded one), made unique within textures/.
struct TextureFiles {
    AssetLayer& out;
    std::map<std::string, std::string> byHash;  // content hash -> "./textures/<name>"
    std::map<std::string, std::string> byPath;  // source path -> "./textures/<name>"
    std::set<std::string> names;

    std::string unique(const std::string& stem, const std::string& ext) {
        std::string name = stem + ext;
        for (int i = 1; names.count(name); ++i) name = stem + "_" + std::to_string(i) + ext;
        names.insert(name);
        return name;
    }

    std::string file(const scene::TextureRef& ref) {
        if (!ref.bytes.empty()) return add(ref.bytes, "image_" + std::to_string(byHash.size()), extensionOf(ref.mimeType));
        if (ref.path.empty() || ref.path.find('[') != std::string::npos) return "";  // a package member: not glTF's
        if (auto it = byPath.find(ref.path); it != byPath.end()) return it->second;
        const fs::path p(ref.path);
        return byPath[ref.path] = add(readAll(ref.path), p.stem().string(), p.extension().string());
    }

    std::string add(const std::vector<std::uint8_t>& bytes, const std::string& stem, const std::string& ext) {
        const std::string h = hashBytes(bytes);
        if (auto it = byHash.find(h); it != byHash.end()) return it->second;
        const std::string name = unique(stem, ext);
        out.textures.emplace_back("textures/" + name, bytes);
        return byHash[h] = "./textures/" + name;
    }
};
}  // namespace

bool openUsdOpens(const std::string& scenePath) {
    std::string ext = fs::path(scenePath).extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".usda" || ext == ".usdc" || ext == ".usd" || ext == ".usdz";
}

AssetLayer assetLayer(const scene::Scene& scene) {
    AssetLayer out;
    TextureFiles files{out, {}, {}, {}};
    usd::SceneLayer layer = usd::sceneLayerUsda(scene, [&](const scene::TextureRef& ref) { return files.file(ref); });
    out.text = std::move(layer.text);
    for (auto& w : layer.warnings) out.warnings.push_back(std::string(kAssetLayerFile) + ": " + w);
    return out;
}

}  // namespace heliograph::publish
