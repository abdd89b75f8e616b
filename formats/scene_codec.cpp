#include "formats/scene_codec.h"

#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace heliograph::scene {
namespace {

constexpr char kMagic[8] = {'H', 'G', 'S', 'C', 'E', 'N', 'E', char('0' + kSceneCodecVersion)};

class Out {
public:
    template <typename T>
        requires std::is_trivially_copyable_v<T>
    void pod(const T& v) {
        const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
        bytes.insert(bytes.end(), p, p + sizeof(T));
    }
    void str(const std::string& s) {
        pod(std::uint64_t(s.size()));
        bytes.insert(bytes.end(), s.begin(), s.end());
    }
    template <typename T>
        requires std::is_trivially_copyable_v<T>
    void vec(const std::vector<T>& v) {
        pod(std::uint64_t(v.size()));
        const auto* p = reinterpret_cast<const std::uint8_t*>(v.data());
        bytes.insert(bytes.end(), p, p + v.size() * sizeof(T));
    }
    void strs(const std::vector<std::string>& v) {
        pod(std::uint64_t(v.size()));
        for (const auto& s : v) str(s);
    }
    template <typename T>
    void primvar(const scene::Primvar<T>& p) {
        vec(p.values);
        vec(p.indices);
        pod(p.interpolation);
    }
    std::vector<std::uint8_t> bytes;
};

class In {
public:
    explicit In(std::span<const std::uint8_t> b) : b_(b) {}
    template <typename T>
        requires std::is_trivially_copyable_v<T>
    T pod() {
        need(sizeof(T));
        T v;
        std::memcpy(&v, b_.data() + at_, sizeof(T));
        at_ += sizeof(T);
        return v;
    }
    std::string str() {
        auto n = count(1);
        std::string s(reinterpret_cast<const char*>(b_.data() + at_), n);
        at_ += n;
        return s;
    }
    template <typename T>
        requires std::is_trivially_copyable_v<T>
    std::vector<T> vec() {
        auto n = count(sizeof(T));
        std::vector<T> v(n);
        if (n) std::memcpy(v.data(), b_.data() + at_, n * sizeof(T));
        at_ += n * sizeof(T);
        return v;
    }
    std::vector<std::string> strs() {
        auto n = count(8);
        std::vector<std::string> v;
        for (std::uint64_t i = 0; i < n; ++i) v.push_back(str());
        return v;
    }
    template <typename T>
    void primvar(scene::Primvar<T>& p) {
        p.values = vec<T>();
        p.indices = vec<int>();
        p.interpolation = pod<scene::Interpolation>();
    }
    bool atEnd() const { return at_ == b_.size(); }

private:
    void need(std::size_t n) const {
        if (n > b_.size() - at_) throw std::runtime_error("scene data is truncated");
    }
    // An element count, checked against the bytes left before anything is allocated.
    std::uint64_t count(std::size_t elementBytes) {
        auto n = pod<std::uint64_t>();
        if (elementBytes && n > (b_.size() - at_) / elementBytes) throw std::runtime_error("scene data is truncated");
        return n;
    }
    std::span<const std::uint8_t> b_;
    std::size_t at_ = 0;
};

void putTexture(Out& o, const scene::TextureRef& t) {
    o.str(t.path);
    o.vec(t.bytes);
    o.str(t.mimeType);
    o.pod(t.channel);
    o.pod(t.uvSet);
    o.pod(t.srgb);
    o.pod(t.wrapS);
    o.pod(t.wrapT);
    o.pod(t.transform);
    o.pod(t.scale);
    o.pod(t.bias);
}

scene::TextureRef getTexture(In& i) {
    scene::TextureRef t;
    t.path = i.str();
    t.bytes = i.vec<std::uint8_t>();
    t.mimeType = i.str();
    t.channel = i.pod<int>();
    t.uvSet = i.pod<int>();
    t.srgb = i.pod<bool>();
    t.wrapS = i.pod<scene::Wrap>();
    t.wrapT = i.pod<scene::Wrap>();
    t.transform = i.pod<scene::TextureTransform>();
    t.scale = i.pod<glm::vec4>();
    t.bias = i.pod<glm::vec4>();
    return t;
}

}  // namespace

std::vector<std::uint8_t> encodeScene(const scene::Scene& s) {
    Out o;
    for (char c : kMagic) o.pod(c);
    o.str(s.sourcePath);
    o.pod(s.upAxis);
    o.pod(s.metersPerUnit);
    o.pod(std::uint64_t(s.meshes.size()));
    for (const auto& m : s.meshes) {
        o.str(m.name);
        o.vec(m.points);
        o.vec(m.faceVertexCounts);
        o.vec(m.faceVertexIndices);
        o.primvar(m.normals);
        o.primvar(m.st);
        o.primvar(m.displayColor);
        o.primvar(m.displayOpacity);
        o.primvar(m.tangents);
        o.pod(m.leftHanded);
        o.pod(m.doubleSided);
        const auto& t = m.subdivision;
        o.pod(t.scheme);
        o.str(t.interpolateBoundary);
        o.str(t.faceVaryingLinearInterpolation);
        o.str(t.triangleSubdivisionRule);
        o.vec(t.cornerIndices);
        o.vec(t.cornerSharpnesses);
        o.vec(t.creaseIndices);
        o.vec(t.creaseLengths);
        o.vec(t.creaseSharpnesses);
        o.vec(t.holeIndices);
        o.pod(std::uint64_t(m.subsets.size()));
        for (const auto& g : m.subsets) {
            o.str(g.name);
            o.vec(g.faceIndices);
            o.pod(g.material);
        }
        o.pod(m.material);
    }
    o.pod(std::uint64_t(s.materials.size()));
    for (const auto& m : s.materials) {
        o.str(m.name);
        o.pod(m.baseColorFactor);
        o.pod(m.metallicFactor);
        o.pod(m.roughnessFactor);
        o.pod(m.emissiveFactor);
        o.pod(m.emissiveStrength);
        o.pod(m.occlusionStrength);
        o.pod(m.normalScale);
        o.pod(m.ior);
        o.pod(m.alphaMode);
        o.pod(m.alphaCutoff);
        o.pod(m.doubleSided);
        for (const auto* t : {&m.baseColorTexture, &m.metallicTexture, &m.roughnessTexture, &m.normalTexture,
                              &m.occlusionTexture, &m.emissiveTexture})
            putTexture(o, *t);
    }
    o.pod(std::uint64_t(s.instances.size()));
    for (const auto& i : s.instances) {
        o.str(i.path);
        o.pod(i.mesh);
        o.pod(i.worldTransform);
        o.pod(i.materialOverride);
    }
    o.pod(std::uint64_t(s.lights.size()));
    for (const auto& l : s.lights) {
        o.str(l.name);
        o.pod(l.type);
        o.pod(l.worldTransform);
        o.pod(l.color);
        o.pod(l.intensity);
        o.pod(l.exposure);
        o.pod(l.angle);
        o.pod(l.radius);
        o.pod(l.range);
        o.pod(l.innerConeAngle);
        o.pod(l.outerConeAngle);
        o.str(l.textureFile);
        o.str(l.textureFormat);
    }
    o.pod(std::uint64_t(s.cameras.size()));
    for (const auto& c : s.cameras) {
        o.str(c.name);
        o.pod(c.worldTransform);
        o.pod(c.perspective);
        o.pod(c.focalLength);
        o.pod(c.horizontalAperture);
        o.pod(c.verticalAperture);
        o.pod(c.nearClip);
        o.pod(c.farClip);
    }
    o.strs(s.warnings);
    return std::move(o.bytes);
}

scene::Scene decodeScene(std::span<const std::uint8_t> bytes) {
    In in(bytes);
    for (char c : kMagic)
        if (in.pod<char>() != c) throw std::runtime_error("not a heliograph scene artifact (or another version)");
    scene::Scene s;
    s.sourcePath = in.str();
    s.upAxis = in.pod<scene::UpAxis>();
    s.metersPerUnit = in.pod<double>();
    auto count = [&](std::size_t minBytes) {
        auto n = in.pod<std::uint64_t>();
        if (n > bytes.size() / std::max<std::size_t>(1, minBytes)) throw std::runtime_error("scene data is truncated");
        return n;
    };
    for (auto n = count(64); n--;) {
        scene::Mesh m;
        m.name = in.str();
        m.points = in.vec<glm::vec3>();
        m.faceVertexCounts = in.vec<int>();
        m.faceVertexIndices = in.vec<int>();
        in.primvar(m.normals);
        in.primvar(m.st);
        in.primvar(m.displayColor);
        in.primvar(m.displayOpacity);
        in.primvar(m.tangents);
        m.leftHanded = in.pod<bool>();
        m.doubleSided = in.pod<bool>();
        auto& t = m.subdivision;
        t.scheme = in.pod<scene::SubdivisionScheme>();
        t.interpolateBoundary = in.str();
        t.faceVaryingLinearInterpolation = in.str();
        t.triangleSubdivisionRule = in.str();
        t.cornerIndices = in.vec<int>();
        t.cornerSharpnesses = in.vec<float>();
        t.creaseIndices = in.vec<int>();
        t.creaseLengths = in.vec<int>();
        t.creaseSharpnesses = in.vec<float>();
        t.holeIndices = in.vec<int>();
        for (auto k = count(16); k--;) {
            scene::GeomSubset g;
            g.name = in.str();
            g.faceIndices = in.vec<int>();
            g.material = in.pod<int>();
            m.subsets.push_back(std::move(g));
        }
        m.material = in.pod<int>();
        s.meshes.push_back(std::move(m));
    }
    for (auto n = count(64); n--;) {
        scene::Material m;
        m.name = in.str();
        m.baseColorFactor = in.pod<glm::vec4>();
        m.metallicFactor = in.pod<float>();
        m.roughnessFactor = in.pod<float>();
        m.emissiveFactor = in.pod<glm::vec3>();
        m.emissiveStrength = in.pod<float>();
        m.occlusionStrength = in.pod<float>();
        m.normalScale = in.pod<float>();
        m.ior = in.pod<float>();
        m.alphaMode = in.pod<scene::AlphaMode>();
        m.alphaCutoff = in.pod<float>();
        m.doubleSided = in.pod<bool>();
        for (auto* t : {&m.baseColorTexture, &m.metallicTexture, &m.roughnessTexture, &m.normalTexture,
                        &m.occlusionTexture, &m.emissiveTexture})
            *t = getTexture(in);
        s.materials.push_back(std::move(m));
    }
    for (auto n = count(64); n--;) {
        scene::Instance i;
        i.path = in.str();
        i.mesh = in.pod<int>();
        i.worldTransform = in.pod<glm::dmat4>();
        i.materialOverride = in.pod<int>();
        s.instances.push_back(std::move(i));
    }
    for (auto n = count(64); n--;) {
        scene::Light l;
        l.name = in.str();
        l.type = in.pod<scene::LightType>();
        l.worldTransform = in.pod<glm::dmat4>();
        l.color = in.pod<glm::vec3>();
        l.intensity = in.pod<float>();
        l.exposure = in.pod<float>();
        l.angle = in.pod<float>();
        l.radius = in.pod<float>();
        l.range = in.pod<float>();
        l.innerConeAngle = in.pod<float>();
        l.outerConeAngle = in.pod<float>();
        l.textureFile = in.str();
        l.textureFormat = in.str();
        s.lights.push_back(std::move(l));
    }
    for (auto n = count(64); n--;) {
        scene::Camera c;
        c.name = in.str();
        c.worldTransform = in.pod<glm::dmat4>();
        c.perspective = in.pod<bool>();
        c.focalLength = in.pod<float>();
        c.horizontalAperture = in.pod<float>();
        c.verticalAperture = in.pod<float>();
        c.nearClip = in.pod<float>();
        c.farClip = in.pod<float>();
        s.cameras.push_back(std::move(c));
    }
    s.warnings = in.strs();
    if (!in.atEnd()) throw std::runtime_error("scene data has trailing bytes");
    return s;
}

}  // namespace heliograph::scene
