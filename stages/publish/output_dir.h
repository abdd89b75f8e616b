// Outputs that are ours. Every directory Heliograph writes carries a manifest naming it and
// listing its files: render -o (render.json, kind "turntable"), bake -o (environment.json,
// kind "environment"), each published scene of run --out (publish.json, kind "published
// turntable") and the run's own root (report.json, kind "run"). So that:
//  - an output is replaced only when everything in it is what its manifest lists: a directory
//    that holds anything else (a user's notes, a subfolder) is refused, naming one such file,
//    unless --force; a regular file is never replaced by a directory; the current directory
//    (or one above it) is never replaced;
//  - discovery never mistakes an output for scenes, wherever it lies (outputsIn).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace heliograph::publish {

inline constexpr const char* kOutputKindTurntable = "turntable";
inline constexpr const char* kOutputKindEnvironment = "environment";
inline constexpr const char* kOutputKindPublished = "published turntable";
inline constexpr const char* kOutputKindRun = "run";

// The manifest file and kind of a Heliograph output directory, if `dir` is one.
struct OutputManifest {
    std::filesystem::path file;
    std::string kind;
    std::vector<std::string> files;  // what it says it wrote (relative), itself included
};
std::optional<OutputManifest> outputManifest(const std::filesystem::path& dir);

// InputError (naming `option` and the directory) unless `dir` may be replaced by a new output
// of `kind`: it does not exist (nor does any ancestor that is a file), or it is an empty
// directory, or it is an output of that kind holding nothing but what its manifest lists.
// force: any directory but the current one (or one above it) may be replaced.
void checkReplaceable(const std::filesystem::path& dir, const std::string& kind, const std::string& option,
                      bool force);
// InputError unless `dir` is, or can be created as, a directory (no file in the way).
void checkCreatable(const std::filesystem::path& dir, const std::string& option);

}  // namespace heliograph::publish
