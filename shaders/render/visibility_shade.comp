// The visibility buffer's shading pass over a multisampled visibility image (visibility_shade.glsl).
#version 460
#define VIS_MULTISAMPLE
#extension GL_GOOGLE_include_directive : require
#include "visibility_shade.glsl"
