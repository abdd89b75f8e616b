// Content hashes (XXH3-128, hex) for files and byte ranges; used in manifests and cache keys.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

namespace heliograph {

std::string hashBytes(std::span<const std::uint8_t> bytes);  // 32 hex digits
std::string hashFile(const std::filesystem::path& path);      // streams the file

}  // namespace heliograph
