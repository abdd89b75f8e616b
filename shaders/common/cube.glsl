// Vulkan cube-face conventions (the same as OpenGL's; Vulkan spec "Cube Map Face Selection"):
// faces +X -X +Y -Y +Z -Z are layers 0..5; texel (s,t) in [0,1]^2, t increasing down the rows.
// With a = 2s-1, b = 2t-1 the direction through the texel is
//   +X ( 1,-b,-a)  -X (-1,-b, a)  +Y ( a, 1, b)  -Y ( a,-1,-b)  +Z ( a,-b, 1)  -Z (-a,-b,-1).
// stages/bake/cube_math.h holds the same mapping in C++ (tests compare the two).
#ifndef HELIOGRAPH_CUBE_GLSL
#define HELIOGRAPH_CUBE_GLSL

vec3 cubeDirectionUnnormalized(uint face, vec2 st) {
    float a = 2.0 * st.x - 1.0;
    float b = 2.0 * st.y - 1.0;
    switch (face) {
        case 0u: return vec3(1.0, -b, -a);
        case 1u: return vec3(-1.0, -b, a);
        case 2u: return vec3(a, 1.0, b);
        case 3u: return vec3(a, -1.0, -b);
        case 4u: return vec3(a, -b, 1.0);
        default: return vec3(-a, -b, -1.0);
    }
}

vec3 cubeDirection(uint face, vec2 st) { return normalize(cubeDirectionUnnormalized(face, st)); }

// The cone (axis, half-angle) holding the directions of texels [lo, hi) of one face of a
// faceSize cube: a compute workgroup's outputs, for skipping sources none of them can see.
void texelBlockCone(uint face, uvec2 lo, uvec2 hi, uint faceSize, out vec3 axis, out float spread) {
    axis = cubeDirection(face, (vec2(lo + hi) * 0.5) / float(faceSize));
    spread = 0.0;
    for (uint k = 0u; k < 4u; ++k) {
        vec2 corner = vec2((k & 1u) != 0u ? hi.x : lo.x, (k & 2u) != 0u ? hi.y : lo.y);
        spread = max(spread, acos(clamp(dot(axis, cubeDirection(face, corner / float(faceSize))), -1.0, 1.0)));
    }
}

// True when every direction of cone (axis, spread) is at or below the horizon of every
// direction of cone c (xyz, half-angle w): max(0, n.l) is then 0 throughout.
bool conesFacingAway(vec3 axis, float spread, vec4 c) {
    float s = spread + c.w;
    return s < 0.5 * 3.14159265358979 && dot(axis, c.xyz) <= -sin(s);
}

// Solid angle of the face region [x0,x1]x[y0,y1] in face coordinates (-1..1), exact:
// the integral of the area element over a rectangle has the closed form atan(xy/sqrt(x^2+y^2+1)).
float cubeAreaElement(float x, float y) { return atan(x * y, sqrt(x * x + y * y + 1.0)); }

// The solid angle per unit face area (face coordinates -1..1) at face position st (0..1): a
// small tap's solid angle is this times its area; the closed form's difference of atans loses
// most of its digits in float at a tap's size.
float cubeAreaDensity(vec2 st) {
    vec2 f = 2.0 * st - 1.0;
    return pow(1.0 + dot(f, f), -1.5);
}

float cubeTexelSolidAngle(uvec2 texel, uint size) {
    float inv = 2.0 / float(size);
    float x0 = float(texel.x) * inv - 1.0, x1 = x0 + inv;
    float y0 = float(texel.y) * inv - 1.0, y1 = y0 + inv;
    return cubeAreaElement(x0, y0) - cubeAreaElement(x0, y1) - cubeAreaElement(x1, y0) + cubeAreaElement(x1, y1);
}

// An orthonormal basis around n without a singular direction inside the sphere except n.z = -1
// (Duff et al. 2017, "Building an Orthonormal Basis, Revisited").
void orthonormalBasis(vec3 n, out vec3 t, out vec3 b) {
    float s = n.z >= 0.0 ? 1.0 : -1.0;
    float a = -1.0 / (s + n.z);
    float c = n.x * n.y * a;
    t = vec3(1.0 + s * n.x * n.x * a, s * c, -s * n.x);
    b = vec3(c, s + n.y * n.y * a, -n.y);
}

#endif
