// The once-per-run outputs: OUT/report.json (the run's JSON summary, every stage instance with
// stage, scene | environment, status, reason, seconds) and OUT/index.html (one offline page:
// every scene's contact sheet, its status and timings, and the cache hits).
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace heliograph::publish {

void writeRunReport(const std::filesystem::path& outDir, const nlohmann::json& report);
// The page alone (no file I/O), for tests.
std::string indexHtml(const nlohmann::json& report);
void writeIndexHtml(const std::filesystem::path& outDir, const nlohmann::json& report);

}  // namespace heliograph::publish
