// CPU mirrors of the GLSL conventions in shaders/common (cube.glsl, latlong.glsl), in double
// precision, for references, tests and cube -> lat-long conversion. Keep the two in step.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>

namespace heliograph::bake {

// Direction through face coordinates (s, t) in [0,1]^2 of Vulkan cube face 0..5 (+X -X +Y -Y +Z -Z).
glm::dvec3 cubeDirection(std::uint32_t face, double s, double t);
// Face and (s, t) for a direction (Vulkan's major-axis selection).
void cubeFaceCoords(const glm::dvec3& d, std::uint32_t& face, double& s, double& t);
// Exact solid angle of texel (x, y) on a face of `size` texels.
double cubeTexelSolidAngle(std::uint32_t x, std::uint32_t y, std::uint32_t size);

// USD DomeLight / OpenEXR lat-long: centre = +Z, u = 0.25 -> +X, v = 0 -> +Y.
glm::dvec2 directionToLatLong(const glm::dvec3& d);
glm::dvec3 latLongToDirection(double u, double v);

// Rotation of the environment about +Y by `degrees`: where a feature at direction d moves to.
glm::dvec3 rotateAboutUp(const glm::dvec3& d, double degrees);

}  // namespace heliograph::bake
