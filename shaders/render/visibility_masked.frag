// The visibility pass of alpha-masked draws: the cutout is tested exactly as pbr.frag tests it
// (shading.glsl's baseColor and cutOut at the fragment), then the triangle id is kept.
#version 460
#extension GL_GOOGLE_include_directive : require
#define SHADING_IMPLICIT_DERIVATIVES
#include "render_interface.h"

layout(set = 0, binding = 0) uniform Frame { FrameUniforms frame; };
layout(set = 1, binding = 0) uniform Draw { DrawUniforms draw; };
layout(set = 2, binding = 0) uniform Lights { LightUniforms lights; };
#include "material_bindings.glsl"

layout(constant_id = 0) const int kFeatures = FEATURE_ALL;
#include "shading.glsl"

layout(location = 2) in vec2 vUv;
layout(location = 4) in vec4 vColor;

layout(push_constant) uniform Run { RunPush push; };

layout(location = 0) out float outId;

void main() {
    SurfacePoint s;
    s.uv = vUv;
    s.color = vColor;
    s.vertexColorMode = draw.flags.x;
    if (cutOut(baseColor(s))) discard;
    outId = float(draw.ids.x + push.run.x + gl_PrimitiveID + 1);
}
