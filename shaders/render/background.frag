// The forward path's background: the environment behind the object (background.glsl).
#version 460
#extension GL_GOOGLE_include_directive : require
#include "render_interface.h"

layout(set = 0, binding = 0) uniform Frame { FrameUniforms frame; };
layout(set = 3, binding = BINDING_ENV_CUBE) uniform samplerCube envCube;
#include "background.glsl"

layout(location = 0) in vec2 vNdc;
layout(location = 0) out vec4 outColor;

void main() { outColor = vec4(environmentBehind(vNdc), 1.0); }
