#include "pipeline/turntable/scene_plan.h"

#include "pipeline/core/error.h"

#include <cmath>

namespace heliograph::turntable {
namespace fs = std::filesystem;

const char* workName(Work w) {
    switch (w) {
        case Work::Bake: return "Bake";
        case Work::IrradiancePass: return "IrradiancePass";
        case Work::Subdivide: return "Subdivide";
        case Work::Tangents: return "Tangents";
        case Work::DecodeTextures: return "DecodeTextures";
        case Work::ShadowPass: return "ShadowPass";
    }
    return "?";
}

ScenePlan planScene(const import::SceneFacts& facts, const EnvironmentSpec& env, const std::string& envName,
                    const TurntableConfig& c, bool irradianceRead) {
    ScenePlan p;
    const auto leave = [&](Work w, std::string reason) { p.leftOut.push_back({w, std::move(reason)}); };
    p.bake = env.kind != EnvironmentSpec::Kind::None;
    if (!p.bake)
        leave(Work::Bake,
              "constant ambient (" + env.origin + "): no LoadEnvironment, SkyLight, BrdfLut or LightProbe");
    p.irradiance = !p.bake || irradianceRead;
    if (!p.irradiance)
        leave(Work::IrradiancePass, "every material is fully metallic (in every scene lit by " + envName +
                                        "): the irradiance cube is reduced to 1x1 and never read");
    // Refinement runs inside RenderScene (at TurntableConfig::level), so its shadow casters can
    // come from coarser levels of the same cage; only its absence is a decision to report.
    p.subdivide = !facts.subdivide.empty();
    if (!p.subdivide)
        leave(Work::Subdivide, "no mesh subdivides (every mesh has scheme none): OpenSubdiv is not run");
    p.tangents = facts.needs.normalMaps;
    if (!p.tangents) leave(Work::Tangents, "no material has a normal map: no tangents are computed");
    p.decodeTextures = facts.needs.textures;
    if (!p.decodeTextures) leave(Work::DecodeTextures, "no material references a texture: nothing is decoded");

    // Like usdrecord's camera light: only a scene with no light of its own (no UsdLux light, a
    // DomeLight included; no glTF punctual light) and no environment from the command line or
    // heliograph.json gets the key light.
    const bool sceneLights = facts.needs.directLights;
    p.keyLight = c.keyLight == "on" || (c.keyLight == "auto" && !p.bake && !sceneLights && !facts.dome);
    p.shadowPass = c.shadows && (facts.needs.shadowPass || p.keyLight);
    if (!p.shadowPass)
        leave(Work::ShadowPass, !c.shadows  ? "shadows are off"
                                : sceneLights ? "no distant light to cast a shadow map"
                                              : "no direct light (the scene has none and the key light is off: it is "
                                                "lit by " + envName + ")");
    return p;
}

namespace {
// An environment named on the command line or in heliograph.json is +Y up (the lat-long
// convention); on a Z-up stage it turns so that its up is the stage's.
EnvironmentSpec upright(EnvironmentSpec e, scene::UpAxis up) {
    if (up == scene::UpAxis::Z) e.rotation = {1, 0, 0, 0, 0, -1, 0, 1, 0};
    return e;
}
}  // namespace

EnvironmentSpec resolveEnvironment(const EnvironmentSpec& commandLine, const EnvironmentSpec& directoryDefault,
                                   const import::SceneFacts& facts, const fs::path& /*scenePath*/) {
    if (commandLine.kind != EnvironmentSpec::Kind::None) return upright(commandLine, facts.upAxis);
    if (facts.dome) {
        const import::DomeFacts& dome = *facts.dome;
        EnvironmentSpec e;
        const float scale = dome.intensity * std::exp2(dome.exposure);
        // A dome of one colour is a constant ambient of that colour; so is one whose texture is
        // missing (the importer warns about the file, the scene renders: an asset's missing
        // texture is a warning, as inspect says it, not a failed scene).
        std::error_code ec;
        if (dome.file.empty() || !fs::is_regular_file(dome.file, ec)) {
            e.color = dome.color * scale;
            e.uniformDome = true;
            e.origin = dome.file.empty() ? "DomeLight <" + dome.name + "> without a texture"
                                         : "DomeLight <" + dome.name + ">, its texture " + dome.file + " missing";
            return e;
        }
        e.kind = EnvironmentSpec::Kind::File;
        e.file = fs::path(dome.file);
        e.intensity = scale;
        e.color = dome.color;
        e.rotation = dome.rotation;
        e.origin = "DomeLight <" + dome.name + ">";
        return e;
    }
    if (directoryDefault.kind != EnvironmentSpec::Kind::None) return upright(directoryDefault, facts.upAxis);
    EnvironmentSpec none;
    none.origin = "no DomeLight, no --env, no default in heliograph.json";
    return none;
}

}  // namespace heliograph::turntable
