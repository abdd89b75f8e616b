// The light scan behind discovery for the files that are not text: crate (usdc) layers, whatever
// their extension, by their asset-valued fields; .usdz packages by what their layers name outside
// the package; .glb files by the buffer and image URIs of their JSON chunk. And the text scan
// (@...@ in a usda layer) they share with discovery.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace heliograph::turntable {

// Asset paths written @...@ (or @@@...@@@) in usda text. Comments and strings are not parsed: a
// spurious @x@ in a comment can only make a file look referenced, and only if x exists.
std::vector<std::string> textAssetPaths(std::string_view text);

// The asset paths `file` names, as written relative to it, when it is a crate layer, a package or
// a .glb; nullopt for every other file. A file that cannot be read names nothing (import will say
// why); paths inside a package are its own business and are left out.
std::optional<std::vector<std::string>> binaryAssetPaths(const std::filesystem::path& file);

}  // namespace heliograph::turntable
