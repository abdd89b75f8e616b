// What one scene's turntable does and leaves out, decided from what import learned (SceneFacts)
// and the scene's resolved environment, before any stage runs. Each piece of work is a typed
// decision with its reason; `plan` lists what is left out and why.
//
//   Bake            no environment (constant ambient)      -> no LoadEnvironment, SkyLight,
//                                                              BrdfLut or LightProbe node
//   IrradiancePass  every material of every scene lit by this environment is fully metallic
//                                                           -> the irradiance cube is baked at
//                                                              1x1 (the Baker has no switch) and
//                                                              never read
//   Subdivide       no mesh subdivides                     -> RenderScene runs no OpenSubdiv
//   Tangents        no normal map                          -> no tangents are computed
//   DecodeTextures  no material references a texture       -> the renderer decodes nothing
//   ShadowPass      no distant light and no key light      -> RenderSettings::shadows off
// and whether the key light is added (TurntableConfig::keyLight "auto": only for a scene with no
// light of its own and no environment from the command line or heliograph.json; not listed).
#pragma once

#include "pipeline/turntable/turntable_config.h"
#include "stages/import/scene_facts.h"

#include <string>
#include <vector>

namespace heliograph::turntable {

enum class Work { Bake, IrradiancePass, Subdivide, Tangents, DecodeTextures, ShadowPass };
// The name `plan` and report.json give it ("IrradiancePass", ...).
const char* workName(Work work);

struct Omission {
    Work work;
    std::string reason;
};

struct ScenePlan {
    bool bake = false;
    bool irradiance = true;
    bool subdivide = false;
    bool tangents = false;
    bool decodeTextures = false;
    bool shadowPass = false;
    bool keyLight = false;
    std::vector<Omission> leftOut;  // what is not done, and why
};

// facts: what import learned. env/envName: the resolved environment ("" name: constant ambient).
// irradianceRead: whether any scene lit by the same environment reads its irradiance.
ScenePlan planScene(const import::SceneFacts& facts, const EnvironmentSpec& env, const std::string& envName,
                    const TurntableConfig& config, bool irradianceRead);

// The environment a scene is lit by: the command line's (--env / --sky) > the scene's DomeLight
// (its texture, intensity x 2^exposure, colour and rotation; a dome without a texture is a
// constant ambient of its colour) > the directory default (heliograph.json) > constant ambient.
// InputError when the DomeLight names a file that does not exist.
EnvironmentSpec resolveEnvironment(const EnvironmentSpec& commandLine, const EnvironmentSpec& directoryDefault,
                                   const import::SceneFacts& facts, const std::filesystem::path& scenePath);

}  // namespace heliograph::turntable
