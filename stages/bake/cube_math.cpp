#include "stages/bake/cube_math.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace heliograph::bake {

glm::dvec3 cubeDirection(std::uint32_t face, double s, double t) {
    double a = 2.0 * s - 1.0, b = 2.0 * t - 1.0;
    glm::dvec3 d;
    switch (face) {
        case 0: d = {1.0, -b, -a}; break;
        case 1: d = {-1.0, -b, a}; break;
        case 2: d = {a, 1.0, b}; break;
        case 3: d = {a, -1.0, -b}; break;
        case 4: d = {a, -b, 1.0}; break;
        default: d = {-a, -b, -1.0}; break;
    }
    return glm::normalize(d);
}

void cubeFaceCoords(const glm::dvec3& d, std::uint32_t& face, double& s, double& t) {
    glm::dvec3 a = glm::abs(d);
    double sc, tc, ma;
    if (a.x >= a.y && a.x >= a.z) {
        ma = a.x;
        face = d.x >= 0 ? 0 : 1;
        sc = d.x >= 0 ? -d.z : d.z;
        tc = -d.y;
    } else if (a.y >= a.z) {
        ma = a.y;
        face = d.y >= 0 ? 2 : 3;
        sc = d.x;
        tc = d.y >= 0 ? d.z : -d.z;
    } else {
        ma = a.z;
        face = d.z >= 0 ? 4 : 5;
        sc = d.z >= 0 ? d.x : -d.x;
        tc = -d.y;
    }
    s = 0.5 * (sc / ma + 1.0);
    t = 0.5 * (tc / ma + 1.0);
}

namespace {
double areaElement(double x, double y) { return std::atan2(x * y, std::sqrt(x * x + y * y + 1.0)); }
}  // namespace

double cubeTexelSolidAngle(std::uint32_t x, std::uint32_t y, std::uint32_t size) {
    double inv = 2.0 / size;
    double x0 = x * inv - 1.0, x1 = x0 + inv, y0 = y * inv - 1.0, y1 = y0 + inv;
    return areaElement(x0, y0) - areaElement(x0, y1) - areaElement(x1, y0) + areaElement(x1, y1);
}

glm::dvec2 directionToLatLong(const glm::dvec3& d) {
    using std::numbers::pi;
    double u = (std::atan2(d.z, d.x) + 0.5 * pi) / (2.0 * pi);
    u -= std::floor(u);
    double v = std::acos(std::clamp(d.y, -1.0, 1.0)) / pi;
    return {u, v};
}

glm::dvec3 latLongToDirection(double u, double v) {
    using std::numbers::pi;
    double phi = 2.0 * pi * u - 0.5 * pi, theta = pi * v;
    return {std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
}

glm::dvec3 rotateAboutUp(const glm::dvec3& d, double degrees) {
    double r = degrees * std::numbers::pi / 180.0, c = std::cos(r), s = std::sin(r);
    // Right-handed rotation about +Y: +Z turns towards +X.
    return {c * d.x + s * d.z, d.y, -s * d.x + c * d.z};
}

}  // namespace heliograph::bake
