#include "stages/bake/host_cube.h"

#include "stages/bake/cube_math.h"

#include <algorithm>
#include <cmath>

namespace heliograph::bake {

glm::dvec3 sampleCube(const HostTexture& cube, std::uint32_t mip, const glm::dvec3& d) {
    std::uint32_t face;
    double s, t;
    cubeFaceCoords(d, face, s, t);
    const std::uint32_t n = cube.mipSize(mip);
    double x = std::clamp(s * n - 0.5, 0.0, n - 1.0), y = std::clamp(t * n - 0.5, 0.0, n - 1.0);
    std::uint32_t x0 = static_cast<std::uint32_t>(x), y0 = static_cast<std::uint32_t>(y);
    std::uint32_t x1 = std::min(x0 + 1, n - 1), y1 = std::min(y0 + 1, n - 1);
    double fx = x - x0, fy = y - y0;
    auto at = [&](std::uint32_t xx, std::uint32_t yy) {
        const float* p = cube.texel(mip, face, xx, yy);
        return glm::dvec3(p[0], p[1], p[2]);
    };
    return glm::mix(glm::mix(at(x0, y0), at(x1, y0), fx), glm::mix(at(x0, y1), at(x1, y1), fx), fy);
}

glm::dvec3 cubeTexelAt(const HostTexture& cube, std::uint32_t mip, const glm::dvec3& d) {
    std::uint32_t face;
    double s, t;
    cubeFaceCoords(d, face, s, t);
    const std::uint32_t n = cube.mipSize(mip);
    auto x = std::min<std::uint32_t>(static_cast<std::uint32_t>(s * n), n - 1);
    auto y = std::min<std::uint32_t>(static_cast<std::uint32_t>(t * n), n - 1);
    const float* p = cube.texel(mip, face, x, y);
    return {p[0], p[1], p[2]};
}

std::vector<float> cubeToLatLong(const HostTexture& cube, std::uint32_t mip, std::uint32_t width) {
    const std::uint32_t height = width / 2;
    std::vector<float> out(std::size_t(width) * height * 3);
    for (std::uint32_t y = 0; y < height; ++y)
        for (std::uint32_t x = 0; x < width; ++x) {
            glm::dvec3 c = sampleCube(cube, mip, latLongToDirection((x + 0.5) / width, (y + 0.5) / height));
            float* p = &out[(std::size_t(y) * width + x) * 3];
            p[0] = float(c.r);
            p[1] = float(c.g);
            p[2] = float(c.b);
        }
    return out;
}

float maxValue(const HostTexture& t, std::uint64_t* nonFinite) {
    float m = 0.0f;
    std::uint64_t bad = 0;
    for (const auto& level : t.levels)
        for (std::size_t i = 0; i < level.size(); ++i) {
            if (t.channels == 4 && i % 4 == 3) continue;  // alpha is always 1: not radiance
            float v = level[i];
            if (!std::isfinite(v))
                ++bad;
            else
                m = std::max(m, v);
        }
    if (nonFinite) *nonFinite = bad;
    return m;
}

}  // namespace heliograph::bake
