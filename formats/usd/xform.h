// UsdGeomXformable: xformOpOrder → a local matrix. Matrices are glm's column-vector form; USD's
// row-vector matrix4d (translation in the 4th row) loads unchanged into glm's column-major storage.
#pragma once

#include "formats/usd/stage.h"

#include <glm/glm.hpp>

#include <string>

namespace heliograph::usd {

// The matrix of one op, `opName` as in xformOpOrder without "!invert!" ("xformOp:rotateXYZ:pivot"),
// `value` the attribute value. Returns false for an unknown op type or a value of the wrong shape.
bool xformOpMatrix(const std::string& opName, const Value& value, glm::dmat4& out);

// A 4x4 row-major USD matrix value (16 numbers) as a glm matrix.
glm::dmat4 matrixFromUsd(const NumArray& m);

struct LocalTransform {
    glm::dmat4 matrix{1.0};
    bool resetsXformStack = false;
};

// The prim's local transform from its xformOpOrder. An op named in the order without a value, or
// of an unknown type, is skipped with a note in `warnings` (USD warns and ignores it too).
LocalTransform localTransform(const Stage& stage, const Prim& prim, std::vector<std::string>* warnings = nullptr);

// parentWorld * local, or local alone when the prim resets the xform stack.
glm::dmat4 worldTransform(const Stage& stage, const Prim& prim);

}  // namespace heliograph::usd
