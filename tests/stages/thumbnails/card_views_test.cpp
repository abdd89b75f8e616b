// The six card views and the thumbnail layer (stages/thumbnails/card_views.h), against closed
// forms: a box's eight corners projected through each card camera (its own pinhole model, the
// camera's aperture and focal length, as USD's GfCamera defines the frustum) land inside the
// image and fill it along one axis, seen from outside the named face with the stage's up axis
// up; the layer parses as USDA and says what usdview reads (AssetPreviewsAPI's default image,
// the box card geometry and one texture per face) over the prim it names.
#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

#include "formats/usd/parser.h"
#include "stages/thumbnails/card_views.h"

namespace heliograph::thumbnails {
namespace {

scene::Bounds box(glm::dvec3 lo, glm::dvec3 hi) {
    scene::Bounds b;
    b.extend(lo), b.extend(hi);
    return b;
}

// Corner `i` (bit 0: x, bit 1: y, bit 2: z) projected to the film: x, y in -1..1 over the
// aperture; z: the distance in front of the camera.
glm::dvec3 project(const CardView& v, const scene::Bounds& b, int i) {
    const glm::dvec3 p((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z);
    const glm::dvec4 c = glm::inverse(v.camera.worldTransform) * glm::dvec4(p, 1.0);
    const double depth = -c.z;
    const double f = v.camera.focalLength;
    return {c.x * f / depth / (0.5 * v.camera.horizontalAperture), c.y * f / depth / (0.5 * v.camera.verticalAperture),
            depth};
}

glm::dvec3 column(const glm::dmat4& m, int i) { return glm::dvec3(m[i]); }

struct Expected {
    glm::dvec3 outward, up;
};

void expectFramed(const std::array<CardView, 6>& views, const scene::Bounds& b, const std::array<Expected, 6>& faces,
                  std::uint32_t size) {
    const glm::dvec3 half = 0.5 * (b.max - b.min);
    for (std::size_t f = 0; f < 6; ++f) {
        const CardView& v = views[f];
        SCOPED_TRACE(v.face);
        EXPECT_EQ(v.face, kCardFaces[f]);
        EXPECT_EQ(v.camera.name, cardCameraName(v.face));
        // Looking in along -outward, image up the expected axis, from outside the face.
        const glm::dmat4& m = v.camera.worldTransform;
        EXPECT_LT(glm::distance(-glm::normalize(column(m, 2)), -faces[f].outward), 1e-9);
        EXPECT_LT(glm::distance(glm::normalize(column(m, 1)), faces[f].up), 1e-9);
        EXPECT_GT(glm::dot(column(m, 3) - b.center(), faces[f].outward), 50.0 * glm::length(half));
        // Pixels keep the silhouette's aspect (right x up extents of the box), longer side `size`.
        const glm::dvec3 right = glm::cross(-faces[f].outward, faces[f].up);
        const double aspect = glm::dot(glm::abs(right), half) / glm::dot(glm::abs(faces[f].up), half);
        EXPECT_EQ(std::max(v.width, v.height), size);
        EXPECT_NEAR(double(v.width) / double(v.height), aspect, 2.0 / size + 1e-9);
        EXPECT_NEAR(v.camera.horizontalAperture / v.camera.verticalAperture, double(v.width) / v.height, 1e-5);
        // Every corner in front, between the clip planes and inside the image; the silhouette
        // fills it along one axis but for the small margin (and the 2 % of perspective).
        double extent = 0;
        for (int i = 0; i < 8; ++i) {
            const glm::dvec3 p = project(v, b, i);
            EXPECT_GT(p.z, v.camera.nearClip);
            EXPECT_LT(p.z, v.camera.farClip);
            EXPECT_LE(std::abs(p.x), 1.0) << "corner " << i;
            EXPECT_LE(std::abs(p.y), 1.0) << "corner " << i;
            extent = std::max({extent, std::abs(p.x), std::abs(p.y)});
        }
        EXPECT_GT(extent, 0.93);
    }
}

TEST(CardViews, EachCardSeesTheBoxFromOutsideItsFaceFramedToItsSilhouette) {
    const scene::Bounds b = box({-1, 0.5, 2}, {3, 2.5, 3});  // 4 x 2 x 1, off the origin
    // Y up: the side cards have +Y up; the top (YPos) is seen as a plan with the front (+Z) down.
    const std::array<Expected, 6> yUp = {{{{1, 0, 0}, {0, 1, 0}},
                                          {{-1, 0, 0}, {0, 1, 0}},
                                          {{0, 1, 0}, {0, 0, -1}},
                                          {{0, -1, 0}, {0, 0, 1}},
                                          {{0, 0, 1}, {0, 1, 0}},
                                          {{0, 0, -1}, {0, 1, 0}}}};
    expectFramed(cardViews(b, scene::UpAxis::Y, 256), b, yUp, 256);
}

TEST(CardViews, ZUpStagesKeepZUpOnTheSideCards) {
    const scene::Bounds b = box({0, 0, 0}, {1, 3, 2});
    const std::array<Expected, 6> zUp = {{{{1, 0, 0}, {0, 0, 1}},
                                          {{-1, 0, 0}, {0, 0, 1}},
                                          {{0, 1, 0}, {0, 0, 1}},
                                          {{0, -1, 0}, {0, 0, 1}},
                                          {{0, 0, 1}, {0, 1, 0}},
                                          {{0, 0, -1}, {0, -1, 0}}}};
    expectFramed(cardViews(b, scene::UpAxis::Z, 200), b, zUp, 200);
}

TEST(CardViews, RootPrimIsWhereMostInstancesLive) {
    scene::Scene s;
    for (const char* p : {"/World/a", "/World/b/c", "/Looks/x", "bad", "/World"}) {
        scene::Instance i;
        i.path = p;
        s.instances.push_back(i);
    }
    EXPECT_EQ(rootPrimOf(s), "World");
}

TEST(ThumbnailLayer, ParsesAndPointsUsdToolsAtThePictures) {
    std::array<std::string, 6> cards;
    for (std::size_t i = 0; i < 6; ++i) cards[i] = std::string("./cards/chair_") + kCardFaces[i] + ".png";
    const std::string text = thumbnailLayerUsda("../assets/chair.usda", "Chair", true, "./thumbnails/chair.png", cards);
    const auto layer = usd::parseUsda(text, "chair_thumbnail.usda");
    EXPECT_EQ(layer->defaultPrim(), "Chair");
    std::string up;
    ASSERT_NE(layer->meta("upAxis"), nullptr);
    ASSERT_TRUE(layer->meta("upAxis")->asString(up));
    EXPECT_EQ(up, "Z");
    ASSERT_NE(layer->meta("subLayers"), nullptr);
    EXPECT_EQ(layer->meta("subLayers")->asStringList(), std::vector<std::string>{"../assets/chair.usda"});

    const usd::Spec* prim = layer->spec(usd::SdfPath("/Chair"));
    ASSERT_NE(prim, nullptr);
    EXPECT_EQ(prim->specifier, usd::Specifier::Over) << "the layer adds opinions; it defines nothing";
    ASSERT_NE(prim->field("apiSchemas"), nullptr);
    ASSERT_NE(prim->field("assetInfo"), nullptr);
    EXPECT_EQ(prim->field("drawMode"), nullptr);
    EXPECT_EQ(layer->spec(usd::SdfPath("/Chair.model:drawMode")), nullptr) << "the draw mode is the user's choice";
    EXPECT_NE(text.find("prepend apiSchemas = [\"AssetPreviewsAPI\", \"GeomModelAPI\"]"), std::string::npos);
    EXPECT_NE(text.find("asset defaultImage = @./thumbnails/chair.png@"), std::string::npos) << text;

    auto attribute = [&](const std::string& name) -> std::string {
        const usd::Spec* a = layer->spec(usd::SdfPath("/Chair." + name));
        if (!a || a->specType != usd::SpecType::Attribute || !a->field("default")) return "(none)";
        std::string v;
        return a->field("default")->asString(v) ? v : "(not text)";
    };
    EXPECT_EQ(attribute("model:cardGeometry"), "box");
    for (std::size_t i = 0; i < 6; ++i)
        EXPECT_EQ(attribute(std::string("model:cardTexture") + kCardFaces[i]), cards[i]) << kCardFaces[i];
}

}  // namespace
}  // namespace heliograph::thumbnails
