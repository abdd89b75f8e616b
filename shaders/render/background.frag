// The environment behind the object (usdrecord's --enableDomeLightVisibility): env_cube sampled
// along each pixel's view direction, in the environment's own frame, scaled like the lighting.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "render_interface.h"

layout(set = 0, binding = 0) uniform Frame { FrameUniforms frame; };
layout(set = 3, binding = BINDING_ENV_CUBE) uniform samplerCube envCube;

layout(location = 0) in vec2 vNdc;
layout(location = 0) out vec4 outColor;

void main() {
    vec4 nearP = frame.invViewProj * vec4(vNdc, 0.0, 1.0);
    vec4 farP = frame.invViewProj * vec4(vNdc, 1.0, 1.0);
    vec3 dir = normalize(farP.xyz / farP.w - nearP.xyz / nearP.w);
    vec3 e = mat3(frame.envFromWorld) * dir;
    vec3 c = textureLod(envCube, e, 0.0).rgb * frame.envScale.rgb;
    outColor = vec4(min(c, vec3(65504.0)), 1.0);
}
