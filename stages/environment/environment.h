// The seed's Environment: the five products the PBR shader samples, plus a scalar.
// It crosses pins as std::shared_ptr<const Environment>: copying a wire is a refcount bump, and
// whoever holds the pointer keeps the textures alive (keep-alive with the consumer).
// GPU handles here are transient: never hashed, never written to disk (the seed's save bug).
#pragma once

#include "pipeline/gpu/texture_pool.h"

#include <cstdint>
#include <memory>

namespace heliograph {

struct Environment {
    std::shared_ptr<const gpu::Texture> env_cube;     // radiance cube, full mip chain
    std::shared_ptr<const gpu::Texture> irradiance;   // cosine convolution, E / pi
    std::shared_ptr<const gpu::Texture> prefiltered;  // GGX, mip i = roughness i / (count - 1)
    std::uint32_t prefiltered_mip_count = 0;
    std::shared_ptr<const gpu::Texture> brdf_lut;     // 2D RG16F: x = NdotV, y = roughness
    float intensity = 1.0f;
};

using EnvironmentPtr = std::shared_ptr<const Environment>;

// The seed's LightProbe: the same products with another intensity (a new Environment that
// shares the textures; the input is never mutated).
inline EnvironmentPtr withIntensity(const EnvironmentPtr& env, float intensity) {
    auto out = std::make_shared<Environment>(*env);
    out->intensity = intensity;
    return out;
}

}  // namespace heliograph
