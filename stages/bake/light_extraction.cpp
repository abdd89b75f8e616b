#include "stages/bake/light_extraction.h"

#include "stages/bake/cube_math.h"

#include <algorithm>
#include <numeric>

namespace heliograph::bake {

BrightTexels extractBrightTexels(const std::vector<float>& level, std::uint32_t size, std::uint32_t maxCount,
                                 double threshold) {
    BrightTexels out;
    out.size = size;
    const std::size_t n = std::size_t(6) * size * size;
    std::vector<double> lum(n), omega(n);
    double power = 0, area = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const float* p = &level[4 * i];
        lum[i] = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
        std::uint32_t x = i % size, y = (i / size) % size;
        omega[i] = cubeTexelSolidAngle(x, y, size);
        power += lum[i] * omega[i];
        area += omega[i];
    }
    if (maxCount == 0 || power <= 0) return out;
    const double cut = threshold * power / area;
    std::vector<std::uint32_t> candidates;
    for (std::size_t i = 0; i < n; ++i)
        if (lum[i] > cut) candidates.push_back(static_cast<std::uint32_t>(i));
    // Most power first; ties broken by index so the choice is deterministic.
    std::sort(candidates.begin(), candidates.end(), [&](std::uint32_t a, std::uint32_t b) {
        double ea = lum[a] * omega[a], eb = lum[b] * omega[b];
        return ea != eb ? ea > eb : a < b;
    });
    if (candidates.size() > maxCount) candidates.resize(maxCount);
    std::sort(candidates.begin(), candidates.end());
    double taken = 0;
    for (std::uint32_t i : candidates) {
        std::uint32_t x = i % size, y = (i / size) % size, face = i / (size * size);
        glm::dvec3 d = cubeDirection(face, (x + 0.5) / size, (y + 0.5) / size);
        const float* p = &level[4 * std::size_t(i)];
        out.indices.push_back(i);
        out.table.insert(out.table.end(), {float(d.x), float(d.y), float(d.z), float(omega[i]), p[0], p[1], p[2], 0.0f});
        taken += lum[i] * omega[i];
    }
    out.energyFraction = taken / power;
    return out;
}

std::vector<std::uint32_t> extractionMask(const BrightTexels& bright) {
    std::vector<std::uint32_t> mask(std::size_t(6) * bright.size * bright.size, 0u);
    const std::uint32_t n = bright.size;
    for (std::uint32_t i : bright.indices) mask.at(i) = 1u;
    for (std::uint32_t i : bright.indices) {
        const std::uint32_t face = i / (n * n), x = i % n, y = (i / n) % n;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                // The neighbour's centre, past the face's edge where it is: cubeFaceCoords finds
                // the face it lies on.
                glm::dvec3 d = cubeDirection(face, (x + 0.5 + dx) / n, (y + 0.5 + dy) / n);
                std::uint32_t f;
                double s, t;
                cubeFaceCoords(d, f, s, t);
                auto at = [&](double c) { return std::min(n - 1, std::uint32_t(std::max(0.0, c * n))); };
                std::uint32_t& flag = mask[(std::size_t(f) * n + at(t)) * n + at(s)];
                if (flag == 0u) flag = 2u;
            }
    }
    return mask;
}

}  // namespace heliograph::bake
