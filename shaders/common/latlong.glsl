// Lat-long (equirectangular) mapping of USD's DomeLight, which follows OpenEXR's convention:
// image centre = +Z, u = 0.25 -> +X, u = 0.75 -> -X, seam at -Z, top row (v = 0) = +Y.
//   u = (atan2(z, x) + pi/2) / 2pi,  v = acos(y) / pi
// stages/bake/cube_math.h holds the same mapping in C++.
#ifndef HELIOGRAPH_LATLONG_GLSL
#define HELIOGRAPH_LATLONG_GLSL
#include "constants.glsl"

vec2 directionToLatLong(vec3 d) {
    float u = (atan(d.z, d.x) + 0.5 * PI) / TWO_PI;
    float v = acos(clamp(d.y, -1.0, 1.0)) / PI;
    return vec2(fract(u), v);
}

// The lat-long coordinates of d in a source rotated about +Y by the angle of (cosA, sinA): the
// lookup every bake pass that reads the source makes (lookup = R(-angle) d).
vec2 rotatedLatLong(vec3 d, float cosA, float sinA) {
    return directionToLatLong(vec3(cosA * d.x - sinA * d.z, d.y, sinA * d.x + cosA * d.z));
}

vec3 latLongToDirection(vec2 uv) {
    float phi = TWO_PI * uv.x - 0.5 * PI;
    float theta = PI * uv.y;
    float st = sin(theta);
    return vec3(st * cos(phi), cos(theta), st * sin(phi));
}

#endif
