// The seed's SkyLight: a procedural lat-long sky (zenith, horizon and ground colours and a sun
// disc) written at the lat-long resolution, then fed through the same passes as a loaded HDR.
// Each pixel averages n x n subsamples so the sun disc keeps its energy at any resolution.
#version 460
#extension GL_GOOGLE_include_directive : require
#include "bake_interface.h"
#include "latlong.glsl"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;
layout(binding = 0, rgba32f) uniform writeonly image2D sky;
layout(push_constant) uniform Push { SkyPush p; };

vec3 skyRadiance(vec3 d) {
    vec3 zenith = vec3(p.zenithR, p.zenithG, p.zenithB);
    vec3 horizon = vec3(p.horizonR, p.horizonG, p.horizonB);
    vec3 ground = vec3(p.groundR, p.groundG, p.groundB);
    vec3 c;
    if (d.y >= 0.0) {
        // Sky brightens towards the horizon; sqrt keeps a visible band near it.
        c = mix(horizon, zenith, sqrt(d.y));
    } else {
        // A short blend below the horizon avoids a hard seam at y = 0.
        c = mix(horizon, ground, smoothstep(0.0, 0.08, -d.y));
    }
    vec3 sun = vec3(p.sunX, p.sunY, p.sunZ);
    if (dot(d, sun) >= p.sunCosRadius) c += vec3(p.sunR, p.sunG, p.sunB);
    return c;
}

void main() {
    uvec2 id = gl_GlobalInvocationID.xy;
    if (id.x >= p.width || id.y >= p.height) return;
    uint n = p.subsamples;
    vec3 sum = vec3(0.0);
    for (uint j = 0u; j < n; ++j)
        for (uint i = 0u; i < n; ++i) {
            vec2 uv = (vec2(id) + (vec2(i, j) + 0.5) / float(n)) / vec2(p.width, p.height);
            sum += skyRadiance(latLongToDirection(uv));
        }
    imageStore(sky, ivec2(id), vec4(sum / float(n * n), 1.0));
}
