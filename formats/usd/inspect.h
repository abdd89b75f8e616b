// `heliograph inspect` for USD: the composed prim tree and what import makes of it.
#pragma once

#include "formats/usd/stage.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <ostream>

namespace heliograph::usd {

// Describes a composed stage: stage metadata, every prim (path, type, specifier, kind, active,
// visibility, purpose, drawn, primStack: the layer and path of every contributing spec, strongest
// first), per mesh its face/vertex counts, scheme and tags, materials with the
// prims bound to them, lights (resolved dome texture, intensity, exposure, colour, transform),
// cameras, world bounds and import warnings. Every prim is an object carrying its full path.
nlohmann::json describeStage(const Stage& stage);

// Opens `path` and prints describeStage as JSON (`json`) or as an indented text tree.
// Throws InputError like importUsd.
void printInspect(const std::filesystem::path& path, const StageOptions& options, bool json, std::ostream& out);

}  // namespace heliograph::usd
