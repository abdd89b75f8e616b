#include "pipeline/turntable/asset_scan.h"

#include "formats/usd/asset_resolver.h"
#include "formats/usd/crate.h"
#include "formats/usd/layer_assets.h"
#include "formats/usd/usdz.h"
#include "pipeline/core/error.h"

#include <nlohmann/json.hpp>

#include <cstring>
#include <fstream>
#include <regex>

namespace heliograph::turntable {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

bool usdLayerName(const std::string& name) {
    const std::string e = lower(fs::path(name).extension().string());
    return e == ".usda" || e == ".usd" || e == ".usdc";
}

std::vector<std::string> layerPaths(const usd::SharedBytes& bytes, const std::string& id) {
    if (!usd::isCrate(bytes.data)) return textAssetPaths(bytes.data);
    try {
        return usd::layerAssetPaths(*usd::readCrate(bytes, id));
    } catch (const InputError&) {
        return {};
    }
}

// What the package's layers name outside it, relative to the package file's directory (as the
// resolver anchors a path that climbs out of a package).
std::vector<std::string> packagePaths(const fs::path& file) {
    std::vector<std::string> out;
    try {
        auto pkg = usd::UsdzPackage::open(file.string());
        usd::AssetResolver resolver;
        for (const auto& m : pkg->members()) {
            if (!usdLayerName(m.name)) continue;
            const std::string id = file.string() + "[" + m.name + "]";
            for (const auto& authored : layerPaths(pkg->shared(m), id)) {
                const std::string resolved = resolver.resolve(authored, id);
                std::string inner, member;
                if (usd::splitPackagePath(resolved, inner, member)) continue;
                const fs::path p(resolved);
                out.push_back(p.is_absolute() && fs::path(authored).is_relative()
                                  ? p.lexically_relative(file.parent_path()).generic_string()
                                  : resolved);
            }
        }
    } catch (const InputError&) {
    }
    return out;
}

// The JSON chunk of a binary glTF (magic, version, length; then chunk length, type "JSON").
std::vector<std::string> glbPaths(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    char header[20] = {};
    if (!in.read(header, sizeof header) || std::memcmp(header, "glTF", 4) != 0 || std::memcmp(header + 16, "JSON", 4) != 0)
        return {};
    std::uint32_t length = 0;
    std::memcpy(&length, header + 12, 4);
    std::string text(std::min<std::uint32_t>(length, 64u << 20), '\0');
    if (!in.read(text.data(), static_cast<std::streamsize>(text.size()))) return {};
    std::vector<std::string> out;
    json j = json::parse(text, nullptr, false);
    if (!j.is_object()) return out;
    for (const char* list : {"buffers", "images"})
        if (j.contains(list) && j[list].is_array())
            for (const auto& b : j[list])
                if (b.is_object() && b.contains("uri") && b["uri"].is_string()) {
                    std::string uri = b["uri"];
                    if (!uri.starts_with("data:")) out.push_back(uri);
                }
    return out;
}

}  // namespace

std::vector<std::string> textAssetPaths(std::string_view text) {
    std::vector<std::string> out;
    static const std::regex asset(R"(@@@([^@]*)@@@|@([^@\n]+)@)");
    for (auto it = std::cregex_iterator(text.data(), text.data() + text.size(), asset); it != std::cregex_iterator(); ++it) {
        std::string p = (*it)[1].matched ? (*it)[1].str() : (*it)[2].str();
        if (!p.empty()) out.push_back(p);
    }
    return out;
}

std::optional<std::vector<std::string>> binaryAssetPaths(const fs::path& file) {
    const std::string e = lower(file.extension().string());
    if (e == ".usdz") return packagePaths(file);
    if (e == ".glb") return glbPaths(file);
    if (!usdLayerName(file.string())) return std::nullopt;
    char head[8] = {};
    std::ifstream(file, std::ios::binary).read(head, sizeof head);
    if (!usd::isCrate(std::string_view(head, sizeof head))) return std::nullopt;
    try {
        return layerPaths(usd::mapFile(file.string()), file.string());
    } catch (const InputError&) {
        return std::vector<std::string>{};
    }
}

}  // namespace heliograph::turntable
