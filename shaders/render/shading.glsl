// The renderer's surface shading, shared by the forward PBR pass (pbr.frag) and the visibility
// buffer's shading pass (visibility_shade.comp), so the two paths cannot drift: metallic-roughness
// PBR with direct lights (GGX D, the height-correlated Smith visibility of brdf.glsl that the BRDF
// LUT was baked with, Schlick Fresnel) plus either image-based lighting (the seed's split sum, by
// default with multiple-scattering energy compensation; exactly as the seed writes it with
// --shading seed) or, with no environment bound, the old constant ambient. The shadow factor
// multiplies direct lighting only: IBL is the replacement for shadowed ambient and is never itself
// shadowed (the seed's regression).
//
// The includer declares frame, lights, material, the set-3 samplers and kFeatures. A fragment
// shader defines SHADING_IMPLICIT_DERIVATIVES (texture() with the hardware's derivatives); a
// compute shader passes the uv footprint in SurfacePoint and samples with textureGrad.
#ifndef HELIOGRAPH_SHADING_GLSL
#define HELIOGRAPH_SHADING_GLSL

#include "brdf.glsl"
#include "constants.glsl"
#include "material.glsl"

// One point of a surface as the rasteriser (or the visibility buffer) interpolates it.
struct SurfacePoint {
    vec3 worldPos;
    vec3 normal;  // interpolated vertex normal, world space, not yet normalised or flipped
    vec2 uv;
    vec2 uvDx, uvDy;  // uv change per pixel along x and y (textureGrad's footprint)
    vec4 tangent;     // world-space tangent, w: handedness
    vec4 color;       // vertex colour
    bool frontFacing;
    float vertexColorMode;  // DrawUniforms::flags.x: 1 multiplies, 2 replaces the base colour
};

bool hasTexture(int slot) {
    if ((kFeatures & FEATURE_UV) == 0 || (slot == TEX_NORMAL && (kFeatures & FEATURE_TANGENT) == 0)) return false;
    return (material.textures.x & (1 << slot)) != 0;
}

vec4 sampleMaterial(sampler2D tex, int slot, SurfacePoint s) {
#ifdef SHADING_IMPLICIT_DERIVATIVES
    return sampleMaterialAt(tex, slot, s.uv);
#else
    return sampleMaterialGrad(tex, slot, s.uv, s.uvDx, s.uvDy);
#endif
}

float channel(vec4 v, int c) { return c == 0 ? v.r : c == 1 ? v.g : c == 2 ? v.b : v.a; }

// pow() of a negative base is undefined (NaN on lavapipe): a cosine of unit vectors can round
// to just above 1, so the base is clamped (bit-identical wherever it was already valid).
float schlickWeight(float cosTheta) { return pow(clamp(1.0 - cosTheta, 0.0, 1.0), 5.0); }

vec3 fresnelSchlick(float cosTheta, vec3 f0) { return f0 + (1.0 - f0) * schlickWeight(cosTheta); }

// The seed's "F" in its IBL code: Schlick at NdotV with the roughness-aware grazing limit
// max(1 - roughness, F0) (the split-sum shader the seed's code reproduces).
vec3 fresnelSchlickRoughness(float cosTheta, vec3 f0, float roughness) {
    return f0 + (max(vec3(1.0 - roughness), f0) - f0) * schlickWeight(cosTheta);
}

// 3x3 PCF over the comparison sampler (each tap is itself a 2x2 bilinear comparison).
float shadowFactor(vec3 worldPos, vec3 geomNormal) {
    vec3 p = worldPos + geomNormal * frame.shadow.z;
    vec4 clip = frame.shadowViewProj * vec4(p, 1.0);
    vec3 ndc = clip.xyz / clip.w;
    vec2 uv = ndc.xy * 0.5 + 0.5;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0))) || ndc.z > 1.0) return 1.0;
    float depth = ndc.z - frame.shadow.y;
    float sum = 0.0;
    float r = frame.shadow.w;
    for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x)
            sum += texture(shadowMap, vec3(uv + vec2(x, y) * r * frame.shadow.x, depth));
    return sum / 9.0;
}

// Lagarde & de Rousiers 2014 ("Moving Frostbite to PBR", listing 10): the irradiance of a
// uniform sphere or disc of angular radius sigma whose centre is at angle theta from the normal,
// including caps that straddle the horizon, divided by pi sin^2(sigma): cos(theta) when the cap
// is fully above the horizon, so a small light reads exactly as a point light.
float capCosine(float cosTheta, float sinSigmaSq) {
    cosTheta = clamp(cosTheta, -0.9999, 0.9999);
    float c2 = cosTheta * cosTheta;
    if (c2 > sinSigmaSq) return max(cosTheta, 0.0);
    float sinTheta = sqrt(1.0 - c2);
    float x = sqrt(1.0 / sinSigmaSq - 1.0);
    float y = -x * cosTheta / sinTheta;
    float sinThetaSqrtY = sinTheta * sqrt(1.0 - y * y);
    float e = (cosTheta * acos(y) - x * sinThetaSqrtY) * sinSigmaSq + atan(sinThetaSqrtY / x);
    return max(e, 0.0) / (PI * sinSigmaSq);
}

struct AreaLobe {
    vec3 direction;       // the representative point's direction (specular)
    float diffuseCosine;  // capCosine: the diffuse term's cos(theta) replacement
    float normalization;  // (alpha / alpha')^2, alpha' = alpha + (angular radius) / 2
};

// Karis 2013 ("Real Shading in Unreal Engine 4", eqs. 10-14): the point of the light closest
// to the reflected ray stands in for the whole light in the specular lobe, and the lobe's
// normalisation is widened by the light's angular size. params.w is the sphere's radius
// (SphereLight) or sin of the disc's angular radius (DistantLight).
AreaLobe areaLobe(bool distant, LightData light, vec3 worldPos, vec3 L, vec3 N, vec3 V, float alpha) {
    AreaLobe a;
    vec3 R = reflect(-V, N);
    float sinSigma;
    if (distant) {
        sinSigma = light.params.w;
        float cosSigma = sqrt(max(1.0 - sinSigma * sinSigma, 0.0));
        float DoR = dot(L, R);
        vec3 across = R - L * DoR;
        a.direction = DoR >= cosSigma || dot(across, across) < 1e-12
                          ? R
                          : normalize(L * cosSigma + normalize(across) * sinSigma);
    } else {
        vec3 toLight = light.position.xyz - worldPos;
        float dist = max(length(toLight), 1e-6);
        sinSigma = min(light.params.w / dist, 0.9999);
        vec3 centreToRay = dot(toLight, R) * R - toLight;
        float c = length(centreToRay);
        vec3 closest = toLight + centreToRay * (c > 1e-9 ? clamp(light.params.w / c, 0.0, 1.0) : 0.0);
        a.direction = normalize(closest);
    }
    a.diffuseCosine = capCosine(dot(N, L), sinSigma * sinSigma);
    float alphaPrime = clamp(alpha + 0.5 * sinSigma, 0.0, 1.0);
    a.normalization = (alpha / alphaPrime) * (alpha / alphaPrime);
    return a;
}

// The base colour and coverage: factor, vertex colour, texture.
vec4 baseColor(SurfacePoint s) {
    vec4 base = material.baseColorFactor;
    if ((kFeatures & FEATURE_COLOR) != 0) {
        if (s.vertexColorMode > 1.5) base = s.color;  // displayColor as the fallback surface
        else if (s.vertexColorMode > 0.5) base *= s.color;
    }
    if (hasTexture(TEX_BASE_COLOR)) base *= sampleMaterial(baseColorTex, TEX_BASE_COLOR, s);
    return base;
}

// Alpha-mask materials cut the surface out below the cutoff (the caller discards the sample).
bool cutOut(vec4 base) { return int(material.alpha.y) == 1 && base.a < material.alpha.x; }

// Outgoing radiance (linear, clamped to half-float range) and coverage alpha of a surface point
// whose base colour is `base` (baseColor(s)); alpha is 1 unless the material blends.
vec4 shadeSurface(SurfacePoint s, vec4 base) {
    int alphaMode = int(material.alpha.y);
    float alpha = alphaMode == 2 ? base.a : 1.0;

    float metallic = material.params.x;
    float roughness = material.params.y;
    if (hasTexture(TEX_METALLIC)) metallic *= channel(sampleMaterial(metallicTex, TEX_METALLIC, s), material.textures.y);
    if (hasTexture(TEX_ROUGHNESS))
        roughness *= channel(sampleMaterial(roughnessTex, TEX_ROUGHNESS, s), material.textures.z);
    metallic = clamp(metallic, 0.0, 1.0);
    roughness = clamp(roughness, 0.0, 1.0);

    vec3 geomN = normalize(s.normal);
    if (!s.frontFacing) geomN = -geomN;  // only double-sided surfaces show back faces
    vec3 N = geomN;
    if (hasTexture(TEX_NORMAL) && dot(s.tangent.xyz, s.tangent.xyz) > 1e-12) {
        vec3 t = s.tangent.xyz - geomN * dot(geomN, s.tangent.xyz);
        if (dot(t, t) > 1e-12) {
            t = normalize(t);
            vec3 b = cross(geomN, t) * (s.tangent.w < 0.0 ? -1.0 : 1.0);
            vec3 tn = sampleMaterial(normalTex, TEX_NORMAL, s).xyz;
            if (material.normalEncoding.x != 0) tn = tn * 2.0 - 1.0;
            tn.xy *= material.params.z;
            N = normalize(t * tn.x + b * tn.y + geomN * tn.z);
        }
    }

    vec3 V = normalize(frame.cameraPos.xyz - s.worldPos);
    // Clamped (Neubelt & Pettineo): no dark rim and no division by zero at grazing angles.
    float NdotV = max(dot(N, V), 1e-4);
    vec3 albedo = base.rgb;
    vec3 f0 = mix(material.dielectricF0.rgb, albedo, metallic);

    // The split-sum LUT at this pixel: A (scale of F0) and B (bias), so the single-scattering
    // directional albedo of a white (F = 1) GGX surface is Ess = A + B.
    bool ibl = frame.ibl.x > 0.5;
    bool multiscatter = ibl && frame.shading.x > 0.5;
    vec2 envBrdf = ibl ? textureLod(brdfLut, vec2(NdotV, roughness), 0.0).rg : vec2(1.0, 0.0);
    float Ess = envBrdf.x + envBrdf.y;
    // Filament's energy compensation of the direct specular lobe: the single-scattering GGX
    // lobe loses 1 - Ess of a white surface's energy; the lost part is returned, tinted by F0.
    vec3 directCompensation = multiscatter ? 1.0 + f0 * (1.0 / max(Ess, 1e-4) - 1.0) : vec3(1.0);

    // Direct lights. Roughness is floored for analytic lights only (a delta highlight is
    // invisible and overflows half floats); IBL keeps the material's value.
    float directAlpha = max(roughness, 0.045);
    directAlpha *= directAlpha;
    vec3 direct = vec3(0.0);
    vec3 diffuseLight = vec3(0.0);  // the diffuse part of direct + ambient (translucency below)
    for (int i = 0; i < lights.count.x; ++i) {
        LightData light = lights.lights[i];
        int type = int(light.position.w);
        vec3 L;
        vec3 E = light.color.rgb;
        if (type == LIGHT_DISTANT) {
            L = light.position.xyz;
        } else {
            vec3 d = light.position.xyz - s.worldPos;
            float dist2 = max(dot(d, d), 1e-8);
            L = d * inversesqrt(dist2);
            E /= dist2;
            if (light.color.w > 0.0) {  // glTF's recommended smooth range cutoff
                float q = dist2 / (light.color.w * light.color.w);
                E *= clamp(1.0 - q * q, 0.0, 1.0);
            }
            if (type == LIGHT_SPOT) {
                float cd = dot(light.spot.xyz, -L);
                float a = clamp(cd * light.params.x + light.params.y, 0.0, 1.0);
                E *= a * a;
            }
        }
        // Area lights (a SphereLight's sphere, a DistantLight's disc): diffuse from the exact
        // irradiance of the subtended cap (partly below the horizon too), specular from the
        // cap's representative point with the widened-lobe normalisation (Karis 2013).
        // Punctual lights take kd = ks = 1, bit for bit the point-light expression.
        float NoL = clamp(dot(N, L), 0.0, 1.0);
        vec3 Ls = L;
        float kd = 1.0, ks = 1.0;
        if (light.params.w > 0.0) {
            AreaLobe a = areaLobe(type == LIGHT_DISTANT, light, s.worldPos, L, N, V, directAlpha);
            Ls = a.direction;
            float NoLs = clamp(dot(N, Ls), 0.0, 1.0);
            NoL = max(a.diffuseCosine, NoLs);
            if (NoL <= 0.0) continue;
            kd = a.diffuseCosine / NoL;
            ks = a.normalization * NoLs / NoL;
        }
        if (NoL <= 0.0) continue;
        float NoLs = clamp(dot(N, Ls), 1e-6, 1.0);
        vec3 H = normalize(V + Ls);
        float NoH = clamp(dot(N, H), 0.0, 1.0);
        float VoH = clamp(dot(V, H), 0.0, 1.0);
        vec3 F = fresnelSchlick(VoH, f0);
        vec3 spec = distributionGgx(NoH, directAlpha) * visibilitySmithGgxCorrelated(NdotV, NoLs, directAlpha) * F *
                    directCompensation * ks;
        vec3 diffuse = (1.0 - F) * (1.0 - metallic) * albedo / PI * kd;
        float shadow = 1.0;
        if (light.params.z > 0.5 && frame.ibl.z > 0.5) shadow = shadowFactor(s.worldPos, geomN);
        direct += (diffuse + spec) * E * NoL * shadow;
        diffuseLight += diffuse * E * NoL * shadow;
    }

    float ao = 1.0;
    if (hasTexture(TEX_OCCLUSION)) {
        float o = channel(sampleMaterial(occlusionTex, TEX_OCCLUSION, s), material.textures.w);
        ao = 1.0 + material.params.w * (o - 1.0);
    }

    vec3 ambient;
    if (ibl) {
        mat3 envFromWorld = mat3(frame.envFromWorld);
        vec3 irradiance = textureLod(irradianceCube, envFromWorld * N, 0.0).rgb;  // stores E / pi
        vec3 R = reflect(-V, N);
        // The default looks the prefiltered cube up along the lobe's dominant direction, not R:
        // the cube was filtered with V = N, and for a rough lobe seen obliquely the reflected
        // energy leans from R towards N (Lagarde & de Rousiers 2014, "Moving Frostbite to PBR",
        // sec. 4.9.3), here in Filament's form mix(R, N, alpha^2), alpha = roughness^2. Against
        // the exact sphere reference (report --render) it beat Frostbite's listing-22 factor,
        // which over-tilts sharp lobes (+17 % / -15 % at roughness 0.3 on StinsonBeach). The
        // seed looks along R (--shading seed).
        if (multiscatter) {
            float alpha = roughness * roughness;
            R = normalize(mix(R, N, alpha * alpha));
        }
        float mip = roughness * (frame.ibl.y - 1.0);
        vec3 prefiltered = textureLod(prefilteredCube, envFromWorld * R, mip).rgb;
        vec3 F = fresnelSchlickRoughness(NdotV, f0, roughness);
        vec3 FssEss = F * envBrdf.x + envBrdf.y;
        if (multiscatter) {
            // Fdez-Aguera 2019, "A Multiple-Scattering Microfacet Model for Real-Time IBL": the
            // energy lost to single scattering (Ems = 1 - Ess) comes back as a geometric series
            // of bounces with the average Fresnel Favg, lit by the cosine-weighted environment
            // (the irradiance cube); diffuse gets only what neither specular term reflects. A
            // white furnace then returns exactly L for metals (F0 = 1) and white dielectrics at
            // every roughness.
            float Ems = 1.0 - Ess;
            vec3 Favg = f0 + (1.0 - f0) / 21.0;
            vec3 FmsEms = Ems * FssEss * Favg / max(1.0 - Favg * Ems, vec3(1e-4));
            vec3 kD = albedo * (1.0 - metallic) * (1.0 - FssEss - FmsEms);
            ambient = (FssEss * prefiltered + (FmsEms + kD) * irradiance) * frame.envScale.rgb;
            diffuseLight += kD * irradiance * frame.envScale.rgb * ao;
        } else {
            // The seed's split-sum IBL, term by term (--shading seed).
            vec3 diffuseIbl = irradiance * albedo;
            vec3 specularIbl = prefiltered * FssEss;
            vec3 kD = (1.0 - F) * (1.0 - metallic);
            ambient = (kD * diffuseIbl + specularIbl) * frame.envScale.rgb;
            diffuseLight += kD * diffuseIbl * frame.envScale.rgb * ao;
        }
    } else {
        ambient = frame.ambient.rgb * albedo;  // the old behaviour, unchanged
        diffuseLight += ambient * ao;
    }
    ambient *= ao;  // occlusion scales the IBL (or ambient) terms, never direct light

    vec3 emissive = material.emissive.rgb;
    if (hasTexture(TEX_EMISSIVE)) emissive *= sampleMaterial(emissiveTex, TEX_EMISSIVE, s).rgb;

    vec3 color = direct + ambient + emissive;
    // Blended surfaces leave premultiplied colour (the blend adds dst x (1 - alpha)). glTF's alpha
    // covers the whole surface; UsdPreviewSurface's opacity scales only the diffuse part ("even a
    // fully transparent object still receives lighting", its spec: clear glass keeps its
    // specular), as Storm's previewSurface premultiplies only diffuseColor by opacity.
    if (alphaMode == 2) color = material.normalEncoding.y != 0 ? color - (1.0 - alpha) * diffuseLight : color * alpha;
    return vec4(clamp(color, vec3(0.0), vec3(65504.0)), alpha);
}

#endif
