// UsdGeom implicit surfaces tessellated into polygon meshes (scheme none, vertex normals).
#pragma once

#include "formats/scene.h"

namespace heliograph::usd {

// Segment counts: enough for a smooth silhouette at turntable resolutions.
constexpr int kGprimSlices = 32;  // around the axis
constexpr int kGprimStacks = 16;  // pole to pole

// axis: 0 = X, 1 = Y, 2 = Z (UsdGeom "axis" token).
scene::Mesh tessellateCube(double size);
scene::Mesh tessellateSphere(double radius);
scene::Mesh tessellateCylinder(double radius, double height, int axis);
scene::Mesh tessellateCone(double radius, double height, int axis);
scene::Mesh tessellateCapsule(double radius, double height, int axis);

}  // namespace heliograph::usd
