// The visibility buffer's shading pass over a single-sample visibility image (visibility_shade.glsl).
#version 460
#extension GL_GOOGLE_include_directive : require
#include "visibility_shade.glsl"
