// The field lists of the neutral scene model (pipeline/core/fields.h): the one place that names
// every member of every scene type, in declaration order. formats/scene_codec.cpp encodes and
// decodes through them; tests/formats/scene_codec_test.cpp fails when a member is added to
// scene.h without being listed here.
#pragma once

#include "formats/scene.h"
#include "pipeline/core/fields.h"

#include <array>
#include <type_traits>

namespace heliograph::scene {

template <typename V, typename T>
void fields(V& v, Primvar<T>& p) {
    v("values", p.values);
    v("indices", p.indices);
    v("interpolation", p.interpolation);
}

template <typename V>
void fields(V& v, SubdivisionTags& t) {
    v("scheme", t.scheme);
    v("interpolateBoundary", t.interpolateBoundary);
    v("faceVaryingLinearInterpolation", t.faceVaryingLinearInterpolation);
    v("triangleSubdivisionRule", t.triangleSubdivisionRule);
    v("cornerIndices", t.cornerIndices);
    v("cornerSharpnesses", t.cornerSharpnesses);
    v("creaseIndices", t.creaseIndices);
    v("creaseLengths", t.creaseLengths);
    v("creaseSharpnesses", t.creaseSharpnesses);
    v("holeIndices", t.holeIndices);
}

template <typename V>
void fields(V& v, GeomSubset& g) {
    v("name", g.name);
    v("faceIndices", g.faceIndices);
    v("material", g.material);
}

template <typename V>
void fields(V& v, Mesh& m) {
    v("name", m.name);
    v("points", m.points);
    v("faceVertexCounts", m.faceVertexCounts);
    v("faceVertexIndices", m.faceVertexIndices);
    v("normals", m.normals);
    v("st", m.st);
    v("displayColor", m.displayColor);
    v("displayOpacity", m.displayOpacity);
    v("tangents", m.tangents);
    v("leftHanded", m.leftHanded);
    v("doubleSided", m.doubleSided);
    v("subdivision", m.subdivision);
    v("subsets", m.subsets);
    v("material", m.material);
}

template <typename V>
void fields(V& v, TextureTransform& t) {
    v("offset", t.offset);
    v("rotation", t.rotation);
    v("scale", t.scale);
}

template <typename V>
void fields(V& v, TextureRef& t) {
    v("path", t.path);
    v("bytes", t.bytes);
    v("mimeType", t.mimeType);
    v("channel", t.channel);
    v("uvSet", t.uvSet);
    v("srgb", t.srgb);
    v("wrapS", t.wrapS);
    v("wrapT", t.wrapT);
    v("transform", t.transform);
    v("scale", t.scale);
    v("bias", t.bias);
    v("colorSpace", t.colorSpace);
}

// The material's texture slots, in the order every consumer lists them (the renderer's set 3
// bindings, scene facts, inspect): base colour, metallic, roughness, normal, occlusion, emissive.
template <typename M>
auto materialTextures(M& m) {
    using Ref = std::conditional_t<std::is_const_v<M>, const TextureRef*, TextureRef*>;
    return std::array<Ref, 6>{&m.baseColorTexture, &m.metallicTexture,  &m.roughnessTexture,
                              &m.normalTexture,    &m.occlusionTexture, &m.emissiveTexture};
}

template <typename V>
void fields(V& v, Material& m) {
    v("name", m.name);
    v("baseColorFactor", m.baseColorFactor);
    v("metallicFactor", m.metallicFactor);
    v("roughnessFactor", m.roughnessFactor);
    v("emissiveFactor", m.emissiveFactor);
    v("emissiveStrength", m.emissiveStrength);
    v("occlusionStrength", m.occlusionStrength);
    v("normalScale", m.normalScale);
    v("ior", m.ior);
    v("specularWorkflow", m.specularWorkflow);
    v("specularColor", m.specularColor);
    v("specularThroughOpacity", m.specularThroughOpacity);
    v("alphaMode", m.alphaMode);
    v("alphaCutoff", m.alphaCutoff);
    v("doubleSided", m.doubleSided);
    v("vertexColor", m.vertexColor);
    v("baseColorTexture", m.baseColorTexture);
    v("metallicTexture", m.metallicTexture);
    v("roughnessTexture", m.roughnessTexture);
    v("normalTexture", m.normalTexture);
    v("occlusionTexture", m.occlusionTexture);
    v("emissiveTexture", m.emissiveTexture);
}

template <typename V>
void fields(V& v, Instance& i) {
    v("path", i.path);
    v("mesh", i.mesh);
    v("worldTransform", i.worldTransform);
    v("materialOverride", i.materialOverride);
}

template <typename V>
void fields(V& v, Light& l) {
    v("name", l.name);
    v("type", l.type);
    v("worldTransform", l.worldTransform);
    v("color", l.color);
    v("intensity", l.intensity);
    v("exposure", l.exposure);
    v("angle", l.angle);
    v("radius", l.radius);
    v("range", l.range);
    v("innerConeAngle", l.innerConeAngle);
    v("outerConeAngle", l.outerConeAngle);
    v("textureFile", l.textureFile);
    v("textureFormat", l.textureFormat);
    v("normalize", l.normalize);
}

template <typename V>
void fields(V& v, Camera& c) {
    v("name", c.name);
    v("worldTransform", c.worldTransform);
    v("perspective", c.perspective);
    v("focalLength", c.focalLength);
    v("horizontalAperture", c.horizontalAperture);
    v("verticalAperture", c.verticalAperture);
    v("nearClip", c.nearClip);
    v("farClip", c.farClip);
}

template <typename V>
void fields(V& v, Scene& s) {
    v("sourcePath", s.sourcePath);
    v("upAxis", s.upAxis);
    v("metersPerUnit", s.metersPerUnit);
    v("meshes", s.meshes);
    v("materials", s.materials);
    v("instances", s.instances);
    v("lights", s.lights);
    v("cameras", s.cameras);
    v("warnings", s.warnings);
}

}  // namespace heliograph::scene
