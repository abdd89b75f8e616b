// The seed's SkyLight parameters: sun direction, zenith, horizon and ground colours, plus the
// sun's size and radiance. Parsed from "sun=ELEV,AZIM zenith=R,G,B horizon=R,G,B ground=R,G,B
// size=DEG intensity=L" (keys in any order, separated by spaces or ';').
// Azimuth 0 is +Z (the lat-long image centre) and 90 is +X; elevation 90 is +Y (straight up).
#pragma once

#include <glm/glm.hpp>

#include <string>

namespace heliograph::bake {

struct SkyParams {
    float sunElevation = 35.0f;  // degrees
    float sunAzimuth = 120.0f;   // degrees
    glm::vec3 zenith{0.25f, 0.45f, 1.0f};
    glm::vec3 horizon{0.85f, 0.88f, 0.95f};
    glm::vec3 ground{0.22f, 0.2f, 0.18f};
    float sunSize = 0.53f;          // angular diameter, degrees (the real sun's)
    float sunIntensity = 50000.0f;  // radiance of the disc
    glm::vec3 sunColor{1.0f, 0.96f, 0.9f};

    glm::dvec3 sunDirection() const;
    std::string canonical() const;  // every parameter, fixed formatting: for manifests and keys
};

// Throws std::invalid_argument with a one-line message naming the bad key.
SkyParams parseSkyParams(const std::string& text);

}  // namespace heliograph::bake
