#include "formats/usd/gprims.h"

#include <cmath>

namespace heliograph::usd {

namespace {
constexpr double kPi = 3.14159265358979323846;

// Geometry is built around +Z; a cyclic permutation (which keeps handedness) moves it to X or Y.
glm::vec3 toAxis(glm::dvec3 p, int axis) {
    if (axis == 0) return glm::vec3(p.z, p.x, p.y);
    if (axis == 1) return glm::vec3(p.y, p.z, p.x);
    return glm::vec3(p);
}

scene::Mesh polygonal() {
    scene::Mesh m;
    m.subdivision.scheme = scene::SubdivisionScheme::None;
    m.normals.interpolation = scene::Interpolation::Vertex;
    return m;
}

void addPoint(scene::Mesh& m, glm::dvec3 p, glm::dvec3 n, int axis) {
    m.points.push_back(toAxis(p, axis));
    m.normals.values.push_back(glm::normalize(toAxis(n, axis)));
}

// Lat-long rings from the -Z pole to the +Z pole: triangle fans at the poles, quads between.
void latLong(scene::Mesh& m, double radius, int stacks, int axis) {
    int base = static_cast<int>(m.points.size());
    addPoint(m, {0, 0, -radius}, {0, 0, -1}, axis);
    for (int i = 1; i < stacks; ++i) {
        double theta = kPi * i / stacks;  // from the -Z pole
        double z = -std::cos(theta), r = std::sin(theta);
        for (int j = 0; j < kGprimSlices; ++j) {
            double phi = 2 * kPi * j / kGprimSlices;
            glm::dvec3 n(r * std::cos(phi), r * std::sin(phi), z);
            addPoint(m, n * radius, n, axis);
        }
    }
    int top = static_cast<int>(m.points.size());
    addPoint(m, {0, 0, radius}, {0, 0, 1}, axis);
    auto ring = [&](int i, int j) { return base + 1 + (i - 1) * kGprimSlices + (j % kGprimSlices); };
    for (int j = 0; j < kGprimSlices; ++j) {  // bottom fan, counter-clockwise seen from outside
        m.faceVertexCounts.push_back(3);
        m.faceVertexIndices.insert(m.faceVertexIndices.end(), {base, ring(1, j + 1), ring(1, j)});
    }
    for (int i = 1; i + 1 < stacks; ++i)
        for (int j = 0; j < kGprimSlices; ++j) {
            m.faceVertexCounts.push_back(4);
            m.faceVertexIndices.insert(m.faceVertexIndices.end(),
                                       {ring(i, j), ring(i, j + 1), ring(i + 1, j + 1), ring(i + 1, j)});
        }
    for (int j = 0; j < kGprimSlices; ++j) {
        m.faceVertexCounts.push_back(3);
        m.faceVertexIndices.insert(m.faceVertexIndices.end(), {ring(stacks - 1, j), ring(stacks - 1, j + 1), top});
    }
}

// A flat disc cap at height z facing +Z (up = true) or -Z.
void cap(scene::Mesh& m, double radius, double z, bool up, int axis) {
    int base = static_cast<int>(m.points.size());
    for (int j = 0; j < kGprimSlices; ++j) {
        double phi = 2 * kPi * j / kGprimSlices;
        addPoint(m, {radius * std::cos(phi), radius * std::sin(phi), z}, {0, 0, up ? 1 : -1}, axis);
    }
    m.faceVertexCounts.push_back(kGprimSlices);
    for (int j = 0; j < kGprimSlices; ++j)
        m.faceVertexIndices.push_back(base + (up ? j : (kGprimSlices - j) % kGprimSlices));
}
}  // namespace

scene::Mesh tessellateCube(double size) {
    scene::Mesh m = polygonal();
    double h = size / 2;
    // Per face: normal axis and sign; 4 corners counter-clockwise seen from outside.
    for (int axis = 0; axis < 3; ++axis)
        for (int sign = -1; sign <= 1; sign += 2) {
            glm::dvec3 n(0.0);
            n[axis] = sign;
            glm::dvec3 u(0.0), v(0.0);
            u[(axis + 1) % 3] = 1;
            v[(axis + 2) % 3] = 1;
            if (sign < 0) std::swap(u, v);
            int base = static_cast<int>(m.points.size());
            const double corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
            for (auto& c : corners) {
                m.points.push_back(glm::vec3((n + u * c[0] + v * c[1]) * h));
                m.normals.values.push_back(glm::vec3(n));
            }
            m.faceVertexCounts.push_back(4);
            m.faceVertexIndices.insert(m.faceVertexIndices.end(), {base, base + 1, base + 2, base + 3});
        }
    return m;
}

scene::Mesh tessellateSphere(double radius) {
    scene::Mesh m = polygonal();
    latLong(m, radius, kGprimStacks, 2);
    return m;
}

scene::Mesh tessellateCylinder(double radius, double height, int axis) {
    scene::Mesh m = polygonal();
    double h = height / 2;
    int base = 0;
    for (int j = 0; j < kGprimSlices; ++j) {
        double phi = 2 * kPi * j / kGprimSlices;
        glm::dvec3 n(std::cos(phi), std::sin(phi), 0);
        addPoint(m, {radius * n.x, radius * n.y, -h}, n, axis);
        addPoint(m, {radius * n.x, radius * n.y, h}, n, axis);
    }
    for (int j = 0; j < kGprimSlices; ++j) {
        int a = base + 2 * j, b = base + 2 * ((j + 1) % kGprimSlices);
        m.faceVertexCounts.push_back(4);
        m.faceVertexIndices.insert(m.faceVertexIndices.end(), {a, b, b + 1, a + 1});
    }
    cap(m, radius, h, true, axis);
    cap(m, radius, -h, false, axis);
    return m;
}

scene::Mesh tessellateCone(double radius, double height, int axis) {
    scene::Mesh m = polygonal();
    double h = height / 2;
    double slope = radius / height;  // side normal tilts up by atan(r/h)
    for (int j = 0; j < kGprimSlices; ++j) {
        double phi = 2 * kPi * j / kGprimSlices;
        glm::dvec3 n(std::cos(phi), std::sin(phi), slope);
        addPoint(m, {radius * std::cos(phi), radius * std::sin(phi), -h}, n, axis);
    }
    for (int j = 0; j < kGprimSlices; ++j) {  // one apex point per slice keeps side normals smooth
        double phi = 2 * kPi * (j + 0.5) / kGprimSlices;
        addPoint(m, {0, 0, h}, {std::cos(phi), std::sin(phi), slope}, axis);
    }
    for (int j = 0; j < kGprimSlices; ++j) {
        m.faceVertexCounts.push_back(3);
        m.faceVertexIndices.insert(m.faceVertexIndices.end(), {j, (j + 1) % kGprimSlices, kGprimSlices + j});
    }
    cap(m, radius, -h, false, axis);
    return m;
}

scene::Mesh tessellateCapsule(double radius, double height, int axis) {
    scene::Mesh m = polygonal();
    // Hemispheres of `radius` joined by a cylinder of `height`; the equator ring is doubled so the
    // cylinder band gets its own quads.
    double h = height / 2;
    int base = static_cast<int>(m.points.size());
    int half = kGprimStacks / 2;
    addPoint(m, {0, 0, -radius - h}, {0, 0, -1}, axis);
    std::vector<std::pair<double, double>> rings;  // (theta, shift)
    for (int i = 1; i <= half; ++i) rings.push_back({kPi * i / kGprimStacks, -h});
    for (int i = half; i < kGprimStacks; ++i) rings.push_back({kPi * i / kGprimStacks, h});
    for (auto [theta, shift] : rings)
        for (int j = 0; j < kGprimSlices; ++j) {
            double phi = 2 * kPi * j / kGprimSlices;
            glm::dvec3 n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), -std::cos(theta));
            addPoint(m, n * radius + glm::dvec3(0, 0, shift), n, axis);
        }
    int top = static_cast<int>(m.points.size());
    addPoint(m, {0, 0, radius + h}, {0, 0, 1}, axis);
    int nr = static_cast<int>(rings.size());
    auto ring = [&](int i, int j) { return base + 1 + i * kGprimSlices + (j % kGprimSlices); };
    for (int j = 0; j < kGprimSlices; ++j) {
        m.faceVertexCounts.push_back(3);
        m.faceVertexIndices.insert(m.faceVertexIndices.end(), {base, ring(0, j + 1), ring(0, j)});
    }
    for (int i = 0; i + 1 < nr; ++i)
        for (int j = 0; j < kGprimSlices; ++j) {
            m.faceVertexCounts.push_back(4);
            m.faceVertexIndices.insert(m.faceVertexIndices.end(),
                                       {ring(i, j), ring(i, j + 1), ring(i + 1, j + 1), ring(i + 1, j)});
        }
    for (int j = 0; j < kGprimSlices; ++j) {
        m.faceVertexCounts.push_back(3);
        m.faceVertexIndices.insert(m.faceVertexIndices.end(), {ring(nr - 1, j), ring(nr - 1, j + 1), top});
    }
    return m;
}

}  // namespace heliograph::usd
