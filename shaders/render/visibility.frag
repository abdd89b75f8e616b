// The visibility pass: each sample keeps which triangle covers it (id + 1; 0 is the background),
// as an exact integer in a float (integer colour attachments have no MSAA on lavapipe).
#version 460
#extension GL_GOOGLE_include_directive : require
#include "render_interface.h"

layout(set = 1, binding = 0) uniform Draw { DrawUniforms draw; };

layout(push_constant) uniform Run { RunPush push; };

layout(location = 0) out float outId;

void main() { outId = float(draw.ids.x + push.run.x + gl_PrimitiveID + 1); }
