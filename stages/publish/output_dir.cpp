#include "stages/publish/output_dir.h"

#include "pipeline/core/error.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <set>

namespace heliograph::publish {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {
std::optional<json> readJson(const fs::path& file) {
    std::ifstream in(file);
    if (!in) return std::nullopt;
    json j = json::parse(in, nullptr, false);
    if (j.is_discarded() || !j.is_object()) return std::nullopt;
    return j;
}

std::vector<std::string> listedFiles(const json& files) {
    std::vector<std::string> out;
    if (files.is_object())
        for (const auto& [name, info] : files.items()) out.push_back(name);
    else if (files.is_array())
        for (const auto& f : files)
            if (f.is_string()) out.push_back(f.get<std::string>());
    return out;
}

bool isCurrentOrAbove(const fs::path& dir) {
    std::error_code ec;
    const fs::path cwd = fs::current_path(ec);
    if (ec) return false;
    const fs::path d = fs::weakly_canonical(dir, ec);
    if (ec) return false;
    for (fs::path p = cwd; !p.empty(); p = p.parent_path()) {
        if (p == d) return true;
        if (p == p.parent_path()) break;
    }
    return false;
}

[[noreturn]] void refuse(const std::string& option, const fs::path& dir, const std::string& why) {
    throw InputError(option, dir.string() + " " + why);
}
}  // namespace

std::optional<OutputManifest> outputManifest(const fs::path& dir) {
    struct Candidate {
        const char* file;
        const char* kind;
    };
    for (const Candidate c : {Candidate{"publish.json", kOutputKindPublished}, Candidate{"render.json", kOutputKindTurntable},
                              Candidate{"environment.json", kOutputKindEnvironment}, Candidate{"report.json", kOutputKindRun}}) {
        auto j = readJson(dir / c.file);
        if (!j) continue;
        // Older outputs carry no "kind": a publish.json with its key, a run's report.json.
        const std::string kind = j->value("kind", "");
        const bool ours = (j->contains("heliograph") && kind == c.kind) ||
                          (std::string(c.file) == "publish.json" && j->contains("key") && j->contains("files")) ||
                          (std::string(c.file) == "report.json" && j->contains("heliograph") && j->contains("command"));
        if (!ours) continue;
        OutputManifest m{dir / c.file, c.kind, listedFiles(j->value("files", json()))};
        m.files.push_back(c.file);
        return m;
    }
    return std::nullopt;
}

void checkCreatable(const fs::path& dir, const std::string& option) {
    std::error_code ec;
    for (fs::path p = fs::absolute(dir).lexically_normal(); !p.empty(); p = p.parent_path()) {
        if (fs::is_directory(p, ec)) break;
        if (fs::exists(p, ec)) {
            if (p == fs::absolute(dir).lexically_normal())
                refuse(option, dir, "is a file: Heliograph writes a directory there and never replaces a file");
            refuse(option, dir, "cannot be created: " + p.string() + " is a file");
        }
        if (p == p.parent_path()) break;
    }
}

void checkReplaceable(const fs::path& dir, const std::string& kind, const std::string& option, bool force) {
    std::error_code ec;
    checkCreatable(dir, option);
    if (!fs::exists(dir, ec)) return;
    if (isCurrentOrAbove(dir))
        refuse(option, dir, "is the current directory or holds it: write the output into a new directory");
    if (fs::is_empty(dir, ec) || force) return;
    const auto m = outputManifest(dir);
    if (!m)
        refuse(option, dir, "holds files Heliograph did not write: choose a new directory, or pass --force to "
                            "replace it");
    if (m->kind != kind)
        refuse(option, dir, "is a Heliograph " + m->kind + " output, not a " + kind + ": choose another directory, or "
                            "pass --force to replace it");
    std::set<fs::path> listed, parents;
    for (const auto& f : m->files) {
        listed.insert(fs::path(f).lexically_normal());
        for (fs::path p = fs::path(f).lexically_normal().parent_path(); !p.empty(); p = p.parent_path()) parents.insert(p);
    }
    for (auto it = fs::recursive_directory_iterator(dir, ec); it != fs::recursive_directory_iterator(); it.increment(ec)) {
        const fs::path rel = it->path().lexically_relative(dir);
        if (listed.count(rel) || (it->is_directory(ec) && parents.count(rel))) continue;
        refuse(option, dir, "holds " + rel.string() + ", which Heliograph did not write there: choose a new "
                            "directory, or pass --force to replace it");
    }
}

}  // namespace heliograph::publish
