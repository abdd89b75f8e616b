#include "stages/thumbnails/card_views.h"

#include <fmt/format.h>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <map>

namespace heliograph::thumbnails {
namespace {

constexpr double kDistanceRadii = 100.0;
constexpr double kMargin = 1.04;  // a little air around the silhouette
constexpr float kAperture = 15.2908f;  // USD's default vertical aperture; the lens gives the angle

struct Face {
    glm::dvec3 outward;
    glm::dvec3 up;
};

// Outward normal and image up of each face, Y-up (index order of kCardFaces).
std::array<Face, 6> facesFor(scene::UpAxis axis) {
    if (axis == scene::UpAxis::Z)  // front is -Y
        return {{{{1, 0, 0}, {0, 0, 1}}, {{-1, 0, 0}, {0, 0, 1}}, {{0, 1, 0}, {0, 0, 1}}, {{0, -1, 0}, {0, 0, 1}},
                 {{0, 0, 1}, {0, 1, 0}}, {{0, 0, -1}, {0, -1, 0}}}};
    return {{{{1, 0, 0}, {0, 1, 0}}, {{-1, 0, 0}, {0, 1, 0}}, {{0, 1, 0}, {0, 0, -1}}, {{0, -1, 0}, {0, 0, 1}},
             {{0, 0, 1}, {0, 1, 0}}, {{0, 0, -1}, {0, 1, 0}}}};
}

}  // namespace

std::string cardCameraName(const std::string& face) { return "/HeliographCards/" + face; }

std::array<CardView, 6> cardViews(const scene::Bounds& b, scene::UpAxis upAxis, std::uint32_t size) {
    const glm::dvec3 lo = b.empty() ? glm::dvec3(-1) : b.min, hi = b.empty() ? glm::dvec3(1) : b.max;
    const glm::dvec3 c = 0.5 * (lo + hi), half = glm::max(0.5 * (hi - lo), glm::dvec3(1e-6));
    const double radius = glm::length(half);
    const auto faces = facesFor(upAxis);
    std::array<CardView, 6> out;
    for (std::size_t i = 0; i < 6; ++i) {
        const Face& f = faces[i];
        const glm::dvec3 right = glm::cross(-f.outward, f.up);  // the viewer's right
        // The box's silhouette seen along the face normal: its extents along right and up.
        const double halfW = kMargin * glm::dot(glm::abs(right), half);
        const double halfH = kMargin * glm::dot(glm::abs(f.up), half);
        const double distance = kDistanceRadii * radius + glm::dot(glm::abs(f.outward), half);
        const glm::dvec3 eye = c + f.outward * distance;
        CardView v;
        v.face = kCardFaces[i];
        const double aspect = halfW / halfH;
        v.width = aspect >= 1 ? size : std::max(1u, std::uint32_t(std::lround(size * aspect)));
        v.height = aspect >= 1 ? std::max(1u, std::uint32_t(std::lround(size / aspect))) : size;
        // The view angle that holds halfH at the box's near face (the silhouette's widest).
        const double nearDistance = distance - glm::dot(glm::abs(f.outward), half);
        const double fov = 2.0 * std::atan(halfH / nearDistance);
        v.camera.name = cardCameraName(v.face);
        v.camera.worldTransform = glm::inverse(glm::lookAtRH(eye, c, f.up));
        v.camera.perspective = true;
        v.camera.verticalAperture = kAperture;
        v.camera.horizontalAperture = float(kAperture * double(v.width) / double(v.height));
        v.camera.focalLength = float(kAperture / (2.0 * std::tan(0.5 * fov)));
        v.camera.nearClip = float(std::max(1e-4, distance - 2 * radius));
        v.camera.farClip = float(distance + 2 * radius);
        out[i] = v;
    }
    return out;
}

std::string rootPrimOf(const scene::Scene& s) {
    std::map<std::string, int> counts;
    for (const auto& inst : s.instances) {
        const std::string& p = inst.path;
        if (p.size() < 2 || p[0] != '/') continue;
        counts[p.substr(1, p.find('/', 1) - 1)]++;
    }
    std::string best;
    int most = 0;
    for (const auto& [name, n] : counts)
        if (n > most) best = name, most = n;
    return best;
}

std::string thumbnailLayerUsda(const std::string& assetPath, const std::string& defaultPrim, bool zUp,
                               const std::string& thumbnailFile, const std::array<std::string, 6>& cardFiles) {
    std::string out = "#usda 1.0\n(\n";
    out += fmt::format("    defaultPrim = \"{}\"\n", defaultPrim);
    out += fmt::format("    subLayers = [\n        @{}@\n    ]\n", assetPath);
    out += fmt::format("    upAxis = \"{}\"\n)\n\n", zUp ? "Z" : "Y");
    out += fmt::format("over \"{}\" (\n", defaultPrim);
    out += "    prepend apiSchemas = [\"AssetPreviewsAPI\", \"GeomModelAPI\"]\n";
    out += "    assetInfo = {\n        dictionary previews = {\n            dictionary thumbnails = {\n";
    out += "                dictionary default = {\n";
    out += fmt::format("                    asset defaultImage = @{}@\n", thumbnailFile);
    out += "                }\n            }\n        }\n    }\n)\n{\n";
    out += "    uniform token model:cardGeometry = \"box\"\n";
    for (std::size_t i = 0; i < 6; ++i)
        out += fmt::format("    asset model:cardTexture{} = @{}@\n", kCardFaces[i], cardFiles[i]);
    out += "}\n";
    return out;
}

}  // namespace heliograph::thumbnails
