// An Environment as cache bytes and back. The three cubes are stored as RGBA32F KTX2 (exactly
// the texels the bake produced, so a render from a reloaded environment is bit-identical to one
// from a fresh bake), plus radiance.exr (mip 0 as a lat-long, the file lighting.usda's DomeLight
// names) and environment.json (source, parameters, conventions). The BRDF LUT is not part of it:
// it is its own stage's artifact, shared by every environment.
// Loading is read + upload; no GPU handle is ever written (the seed's save bug).
#pragma once

#include "pipeline/engine/artifact_cache.h"
#include "pipeline/gpu/device.h"
#include "pipeline/gpu/texture_pool.h"
#include "stages/bake/baker.h"
#include "stages/environment/environment.h"

#include <nlohmann/json.hpp>

namespace heliograph::environment {

// File names inside an environment artifact.
inline constexpr const char* kEnvCubeFile = "env_cube.ktx2";
inline constexpr const char* kIrradianceFile = "irradiance.ktx2";
inline constexpr const char* kPrefilteredFile = "prefiltered.ktx2";
inline constexpr const char* kRadianceExrFile = "radiance.exr";
inline constexpr const char* kManifestFile = "environment.json";

// baker:  reads the textures back.  env: the bake (brdf_lut ignored).  info: source and settings.
void saveEnvironment(const bake::Baker& baker, const Environment& env, const nlohmann::json& info,
                     engine::ArtifactWriter& out);
// Reads and uploads the cubes (brdf_lut left null, intensity 1). Throws on malformed files.
EnvironmentPtr loadEnvironment(const engine::ArtifactReader& in, const std::shared_ptr<const gpu::Device>& device,
                               gpu::TexturePool& pool);

// A cube of the artifact (kEnvCubeFile, kIrradianceFile, kPrefilteredFile) on the host, exactly
// the texels the bake produced; and the BrdfLut stage's brdf_lut.ktx2 (RG, 2 channels).
bake::HostTexture readCube(const engine::ArtifactReader& in, const std::string& name);
bake::HostTexture readLut(const engine::ArtifactReader& in);
inline constexpr const char* kLutFile = "brdf_lut.ktx2";

// An environment's and the BRDF LUT's cache entries as the products a user gets (bake -o, a
// publish's ibl/): bake::writeBakeProducts from their texels and their bake records (the LUT's
// pass timing: `lutRan` false records it as read from the cache in `lutSeconds`).
nlohmann::json writeProducts(const std::filesystem::path& dir, const engine::ArtifactReader& env,
                             const engine::ArtifactReader& lut, bool exr, bool lutRan, double lutSeconds,
                             nlohmann::json extra = nlohmann::json::object());

// Uploads a cube texture (RGBA32F, all mips) from KTX2 bytes; the texture ends shader-readable.
std::shared_ptr<const gpu::Texture> uploadCube(const std::shared_ptr<const gpu::Device>& device, gpu::TexturePool& pool,
                                               std::span<const std::uint8_t> ktx2Bytes, const std::string& name);

}  // namespace heliograph::environment
