#include "formats/usd/xform.h"


#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

namespace heliograph::usd {

glm::dmat4 matrixFromUsd(const NumArray& a) {
    glm::dmat4 m(1.0);
    if (a.data.size() < 16) return m;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m[r][c] = a.data[r * 4 + c];
    return m;
}

namespace {
glm::dmat4 rotateAxis(int axis, double degrees) {
    glm::dvec3 a(0.0);
    a[axis] = 1.0;
    return glm::rotate(glm::dmat4(1.0), glm::radians(degrees), a);
}
}  // namespace

bool xformOpMatrix(const std::string& opName, const Value& value, glm::dmat4& out) {
    // "xformOp:<type>[:suffix]"
    if (opName.rfind("xformOp:", 0) != 0) return false;
    std::string type = opName.substr(8);
    if (auto colon = type.find(':'); colon != std::string::npos) type = type.substr(0, colon);
    const NumArray* n = value.numbers();
    double scalar = 0.0;
    bool isScalar = value.asDouble(scalar);
    auto vec3 = [&](glm::dvec3& v) {
        if (!n || n->data.size() != 3) return false;
        v = {n->data[0], n->data[1], n->data[2]};
        return true;
    };
    glm::dvec3 v;
    if (type == "translate") {
        if (!vec3(v)) return false;
        out = glm::translate(glm::dmat4(1.0), v);
    } else if (type == "scale") {
        if (isScalar) v = glm::dvec3(scalar);
        else if (!vec3(v)) return false;
        out = glm::scale(glm::dmat4(1.0), v);
    } else if (type == "rotateX" || type == "rotateY" || type == "rotateZ") {
        if (!isScalar) return false;
        out = rotateAxis(type[6] - 'X', scalar);
    } else if (type.size() == 9 && type.rfind("rotate", 0) == 0) {
        // rotateXYZ rotates about X first, then Y, then Z: M = Rz * Ry * Rx for column vectors.
        if (!vec3(v)) return false;
        glm::dmat4 m(1.0);
        for (int i = 0; i < 3; ++i) {
            int axis = type[6 + i] - 'X';
            if (axis < 0 || axis > 2) return false;
            m = rotateAxis(axis, v[axis]) * m;
        }
        out = m;
    } else if (type == "orient") {
        if (!n || n->data.size() != 4) return false;
        // USD quaternions are written real part first.
        glm::dquat q(n->data[0], n->data[1], n->data[2], n->data[3]);
        out = glm::mat4_cast(glm::normalize(q));
    } else if (type == "transform") {
        if (!n || n->data.size() != 16) return false;
        out = matrixFromUsd(*n);
    } else {
        return false;
    }
    return true;
}

LocalTransform localTransform(const Stage& stage, const Prim& prim, std::vector<std::string>* warnings) {
    LocalTransform lt;
    const Value* order = stage.attribute(prim, "xformOpOrder");
    if (!order) return lt;
    std::vector<std::string> ops = order->asStringList();
    glm::dmat4 m(1.0);
    for (std::size_t i = 0; i < ops.size(); ++i) {
        std::string op = ops[i];
        if (op == "!resetXformStack!") {
            // Only meaningful first; anywhere else it still discards what came before.
            lt.resetsXformStack = true;
            m = glm::dmat4(1.0);
            continue;
        }
        bool invert = false;
        if (op.rfind("!invert!", 0) == 0) {
            invert = true;
            op = op.substr(8);
        }
        const Layer* layer = nullptr;
        const Value* v = stage.attribute(prim, op, nullptr, &layer);
        glm::dmat4 opm;
        if (!v || !xformOpMatrix(op, *v, opm)) {
            if (warnings)
                warnings->push_back(fmt::format("<{}>: xform op '{}' {}; ignored", prim.path.str(), op,
                                                v ? "has an unsupported type or value" : "has no value"));
            continue;
        }
        if (invert) opm = glm::inverse(opm);
        m = m * opm;  // xformOpOrder lists the outermost op first
    }
    lt.matrix = m;
    return lt;
}

glm::dmat4 worldTransform(const Stage& stage, const Prim& prim) {
    LocalTransform lt = localTransform(stage, prim);
    if (lt.resetsXformStack || prim.parent <= 0) return lt.matrix;
    return worldTransform(stage, stage.prims()[prim.parent]) * lt.matrix;
}

}  // namespace heliograph::usd
