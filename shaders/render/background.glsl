// The environment behind the object (usdrecord's --enableDomeLightVisibility): env_cube sampled
// along the view ray through a point of normalised device coordinates, in the environment's own
// frame, scaled like the lighting. The includer declares frame and envCube.
#ifndef HELIOGRAPH_BACKGROUND_GLSL
#define HELIOGRAPH_BACKGROUND_GLSL

vec3 environmentBehind(vec2 ndc) {
    vec4 nearP = frame.invViewProj * vec4(ndc, 0.0, 1.0);
    vec4 farP = frame.invViewProj * vec4(ndc, 1.0, 1.0);
    vec3 dir = normalize(farP.xyz / farP.w - nearP.xyz / nearP.w);
    vec3 e = mat3(frame.envFromWorld) * dir;
    return min(textureLod(envCube, e, 0.0).rgb * frame.envScale.rgb, vec3(65504.0));
}

#endif
