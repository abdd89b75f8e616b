// Typed reads of composed attribute values, lenient about float/double/half spellings.
#pragma once

#include "formats/scene.h"
#include "formats/usd/stage.h"

#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <vector>

namespace heliograph::usd {

std::optional<double> readScalar(const Stage& stage, const Prim& prim, const std::string& name);
std::optional<std::string> readToken(const Stage& stage, const Prim& prim, const std::string& name);
// Fixed-size tuple (float2/3/4, color3f, ...): exactly `n` numbers, else nullopt.
std::optional<std::vector<double>> readTuple(const Stage& stage, const Prim& prim, const std::string& name, int n);
std::optional<glm::vec3> readVec3(const Stage& stage, const Prim& prim, const std::string& name);
// Arrays; `width` numbers per element. nullopt when unauthored or of another shape.
const NumArray* readArray(const Stage& stage, const Prim& prim, const std::string& name, int width);
std::vector<int> toInts(const NumArray& a);
std::vector<float> toFloats(const NumArray& a);
std::vector<glm::vec2> toVec2s(const NumArray& a);
std::vector<glm::vec3> toVec3s(const NumArray& a);

scene::Interpolation parseInterpolation(const std::string& token, scene::Interpolation fallback);
const char* interpolationName(scene::Interpolation i);

// Reads primvar `name` (values, ":indices", interpolation metadata). False when unauthored.
template <typename T>
bool readPrimvar(const Stage& stage, const Prim& prim, const std::string& name, scene::Primvar<T>& out,
                 scene::Interpolation fallback);

}  // namespace heliograph::usd
