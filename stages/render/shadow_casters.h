// Shadow casters at the coarsest refinement the shadow map can tell apart from the rendered one.
// A shadow map texel covers a patch of the object (2.75 mm on a 1.35-unit torus at 2048^2); the
// torus of the render benchmark at --complexity veryhigh has edges 4-6 texels long, and its
// level-1 facets already lie within 0.14 texel of the limit surface: rendering all 589,824
// triangles into the map spent ~60 ms a frame on detail the map cannot hold.
#pragma once

#include "formats/scene.h"
#include "stages/subdivide/refine.h"

#include <map>
#include <optional>

namespace heliograph::render {

// The largest distance between a triangle mesh's facets and the smooth surface its vertices and
// normals sample, estimated per edge as |a - b| x angle(n_a, n_b) / 8 (exact to leading order for
// a circle: the sagitta R (1 - cos(phi / 2)) with chord R phi). Edges whose normals are
// discontinuous (creases) count like curved ones: an overestimate, the safe side.
double maxFacetSag(const scene::TriangleMesh& mesh);

// The coarsest refinement of `cage` below `level` whose facets stay within `tolerance` (object
// units) of the surface, or nothing when no coarser level is close enough (or the cage is not
// subdivided, or `level` < 2: level 0 is the cage itself, off the limit surface). The mesh comes
// with the same ranges as the level-`level` one, so draws index both alike.
std::optional<scene::TriangleMesh> coarserShadowCaster(const scene::Mesh& cage, int level, double tolerance,
                                                       const subdivide::RefineOptions& options);

// A shadow map texel's size at the object, as the frame uniforms place the map (the bounding
// sphere's diameter with a 2 % margin over `mapSize` texels), and the caster tolerance: a quarter
// texel, well inside the 1.5-texel normal offset of the shadow test.
double shadowTexelWorld(double sphereRadius, std::uint32_t mapSize);
inline constexpr double kShadowCasterTexels = 0.25;

// Each instanced mesh's caster tolerance (kShadowCasterTexels of a `mapSize` map over the
// bounding sphere) in the mesh's own units at the largest scale any instance gives it.
std::map<int, double> casterTolerances(const scene::Scene& scene, double sphereRadius, std::uint32_t mapSize);

}  // namespace heliograph::render
