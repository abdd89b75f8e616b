#include "tests/stages/render/test_scenes.h"

#include <glm/gtc/matrix_transform.hpp>

#include "stages/bake/cube_math.h"

#include <cmath>

namespace heliograph::test {

scene::Mesh sphereMesh(float radius, int segments, int rings) {
    scene::Mesh m;
    m.name = "/sphere";
    m.subdivision.scheme = scene::SubdivisionScheme::None;
    for (int r = 0; r <= rings; ++r) {
        double v = double(r) / rings, theta = M_PI * v;
        for (int s = 0; s <= segments; ++s) {
            double u = double(s) / segments, phi = 2.0 * M_PI * u;
            glm::dvec3 n(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
            m.points.push_back(glm::vec3(n * double(radius)));
            m.normals.values.push_back(glm::vec3(n));
            m.st.values.push_back(glm::vec2(u, 1.0 - v));
        }
    }
    auto idx = [&](int r, int s) { return r * (segments + 1) + s; };
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            // Counter-clockwise seen from outside.
            m.faceVertexCounts.push_back(4);
            for (int i : {idx(r, s), idx(r + 1, s), idx(r + 1, s + 1), idx(r, s + 1)}) m.faceVertexIndices.push_back(i);
        }
    m.normals.interpolation = scene::Interpolation::Vertex;
    m.st.interpolation = scene::Interpolation::Vertex;
    return m;
}

scene::Mesh boxMesh(glm::vec3 h) {
    scene::Mesh m;
    m.name = "/box";
    m.subdivision.scheme = scene::SubdivisionScheme::None;
    const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int a = 0; a < 3; ++a)
        for (float sign : {1.0f, -1.0f}) {
            glm::vec3 n = axes[a] * sign;
            glm::vec3 u = axes[(a + 1) % 3] * sign, v = axes[(a + 2) % 3];
            // u x v = n for sign +1 (right-handed cycle), and for -1 too since u flips with n.
            int base = int(m.points.size());
            for (glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
                m.points.push_back((n + u * c.x + v * c.y) * h);
                m.normals.values.push_back(n);
                m.st.values.push_back(c * 0.5f + 0.5f);
            }
            m.faceVertexCounts.push_back(4);
            for (int i = 0; i < 4; ++i) m.faceVertexIndices.push_back(base + i);
        }
    return m;
}

scene::Mesh planeMesh(float s) {
    scene::Mesh m;
    m.name = "/plane";
    m.subdivision.scheme = scene::SubdivisionScheme::None;
    m.points = {{-s, 0, s}, {s, 0, s}, {s, 0, -s}, {-s, 0, -s}};
    m.normals.values.assign(4, glm::vec3(0, 1, 0));
    m.st.values = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    m.faceVertexCounts = {4};
    m.faceVertexIndices = {0, 1, 2, 3};
    return m;
}

scene::Mesh torusCage(int around, int tube, float major, float minor) {
    scene::Mesh m;
    m.name = "/torus";
    for (int i = 0; i < around; ++i) {
        double a = 2.0 * M_PI * i / around;
        for (int j = 0; j < tube; ++j) {
            double b = 2.0 * M_PI * j / tube;
            double r = major + minor * std::cos(b);
            m.points.push_back(glm::vec3(r * std::cos(a), minor * std::sin(b), -r * std::sin(a)));
        }
    }
    for (int i = 0; i < around; ++i)
        for (int j = 0; j < tube; ++j) {
            int i1 = (i + 1) % around, j1 = (j + 1) % tube;
            m.faceVertexCounts.push_back(4);
            for (int k : {i * tube + j, i1 * tube + j, i1 * tube + j1, i * tube + j1}) m.faceVertexIndices.push_back(k);
        }
    return m;
}

int addObject(scene::Scene& s, scene::Mesh mesh, scene::Material material, const glm::dmat4& world) {
    mesh.material = int(s.materials.size());
    s.materials.push_back(std::move(material));
    s.meshes.push_back(std::move(mesh));
    scene::Instance inst;
    inst.path = s.meshes.back().name;
    inst.mesh = int(s.meshes.size() - 1);
    inst.worldTransform = world;
    s.instances.push_back(inst);
    return int(s.instances.size() - 1);
}

scene::Material lambertWhite() {
    scene::Material m;
    m.name = "/lambert";
    m.baseColorFactor = glm::vec4(1.0f);
    m.metallicFactor = 0.0f;
    m.roughnessFactor = 1.0f;
    m.ior = 1.0f;
    return m;
}

scene::Material gold() {
    scene::Material m;
    m.baseColorFactor = glm::vec4(1.0f, 0.766f, 0.336f, 1.0f);
    m.metallicFactor = 1.0f;
    m.roughnessFactor = 0.3f;
    return m;
}

scene::Scene goldenScene() {
    scene::Scene s;
    s.sourcePath = "golden.usda";
    scene::Material plastic;
    plastic.baseColorFactor = glm::vec4(0.2f, 0.4f, 0.8f, 1.0f);
    plastic.roughnessFactor = 0.35f;
    addObject(s, sphereMesh(0.6f, 32, 16), plastic, glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0.6, 0)));
    addObject(s, planeMesh(1.5f), lambertWhite());
    return s;
}

LatLong latLongFrom(std::uint32_t width, const std::function<glm::vec3(const glm::dvec3&)>& radiance) {
    LatLong l;
    l.width = width;
    l.height = width / 2;
    l.rgba.resize(std::size_t(l.width) * l.height * 4);
    for (std::uint32_t y = 0; y < l.height; ++y)
        for (std::uint32_t x = 0; x < l.width; ++x) {
            glm::vec3 c = radiance(bake::latLongToDirection((x + 0.5) / l.width, (y + 0.5) / l.height));
            float* p = &l.rgba[(std::size_t(y) * l.width + x) * 4];
            p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = 1.0f;
        }
    return l;
}

LatLong constantLatLong(std::uint32_t width, glm::vec3 value) {
    return latLongFrom(width, [&](const glm::dvec3&) { return value; });
}

}  // namespace heliograph::test
