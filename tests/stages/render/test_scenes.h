// Scenes the render tests build themselves (no shared assets): a UV sphere, a box, a ground
// plane, a torus cage, and constant or direction-coded lat-long environments.
#pragma once

#include "formats/scene.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <functional>
#include <vector>

namespace heliograph::test {

// UV sphere, scheme None, authored vertex normals and st (seams duplicated).
scene::Mesh sphereMesh(float radius, int segments = 64, int rings = 32);
// Axis-aligned box centred at the origin, scheme None, flat normals.
scene::Mesh boxMesh(glm::vec3 halfExtent);
// A square in the XZ plane (normal +Y), scheme None.
scene::Mesh planeMesh(float halfSize);
// Torus cage of quads (Catmull-Clark), `around` x `tube` faces, about the Y axis.
scene::Mesh torusCage(int around, int tube, float major, float minor);

// Adds mesh + material + one instance; returns the instance index.
int addObject(scene::Scene& s, scene::Mesh mesh, scene::Material material, const glm::dmat4& world = glm::dmat4(1.0));

scene::Material lambertWhite();  // base 1, metallic 0, roughness 1, ior 1 (F0 = 0)
scene::Material gold();          // the seed's gold: base (1, 0.766, 0.336), metallic 1, roughness 0.3
// The no-environment golden image's scene: a blue plastic sphere on a white plane.
scene::Scene goldenScene();

struct LatLong {
    std::uint32_t width = 0, height = 0;
    std::vector<float> rgba;
};
LatLong constantLatLong(std::uint32_t width, glm::vec3 value);
LatLong latLongFrom(std::uint32_t width, const std::function<glm::vec3(const glm::dvec3&)>& radiance);

}  // namespace heliograph::test
