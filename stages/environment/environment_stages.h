// The seed's environment nodes as stage kinds, plus the BRDF LUT bake on its own:
//
//   BrdfLut            (LUT parameters)            -> gpu::Texture   baked once per parameters, shared
//                                                                    (the one BRDF LUT cache)
//   LoadEnvironment    (HDR/EXR file content)      -> Environment    bakes once per content change
//   SkyLight           (SkyParams)                 -> Environment    procedural sky, same bake passes
//   SkyTexture         (SkyParams, height)         -> gpu::Texture   the sky's lat-long alone
//   IblEnvironment     (equirect texture pin)      -> Environment    bakes another stage's texture
//   LightProbe         (Environment, LUT, scale)   -> Environment    the products with an intensity
//
// The three bake stages output the products without the LUT; LightProbe joins the shared LUT and
// sets the intensity, so changing a DomeLight's intensity re-bakes nothing. Keys name the file's
// content hash, never its path: the same bytes under two names bake once.
#pragma once

#include "pipeline/engine/stage.h"
#include "stages/bake/bake_settings.h"
#include "stages/bake/reference.h"
#include "stages/bake/sky_params.h"
#include "stages/environment/environment.h"

#include <glm/glm.hpp>

#include <filesystem>
#include <string>

namespace heliograph::bake {
struct BakeResult;
}

namespace heliograph::environment {

// The bake parameters an environment's products depend on (not the LUT's, not intensity).
void describeBakeSettings(engine::KeyBuilder& key, const bake::BakeSettings& s);

// What the bake stages (BrdfLut included) record beside their products: the source (type,
// path, content hash, size, repaired pixels), parameters and plan, the device that baked, its
// passes' timings and, when asked, the error estimate.
inline constexpr const char* kBakeRecordFile = "bake.json";

struct BakeOptions {
    // Multiplies the source's radiance (`bake --intensity`). 1 in a turntable run, where a
    // DomeLight's intensity is the LightProbe's, so changing it re-bakes nothing.
    float radianceScale = 1.0f;
    // > 0: measure the products at this many texels each against an fp64 reference over the
    // bake's own source (bake/error_estimate.h), recorded as "error_estimate".
    std::uint32_t errorTexels = 0;
};

class BrdfLutStage final : public engine::Stage {
public:
    explicit BrdfLutStage(bake::BakeSettings settings) : s_(std::move(settings)) {}
    std::string name() const override { return "BrdfLut"; }
    std::uint32_t version() const override { return 1; }
    const std::type_info& outputType() const override { return typeid(gpu::Texture); }
    void describe(engine::KeyBuilder& key) const override;
    engine::Value run(const engine::Inputs&, engine::StageContext& ctx) const override;
    bool usesGpu() const override { return true; }
    bool persistent() const override { return true; }
    void save(const engine::Value& v, engine::ArtifactWriter& out, engine::StageContext& ctx) const override;
    engine::Value load(const engine::ArtifactReader& in, engine::StageContext& ctx) const override;

private:
    bake::BakeSettings s_;
};

// Shared by the three stages that produce baked Environments.
class EnvironmentBakeStage : public engine::Stage {
public:
    const std::type_info& outputType() const override { return typeid(Environment); }
    bool usesGpu() const override { return true; }
    bool persistent() const override { return true; }
    void save(const engine::Value& v, engine::ArtifactWriter& out, engine::StageContext& ctx) const override;
    engine::Value load(const engine::ArtifactReader& in, engine::StageContext& ctx) const override;
    nlohmann::json summarize(const engine::Value& v) const override;

protected:
    explicit EnvironmentBakeStage(bake::BakeSettings settings, BakeOptions options = {})
        : s_(std::move(settings)), o_(options) {
        s_.intensity = 1.0f;
    }
    virtual nlohmann::json sourceInfo() const = 0;
    // The key lines of the options (none at their defaults, so a turntable's keys stay put).
    void describeOptions(engine::KeyBuilder& key) const;
    // The settings the Baker runs with (the radiance scale as its intensity).
    bake::BakeSettings bakeSettings() const;
    // Writes kBakeRecordFile into ctx.output (error estimate included when asked).
    // `plan`: more of the plan than result.plan holds (why the cube size, the host reduction).
    // `hostSource`: the lat-long as uploaded, when the caller still has it (the error estimate
    // then needs no readback of result.source, which may be gone); empty: read back.
    void recordBake(engine::StageContext& ctx, const bake::BakeResult& result, nlohmann::json source,
                    const nlohmann::json& plan = nlohmann::json::object(),
                    bake::reference::LatLong hostSource = {}) const;
    bake::BakeSettings s_;
    BakeOptions o_;
};

class LoadEnvironmentStage final : public EnvironmentBakeStage {
public:
    // path: the lat-long file; contentHash: its hash (the key uses it, not the path);
    // tint: multiplies every pixel before the bake (a DomeLight's inputs:color).
    LoadEnvironmentStage(std::filesystem::path path, std::string contentHash, bake::BakeSettings settings,
                         glm::vec3 tint = glm::vec3(1.0f), BakeOptions options = {})
        : EnvironmentBakeStage(std::move(settings), options),
          path_(std::move(path)),
          hash_(std::move(contentHash)),
          tint_(tint) {}
    std::string name() const override { return "LoadEnvironment"; }
    std::uint32_t version() const override { return 1; }
    void describe(engine::KeyBuilder& key) const override;
    engine::Value run(const engine::Inputs&, engine::StageContext& ctx) const override;

private:
    nlohmann::json sourceInfo() const override;
    std::filesystem::path path_;
    std::string hash_;
    glm::vec3 tint_;
};

class SkyLightStage final : public EnvironmentBakeStage {
public:
    SkyLightStage(bake::SkyParams sky, bake::BakeSettings settings, BakeOptions options = {})
        : EnvironmentBakeStage(std::move(settings), options), sky_(sky) {}
    std::string name() const override { return "SkyLight"; }
    std::uint32_t version() const override { return 1; }
    void describe(engine::KeyBuilder& key) const override;
    engine::Value run(const engine::Inputs&, engine::StageContext& ctx) const override;

private:
    nlohmann::json sourceInfo() const override;
    bake::SkyParams sky_;
};

class SkyTextureStage final : public engine::Stage {
public:
    SkyTextureStage(bake::SkyParams sky, std::uint32_t height) : sky_(sky), height_(height) {}
    std::string name() const override { return "SkyTexture"; }
    std::uint32_t version() const override { return 1; }
    const std::type_info& outputType() const override { return typeid(gpu::Texture); }
    void describe(engine::KeyBuilder& key) const override;
    engine::Value run(const engine::Inputs&, engine::StageContext& ctx) const override;
    bool usesGpu() const override { return true; }

private:
    bake::SkyParams sky_;
    std::uint32_t height_;
};

class IblEnvironmentStage final : public EnvironmentBakeStage {
public:
    explicit IblEnvironmentStage(bake::BakeSettings settings) : EnvironmentBakeStage(std::move(settings)) {}
    std::string name() const override { return "IblEnvironment"; }
    std::uint32_t version() const override { return 1; }
    std::vector<engine::PinSpec> inputPins() const override { return {engine::pin<gpu::Texture>("equirect")}; }
    void describe(engine::KeyBuilder& key) const override;
    engine::Value run(const engine::Inputs& in, engine::StageContext& ctx) const override;

private:
    nlohmann::json sourceInfo() const override;
};

class LightProbeStage final : public engine::Stage {
public:
    explicit LightProbeStage(float intensity) : intensity_(intensity) {}
    std::string name() const override { return "LightProbe"; }
    std::uint32_t version() const override { return 1; }
    std::vector<engine::PinSpec> inputPins() const override {
        return {engine::pin<Environment>("environment"), engine::pin<gpu::Texture>("brdf_lut")};
    }
    const std::type_info& outputType() const override { return typeid(Environment); }
    void describe(engine::KeyBuilder& key) const override { key.add("intensity", double(intensity_)); }
    engine::Value run(const engine::Inputs& in, engine::StageContext& ctx) const override;

private:
    float intensity_;
};

}  // namespace heliograph::environment
