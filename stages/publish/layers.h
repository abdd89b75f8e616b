// The usda layers a published turntable carries, as deterministic text (fixed number formatting,
// fixed order, no timestamps), per shared/reference/usd-subset.md "The layer the stage writes":
//  turntable.usda: references the asset, spins it about the up axis with xformOp:rotateY (or
//                  rotateZ for Z-up) timeSamples 0 .. 360(n-1)/n over n frames so the loop is
//                  seamless, holds the camera, and sublayers lighting.usda.
//  lighting.usda:  a DomeLight whose inputs:texture:file is the radiance lat-long EXR, the baked
//                  products as custom pipeline:ibl:* asset attributes, content hashes in
//                  customData. Without an environment, a DomeLight of the constant ambient colour.
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <string>

namespace heliograph::publish {

struct TurntableLayer {
    std::string assetPath;      // as written in the reference, relative to the layer
    std::string sceneHash;      // content hash of the scene file
    bool zUp = false;
    std::uint32_t frames = 1;
    std::uint32_t firstFrame = 1;  // time code of frame 0: frame.####.png is numbered by time code
    double framesPerSecond = 24.0;
    glm::dvec3 pivot{0.0};      // the renderer spins about this point
    std::array<double, 16> cameraEyeToWorld{};  // column-major (USD row-vector rows)
    double verticalFov = 0.5;   // radians
    double aspect = 1.0;        // width / height
    double nearClip = 0.01, farClip = 100.0;
    double metersPerUnit = 0.01;  // the source's (USD's fallback is centimetres)
};
std::string turntableUsda(const TurntableLayer& t);

struct LightingLayer {
    bool zUp = false;
    double metersPerUnit = 0.01;  // the source's, as turntable.usda says (every layer we publish states it)
    bool constantAmbient = true;
    // The asset's own DomeLight lights it: the layer adds no light, only the IBL products (on a
    // Scope), so the composed stage holds one DomeLight.
    bool sceneDome = false;
    glm::vec3 ambient{0.03f};
    std::string environment;  // source name: "studio.hdr", "SkyLight"
    std::string sourceHash;   // content hash of the source (file) or the sky parameters
    float intensity = 1.0f;
    glm::vec3 color{1.0f};
    std::array<double, 9> rotation{1, 0, 0, 0, 1, 0, 0, 0, 1};  // row-major 3x3, dome -> world
    std::uint32_t specularMipCount = 0;
    // Product files relative to the layer, and their content hashes.
    std::string radianceFile, radianceHash;
    std::string environmentFile, environmentHash;
    std::string irradianceFile, irradianceHash;
    std::string specularFile, specularHash;
    std::string brdfLutFile, brdfLutHash;
};
std::string lightingUsda(const LightingLayer& l);

// Shortest text that reads back as the same double (deterministic across runs).
std::string usdNumber(double v);

}  // namespace heliograph::publish
