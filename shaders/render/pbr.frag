// The forward PBR pass: each fragment shaded by shading.glsl at the pixel centre (what the
// visibility-buffer path reproduces; pipelines.h says when each runs).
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

layout(location = 0) in vec3 vWorldPos;
layout(location = 1) in vec3 vNormal;
layout(location = 2) in vec2 vUv;
layout(location = 3) in vec4 vTangent;
layout(location = 4) in vec4 vColor;

layout(location = 0) out vec4 outColor;

void main() {
    SurfacePoint s;
    s.worldPos = vWorldPos;
    s.normal = vNormal;
    s.uv = vUv;
    s.tangent = vTangent;
    s.color = vColor;
    s.frontFacing = gl_FrontFacing;
    s.vertexColorMode = draw.flags.x;
    vec4 base = baseColor(s);
    if (cutOut(base)) discard;
    outColor = shadeSurface(s, base);
}
