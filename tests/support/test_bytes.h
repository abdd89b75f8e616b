// Raw file bytes for tests: write, read back, and deterministic garbage.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace heliograph::test {

void writeBytes(const std::filesystem::path& path, const std::string& bytes);  // truncates
std::string readBytes(const std::filesystem::path& path);
// Deterministic pseudo-random bytes (xorshift32), for "garbage" files and fuzz-like loops.
std::string garbageBytes(std::size_t count, unsigned seed);

}  // namespace heliograph::test
