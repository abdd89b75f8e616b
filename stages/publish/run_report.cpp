#include "stages/publish/run_report.h"

#include "pipeline/core/atomic_file.h"

#include <fmt/format.h>

#include <cctype>
#include <fstream>

namespace heliograph::publish {
using nlohmann::json;

void writeRunReport(const std::filesystem::path& outDir, const json& report) {
    std::filesystem::create_directories(outDir);
    writeFileAtomic(outDir / "report.json", report.dump(2) + "\n");
}

// A path segment as a URL writes it: RFC 3986 unreserved characters as they are, every other
// byte percent-encoded ("pct%20" -> "pct%2520", "a#b" -> "a%23b").
std::string urlSegment(const std::string& segment) {
    std::string out;
    for (unsigned char c : segment) {
        if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~') out += char(c);
        else out += fmt::format("%{:02X}", c);
    }
    return out;
}

json scenesOnDisk(const std::filesystem::path& outDir, const json& report) {
    json out = json::object();
    auto readJson = [](const std::filesystem::path& p) {
        std::ifstream in(p);
        json j = in ? json::parse(in, nullptr, false) : json();
        return j.is_discarded() ? json() : j;
    };
    for (const auto& sc : report.value("scenes", json::array())) {
        const std::string stem = sc.value("stem", "");
        const json publish = readJson(outDir / stem / "publish.json");
        if (!publish.is_object()) continue;
        out[stem] = {{"files", publish.value("files", json::object())},
                     {"environment", readJson(outDir / stem / "ibl" / "environment.json")}};
    }
    return out;
}

void writeIndexHtml(const std::filesystem::path& outDir, const json& report) {
    std::filesystem::create_directories(outDir);
    writeFileAtomic(outDir / "index.html", indexHtml(report, scenesOnDisk(outDir, report)));
}

}  // namespace heliograph::publish
