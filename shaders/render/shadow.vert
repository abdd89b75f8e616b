// Depth-only pass of the key directional light's shadow map: positions alone.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "render_interface.h"

layout(push_constant) uniform Push { ShadowPush push; };
layout(location = 0) in vec3 inPosition;

void main() { gl_Position = push.lightModelViewProj * vec4(inPosition, 1.0); }
