#include "formats/usd/xform.h"
#include "formats/usd/parser.h"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <fstream>

#include "tests/support/test_paths.h"

using namespace heliograph;
using namespace heliograph::usd;

namespace {
void expectNear(const glm::dmat4& a, const glm::dmat4& b, double eps = 1e-12) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(a[c][r], b[c][r], eps) << "column " << c << " row " << r;
}
Value tuple(std::vector<double> v) {
    NumArray a;
    a.data = std::move(v);
    a.width = static_cast<int>(a.data.size());
    a.tuple = true;
    return a;
}
glm::dmat4 op(const std::string& name, const Value& v) {
    glm::dmat4 m;
    EXPECT_TRUE(xformOpMatrix(name, v, m)) << name;
    return m;
}
const double c30 = std::cos(M_PI / 6), s30 = std::sin(M_PI / 6);
}  // namespace

TEST(usdXform, SingleOpsMatchClosedForms) {
    glm::dmat4 t = op("xformOp:translate", tuple({1, 2, 3}));
    EXPECT_EQ(t[3], glm::dvec4(1, 2, 3, 1));
    glm::dmat4 s = op("xformOp:scale", tuple({2, 3, 4}));
    EXPECT_EQ(s, glm::dmat4(glm::dvec4(2, 0, 0, 0), glm::dvec4(0, 3, 0, 0), glm::dvec4(0, 0, 4, 0), glm::dvec4(0, 0, 0, 1)));
    // rotateZ 30: x axis → (cos, sin, 0)
    glm::dmat4 rz = op("xformOp:rotateZ", Value(30.0));
    expectNear(rz, glm::dmat4(glm::dvec4(c30, s30, 0, 0), glm::dvec4(-s30, c30, 0, 0), glm::dvec4(0, 0, 1, 0), glm::dvec4(0, 0, 0, 1)));
    glm::dmat4 rx = op("xformOp:rotateX", Value(std::int64_t(90)));
    expectNear(rx, glm::dmat4(glm::dvec4(1, 0, 0, 0), glm::dvec4(0, 0, 1, 0), glm::dvec4(0, -1, 0, 0), glm::dvec4(0, 0, 0, 1)));
    glm::dmat4 ry = op("xformOp:rotateY", Value(90.0));
    glm::dvec4 x = ry * glm::dvec4(1, 0, 0, 0);
    EXPECT_NEAR(x.z, -1.0, 1e-12);
}

TEST(usdXform, EulerOrdersComposeFirstAxisFirst) {
    auto R = [](int axis, double deg) {
        glm::dvec3 a(0.0);
        a[axis] = 1;
        return glm::rotate(glm::dmat4(1.0), glm::radians(deg), a);
    };
    const char* orders[] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"};
    glm::dvec3 angles(10, 20, 30);
    for (const char* o : orders) {
        glm::dmat4 expected(1.0);
        for (int i = 0; i < 3; ++i) expected = R(o[i] - 'X', angles[o[i] - 'X']) * expected;
        expectNear(op(std::string("xformOp:rotate") + o, tuple({10, 20, 30})), expected);
    }
}

TEST(usdXform, OrientQuaternionIsRealFirst) {
    double h = std::sqrt(0.5);
    glm::dmat4 q = op("xformOp:orient", tuple({h, 0, 0, h}));  // 90° about Z
    expectNear(q, op("xformOp:rotateZ", Value(90.0)), 1e-12);
}

TEST(usdXform, TransformMatrixHasTranslationInFourthRow) {
    glm::dmat4 m = op("xformOp:transform", tuple({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1}));
    EXPECT_EQ(m * glm::dvec4(0, 0, 0, 1), glm::dvec4(5, 6, 7, 1));
    EXPECT_EQ(op("xformOp:translate:pivot", tuple({1, 1, 1}))[3], glm::dvec4(1, 1, 1, 1));
}

TEST(usdXform, OrderInvertAndReset) {
    auto dir = test::scratchDir();
    std::ofstream(dir / "x.usda") << R"(#usda 1.0
def Xform "P"
{
    double3 xformOp:translate = (10, 0, 0)
    uniform token[] xformOpOrder = ["xformOp:translate"]
    def Xform "C"
    {
        double3 xformOp:translate = (0, 1, 0)
        float xformOp:rotateZ = 90
        double3 xformOp:translate:pivot = (1, 0, 0)
        uniform token[] xformOpOrder = ["xformOp:translate", "xformOp:translate:pivot", "xformOp:rotateZ", "!invert!xformOp:translate:pivot"]
    }
    def Xform "R"
    {
        double3 xformOp:translate = (0, 0, 3)
        uniform token[] xformOpOrder = ["!resetXformStack!", "xformOp:translate"]
    }
}
)";
    auto stage = Stage::open((dir / "x.usda").string());
    const Prim* c = stage->find(SdfPath("/P/C"));
    ASSERT_TRUE(c);
    // Rotation about the pivot (1,0,0): the point (2,0,0) goes to (1,1,0), then +Y, then the parent's +10 X.
    glm::dvec4 p = worldTransform(*stage, *c) * glm::dvec4(2, 0, 0, 1);
    EXPECT_NEAR(p.x, 11, 1e-12);
    EXPECT_NEAR(p.y, 2, 1e-12);
    EXPECT_NEAR(p.z, 0, 1e-12);
    const Prim* r = stage->find(SdfPath("/P/R"));
    EXPECT_TRUE(localTransform(*stage, *r).resetsXformStack);
    EXPECT_EQ(worldTransform(*stage, *r)[3], glm::dvec4(0, 0, 3, 1));
}
