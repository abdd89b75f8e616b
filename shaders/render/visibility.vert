// The visibility pass of opaque draws: positions only (pbr.vert's gl_Position, nothing else).
#version 460
#extension GL_GOOGLE_include_directive : require
#include "render_interface.h"

layout(set = 0, binding = 0) uniform Frame { FrameUniforms frame; };
layout(set = 1, binding = 0) uniform Draw { DrawUniforms draw; };

layout(location = 0) in vec3 inPosition;

void main() { gl_Position = frame.viewProj * (draw.model * vec4(inPosition, 1.0)); }
