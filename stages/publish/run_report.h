// The once-per-run outputs: OUT/report.json (the run's JSON summary, every stage instance with
// stage, scene | environment, status, reason, seconds) and OUT/index.html, the review page
// (review_page.cpp: per scene the video, a frame scrubber, the contact sheet, the environment,
// the bake's error, stage timings and what was left out, the USD layers; offline, file://).
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace heliograph::publish {

void writeRunReport(const std::filesystem::path& outDir, const nlohmann::json& report);
// The page alone (no file I/O). scenesOnDisk: per scene stem, {"files": publish.json's files,
// "environment": ibl/environment.json} as writeIndexHtml reads them from OUT/<stem>/.
std::string indexHtml(const nlohmann::json& report, const nlohmann::json& scenesOnDisk = nlohmann::json::object());
nlohmann::json scenesOnDisk(const std::filesystem::path& outDir, const nlohmann::json& report);
// A path segment percent-encoded for an href (every byte but RFC 3986's unreserved ones).
std::string urlSegment(const std::string& segment);
void writeIndexHtml(const std::filesystem::path& outDir, const nlohmann::json& report);

}  // namespace heliograph::publish
