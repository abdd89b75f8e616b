// The field list of bake::BakeSettings (pipeline/core/fields.h), each field tagged with the key
// it belongs to: an environment's products depend on the Environment fields, the BRDF LUT on
// the Lut fields alone (so every environment shares one LUT), and on neither `intensity` (the
// LightProbe's, or the bake stage's explicit radiance scale) nor `preset` (a name for the
// values it sets). A test fails when bake_settings.h gains a member this list does not name.
#pragma once

#include "pipeline/core/fields.h"
#include "stages/bake/bake_settings.h"

namespace heliograph::bake {

enum class SettingKey { Environment, Lut, None };

template <typename V>
void fields(V& v, BakeSettings& s) {
    using K = SettingKey;
    v("cube_size", s.cubeSize, K::Environment);
    v("irradiance_size", s.irradianceSize, K::Environment);
    v("irradiance_samples", s.irradianceSamples, K::Environment);
    v("prefilter_samples", s.prefilterSamples, K::Environment);
    v("mips", s.mips, K::Environment);
    v("lut_size", s.lutSize, K::Lut);
    v("lut_samples", s.lutSamples, K::Lut);
    v("lut_method", s.lutMethod, K::Lut);
    v("irradiance_method", s.irradianceMethod, K::Environment);
    v("irradiance_source_size", s.irradianceSourceSize, K::Environment);
    v("prefilter_method", s.prefilterMethod, K::Environment);
    v("max_exact_source_size", s.maxExactSourceSize, K::Environment);
    v("max_exact_output_size", s.maxExactOutputSize, K::Environment);
    v("max_light_texels", s.maxLightTexels, K::Environment);
    v("light_source_size", s.lightSourceSize, K::Environment);
    v("light_threshold", s.lightThreshold, K::Environment);
    v("filtered_importance_sampling", s.filteredImportanceSampling, K::Environment);
    v("rotate_per_texel", s.rotatePerTexel, K::Environment);
    v("lobe_texels", s.lobeTexels, K::Environment);
    v("equirect_subsamples", s.equirectSubsamples, K::Environment);
    v("intensity", s.intensity, K::None);
    v("rotate_degrees", s.rotateDegrees, K::Environment);
    v("preset", s.preset, K::None);
}

}  // namespace heliograph::bake
