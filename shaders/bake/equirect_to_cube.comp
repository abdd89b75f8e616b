// Pass 1 (the seed's "Environment cubemap"): resample a lat-long image into cube face texels.
// Each cube texel averages n x n bilinear samples spread over its footprint, so a cube coarser
// than the source does not alias (the seed's single-sample version does).
#version 460
#extension GL_GOOGLE_include_directive : require
#include "bake_interface.h"
#include "cube.glsl"
#include "latlong.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(binding = 0) uniform sampler2D equirect;
layout(binding = 1, rgba32f) uniform writeonly image2DArray cube;
layout(push_constant) uniform Push { EquirectToCubePush p; };

void main() {
    uvec3 id = gl_GlobalInvocationID;
    if (id.x >= p.faceSize || id.y >= p.faceSize) return;
    uint n = p.subsamples;
    vec3 sum = vec3(0.0);
    for (uint j = 0u; j < n; ++j) {
        for (uint i = 0u; i < n; ++i) {
            vec2 st = (vec2(id.xy) + (vec2(i, j) + 0.5) / float(n)) / float(p.faceSize);
            vec3 d = cubeDirection(id.z, st);
            sum += textureLod(equirect, rotatedLatLong(d, p.rotationCos, p.rotationSin), 0.0).rgb;
        }
    }
    imageStore(cube, ivec3(id), vec4(sum * (p.intensity / float(n * n)), 1.0));
}
