// The field lists of the renderer's settings and needs (pipeline/core/fields.h), kept beside
// the RenderScene adapter: RenderScene's key and render.json's "settings" are written from the
// RenderSettings list, the scene facts' "needs" from the RenderPlan list. A test fails when
// turntable.h gains a member these lists do not name.
#pragma once

#include "pipeline/core/fields.h"
#include "stages/render/turntable.h"

namespace heliograph::render {

template <typename V>
void fields(V& v, RenderSettings& s) {
    v("width", s.width);
    v("height", s.height);
    v("frames", s.frames);
    v("camera", s.camera);
    v("spin", s.spin);
    v("background", s.background);
    v("background_color", s.backgroundColor);
    v("tonemap", s.tonemap);
    v("exposure", s.exposure);
    v("msaa", s.msaa);
    v("complexity", s.complexity);
    v("key_light", s.keyLight);
    v("shadows", s.shadows);
    v("ambient", s.ambient);
    v("key_light_intensity", s.keyLightIntensity);
    v("environment_rotation", s.environmentRotation);
    v("environment_tint", s.environmentTint);
    v("shadow_map_size", s.shadowMapSize);
    v("energy_compensation", s.energyCompensation);
    v("coarse_shadow_casters", s.coarseShadowCasters);
    v("visibility_buffer", s.visibilityBuffer);
}

template <typename V>
void fields(V& v, RenderPlan& p) {
    v("textures", p.textures);
    v("normal_maps", p.normalMaps);
    v("direct_lights", p.directLights);
    v("shadow_pass", p.shadowPass);
    v("irradiance", p.irradiance);
    v("prefiltered", p.prefiltered);
    v("environment_background", p.environmentBackground);
    v("blending", p.blending);
    v("meshes", p.meshes);
    v("draws", p.draws);
}

}  // namespace heliograph::render
