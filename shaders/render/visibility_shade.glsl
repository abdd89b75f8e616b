// The visibility buffer's shading pass (the body of visibility_shade.comp and its single-sample
// twin). The visibility pass kept, for every sample, which triangle covers it; here each pixel
// shades each distinct triangle among its samples once, at the pixel centre, with shading.glsl,
// and weights it by the samples it covers: what the forward pass computes (a fragment at the
// pixel centre per covering triangle, then the average of the samples), without lavapipe
// shading whole 4x4 blocks for triangles of a pixel or two.
//
// One dispatch per material (pass.x = its index, -1 for none), so only that material's set 3
// is bound: the first covers the whole target and writes every pixel (the background's share
// and its material's, flags.x = 1); each of the others covers the screen rectangle of its
// material's draws and adds that material's share.
//
// The includer defines VIS_MULTISAMPLE (or not) and then includes this file.
#include "render_interface.h"

layout(local_size_x = 8, local_size_y = 8) in;

layout(set = 0, binding = 0) uniform Frame { FrameUniforms frame; };
layout(set = 2, binding = 0) uniform Lights { LightUniforms lights; };
#include "material_bindings.glsl"

// The attributes the material being shaded reads (FEATURE_* bits): lavapipe runs both sides of
// a divergent branch, so texture reads a material lacks must be compiled out, not skipped.
layout(constant_id = 0) const int kFeatures = FEATURE_ALL;
#include "background.glsl"
#include "shading.glsl"

#ifdef VIS_MULTISAMPLE
layout(set = 1, binding = VIS_BINDING_IDS) uniform sampler2DMS visibilityIds;
#else
layout(set = 1, binding = VIS_BINDING_IDS) uniform sampler2D visibilityIds;
#endif
layout(set = 1, binding = VIS_BINDING_DRAWS, std430) readonly buffer Draws { vec4 drawWords[]; };
layout(set = 1, binding = VIS_BINDING_INDICES, std430) readonly buffer Indices { uint indices[]; };
layout(set = 1, binding = VIS_BINDING_POSITIONS, std430) readonly buffer Positions { float positions[]; };
layout(set = 1, binding = VIS_BINDING_ATTRIBUTES, std430) readonly buffer Attributes { float attributes[]; };
layout(set = 1, binding = VIS_BINDING_OUTPUT, rgba32f) uniform image2D resolved;

layout(push_constant) uniform Push { VisShadePush push; };

// DrawUniforms of draw d, read from the dynamic-offset UBO's memory (drawStride apart).
vec4 drawWord(int d, int k) { return drawWords[d * push.pass.w + k]; }
mat4 drawModel(int d) { return mat4(drawWord(d, 0), drawWord(d, 1), drawWord(d, 2), drawWord(d, 3)); }
mat3 drawNormalMatrix(int d) { return mat3(drawWord(d, 4).xyz, drawWord(d, 5).xyz, drawWord(d, 6).xyz); }
vec4 drawFlags(int d) { return drawWord(d, 8); }
ivec4 drawIds(int d) { return floatBitsToInt(drawWord(d, 9)); }

// The draw whose triangle ids hold `id` (draws are numbered in ascending first id).
int findDraw(int id) {
    int lo = 0, hi = push.pass.y - 1;
    while (lo < hi) {
        int mid = (lo + hi + 1) / 2;
        if (drawIds(mid).x <= id) lo = mid;
        else hi = mid - 1;
    }
    return lo;
}

vec3 fetchVec3(int v) { return vec3(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]); }

// World-space barycentrics of the point of the triangle (clip-space corners c0, c1, c2) that
// projects to `ndc`: the weights lambda with sum 1 for which sum(lambda_i c_i) lands on ndc are
// orthogonal to (c.x - ndc.x c.w) and (c.y - ndc.y c.w), so their cross product (perspective
// correct, and valid for corners behind the eye, which the rasteriser clipped).
vec3 barycentrics(vec4 c0, vec4 c1, vec4 c2, vec2 ndc) {
    vec3 a = vec3(c0.x - ndc.x * c0.w, c1.x - ndc.x * c1.w, c2.x - ndc.x * c2.w);
    vec3 b = vec3(c0.y - ndc.y * c0.w, c1.y - ndc.y * c1.w, c2.y - ndc.y * c2.w);
    vec3 l = cross(a, b);
    return l / (l.x + l.y + l.z);
}

// Draw d's triangle with mesh-relative vertex indices `corners`, shaded at pixel `pixel`'s
// centre as pbr.vert + pbr.frag would shade it.
vec4 shadeTriangle(int d, ivec3 corners, ivec2 pixel) {
    ivec4 ids = drawIds(d);
    int v[3];
    for (int k = 0; k < 3; ++k) v[k] = ids.z + corners[k];
    mat4 model = drawModel(d);
    vec3 w[3];
    vec4 c[3];
    for (int k = 0; k < 3; ++k) {
        w[k] = (model * vec4(fetchVec3(v[k]), 1.0)).xyz;
        c[k] = frame.viewProj * vec4(w[k], 1.0);
    }
    // Row 0 is the top (the forward pass's flipped viewport): ndc.y = 1 at y = 0.
    vec2 size = vec2(imageSize(resolved));
    vec2 ndc = vec2((float(pixel.x) + 0.5) / size.x * 2.0 - 1.0, 1.0 - (float(pixel.y) + 0.5) / size.y * 2.0);
    vec3 l = barycentrics(c[0], c[1], c[2], ndc);
    vec3 lx = barycentrics(c[0], c[1], c[2], ndc + vec2(2.0 / size.x, 0.0));
    vec3 ly = barycentrics(c[0], c[1], c[2], ndc - vec2(0.0, 2.0 / size.y));

    // Counter-clockwise in NDC (y up) is front, clockwise for mirroring transforms: the sign of
    // the homogeneous determinant is the screen winding's, corners behind the eye included.
    float winding = dot(cross(c[0].xyw, c[1].xyw), c[2].xyw);
    vec4 flags = drawFlags(d);

    SurfacePoint s;
    s.worldPos = l.x * w[0] + l.y * w[1] + l.z * w[2];
    vec3 n = vec3(0.0), tangent = vec3(0.0);
    vec2 uv = vec2(0.0), uvx = vec2(0.0), uvy = vec2(0.0);
    vec4 color = vec4(0.0);
    float handedness = 0.0;
    for (int k = 0; k < 3; ++k) {
        int a = 13 * v[k];
        n += l[k] * vec3(attributes[a], attributes[a + 1], attributes[a + 2]);
        vec2 uvk = vec2(attributes[a + 3], attributes[a + 4]);
        uv += l[k] * uvk;
        uvx += lx[k] * uvk;
        uvy += ly[k] * uvk;
        tangent += l[k] * vec3(attributes[a + 5], attributes[a + 6], attributes[a + 7]);
        handedness += l[k] * attributes[a + 8];
        color += l[k] * vec4(attributes[a + 9], attributes[a + 10], attributes[a + 11], attributes[a + 12]);
    }
    s.normal = drawNormalMatrix(d) * n;
    s.uv = uv;
    s.uvDx = uvx - uv;
    s.uvDy = uvy - uv;
    s.tangent = vec4(mat3(model) * tangent, handedness);
    s.color = color;
    s.frontFacing = (winding > 0.0) != (flags.z > 0.5);
    s.vertexColorMode = flags.x;
    return shadeSurface(s, baseColor(s));
}

void main() {
    if (any(greaterThanEqual(gl_GlobalInvocationID.xy, uvec2(push.rect.zw)))) return;
    ivec2 pixel = push.rect.xy + ivec2(gl_GlobalInvocationID.xy);
    const int n = push.pass.z;
    float ids[VIS_MAX_SAMPLES];
    for (int s = 0; s < n; ++s) {
#ifdef VIS_MULTISAMPLE
        ids[s] = texelFetch(visibilityIds, pixel, s).r;
#else
        ids[s] = texelFetch(visibilityIds, pixel, 0).r;
#endif
    }

    // The first dispatch also writes the background's share (and so every pixel); the others
    // add to what is there.
    vec4 sum = vec4(0.0);
    if (push.flags.x != 0) {
        int background = 0;
        for (int s = 0; s < n; ++s) background += ids[s] == 0.0 ? 1 : 0;
        int mode = int(frame.ibl.w);
        if (background > 0 && mode != BACKGROUND_TRANSPARENT) {
            vec2 size = vec2(imageSize(resolved));
            vec2 ndc = vec2((float(pixel.x) + 0.5) / size.x * 2.0 - 1.0, 1.0 - (float(pixel.y) + 0.5) / size.y * 2.0);
            vec4 c = mode == BACKGROUND_ENVIRONMENT ? vec4(environmentBehind(ndc), 1.0) : frame.backgroundColor;
            sum = c * float(background);
        }
    }

    // The pixel's distinct triangles of this material and the samples each covers.
    int tri[VIS_MAX_SAMPLES], draw[VIS_MAX_SAMPLES], count[VIS_MAX_SAMPLES];
    int m = 0;
    for (int s = 0; s < n; ++s) {
        if (ids[s] == 0.0) continue;
        int id = int(ids[s]) - 1;
        int k = 0;
        while (k < m && tri[k] != id) ++k;
        if (k == m) {
            tri[m] = id;
            count[m] = 0;
            ++m;
        }
        ++count[k];
    }
    // Triangles of one draw that share a vertex interpolate continuous attributes, so their
    // samples are shaded once, from the one covering most of them; triangles meeting at a
    // crease or seam (split vertices) or at a fold (far apart in the mesh) share none and are
    // shaded apart, as the forward pass shades every triangle apart.
    ivec3 corners[VIS_MAX_SAMPLES];
    int group[VIS_MAX_SAMPLES];
    for (int k = 0; k < m; ++k) {
        draw[k] = findDraw(tri[k]);
        ivec4 di = drawIds(draw[k]);
        int first = di.y + 3 * (tri[k] - di.x);
        corners[k] = ivec3(indices[first], indices[first + 1], indices[first + 2]);
        group[k] = k;
        for (int j = 0; j < k; ++j) {
            if (group[j] != j || draw[j] != draw[k]) continue;
            bvec3 sharedCorner = bvec3(any(equal(corners[k], corners[j].xxx)), any(equal(corners[k], corners[j].yyy)),
                                 any(equal(corners[k], corners[j].zzz)));
            if (any(sharedCorner)) {
                group[k] = j;
                break;
            }
        }
    }
    bool shaded = false;
    for (int k = 0; k < m; ++k) {
        if (group[k] != k || drawIds(draw[k]).w != push.pass.x) continue;
        int weight = 0, best = k;
        for (int j = k; j < m; ++j) {
            if (group[j] != k) continue;
            weight += count[j];
            if (count[j] > count[best]) best = j;
        }
        sum += shadeTriangle(draw[k], corners[best], pixel) * float(weight);
        shaded = true;
    }
    if (push.flags.x != 0) imageStore(resolved, pixel, sum / float(n));
    else if (shaded) imageStore(resolved, pixel, imageLoad(resolved, pixel) + sum / float(n));
}
