#include "stages/render/view_setup.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "pipeline/core/error.h"

namespace heliograph::render {

glm::dvec3 upVector(scene::UpAxis axis) { return axis == scene::UpAxis::Z ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0); }

SceneSphere sceneSphere(const scene::Scene& scene) {
    // The world bounds of every finite cage point (non-finite ones are not drawn).
    scene::Bounds b;
    for (const scene::Instance& inst : scene.instances) {
        if (inst.mesh < 0 || inst.mesh >= int(scene.meshes.size())) continue;
        for (const glm::vec3& p : scene.meshes[inst.mesh].points) {
            const glm::dvec3 w(inst.worldTransform * glm::dvec4(glm::dvec3(p), 1.0));
            if (std::isfinite(w.x) && std::isfinite(w.y) && std::isfinite(w.z)) b.extend(w);
        }
    }
    SceneSphere s;
    if (b.empty()) return s;
    s.center = b.center();
    s.radius = std::max(0.5 * glm::length(b.max - b.min), 1e-6);
    return s;
}

namespace {

// A right-handed eye-to-world frame at `eye` looking at `target` with `up` roughly up.
glm::dmat4 lookAtFrame(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up) {
    return glm::inverse(glm::lookAtRH(eye, target, up));
}

}  // namespace

SceneCameras sceneCameras(const scene::Scene& scene) { return {scene.cameras, scene.upAxis, scene.sourcePath}; }

BaseCamera chooseCamera(const scene::Scene& scene, const RenderSettings& settings, const SceneSphere& sphere) {
    return chooseCamera(sceneCameras(scene), settings, sphere);
}

BaseCamera chooseCamera(const SceneCameras& scene, const RenderSettings& settings, const SceneSphere& sphere) {
    BaseCamera c;
    const scene::Camera* chosen = nullptr;
    if (!settings.camera.empty()) {
        for (const auto& cam : scene.cameras)
            if (cam.name == settings.camera) chosen = &cam;
        if (!chosen) {
            std::string names;
            for (const auto& cam : scene.cameras) names += (names.empty() ? "" : ", ") + cam.name;
            throw InputError(scene.sourcePath, "--camera " + settings.camera + " names no camera in the scene" +
                                                   (names.empty() ? " (it has none)" : " (cameras: " + names + ")"));
        }
    } else if (scene.cameras.size() == 1) {
        chosen = &scene.cameras.front();
    }
    const double aspect = double(settings.width) / double(std::max(1u, settings.height));
    if (chosen) {
        c.eyeToWorld = chosen->worldTransform;
        // Remove scale and shear so the view matrix stays a rigid motion.
        for (int i = 0; i < 3; ++i) c.eyeToWorld[i] = glm::dvec4(glm::normalize(glm::dvec3(c.eyeToWorld[i])), 0.0);
        c.verticalFov = chosen->perspective ? chosen->verticalFov() : 0.5;
        c.nearClip = chosen->nearClip;
        c.farClip = chosen->farClip;
        c.fromScene = true;
        c.name = chosen->name;
        return c;
    }
    const glm::dvec3 up = upVector(scene.upAxis);
    // Front: +Z for Y-up (glTF's front), -Y for Z-up (USD's front view).
    const glm::dvec3 front = scene.upAxis == scene::UpAxis::Z ? glm::dvec3(0, -1, 0) : glm::dvec3(0, 0, 1);
    const double elevation = glm::radians(20.0);
    c.verticalFov = glm::radians(30.0);
    const double hfov = 2.0 * std::atan(std::tan(0.5 * c.verticalFov) * aspect);
    const double fov = std::min(c.verticalFov, hfov);
    const double distance = 1.1 * sphere.radius / std::sin(0.5 * fov);
    glm::dvec3 dir = std::cos(elevation) * front + std::sin(elevation) * up;
    c.eyeToWorld = lookAtFrame(sphere.center + distance * dir, sphere.center, up);
    c.nearClip = std::max(distance - 2.0 * sphere.radius, distance * 1e-3);
    c.farClip = distance + 2.0 * sphere.radius;
    return c;
}

glm::dmat4 spinAbout(const glm::dvec3& up, const glm::dvec3& center, double degrees) {
    glm::dmat4 m = glm::translate(glm::dmat4(1.0), center);
    m = glm::rotate(m, glm::radians(degrees), up);
    return glm::translate(m, -center);
}

double turntableDegrees(std::uint32_t index, std::uint32_t frames) {
    if (frames == 0) return 0.0;
    return 360.0 * double(index % frames) / double(frames);
}

ViewSetup frameView(const BaseCamera& base, const SceneSphere& sphere, const glm::dvec3& up, double cameraDegrees,
                    double aspect) {
    ViewSetup v;
    glm::dmat4 eyeToWorld = spinAbout(up, sphere.center, cameraDegrees) * base.eyeToWorld;
    v.view = glm::inverse(eyeToWorld);
    v.eye = glm::dvec3(eyeToWorld[3]);
    // Depth range from the sphere (a scene camera's far clip of 1e6 would waste depth precision).
    double centerDepth = -(v.view * glm::dvec4(sphere.center, 1.0)).z;
    double nearP = std::max(centerDepth - 1.05 * sphere.radius, 1e-4 * sphere.radius);
    double farP = std::max(centerDepth + 1.05 * sphere.radius, nearP * 2.0);
    v.proj = glm::perspectiveRH_ZO(base.verticalFov, aspect, nearP, farP);
    return v;
}

glm::dvec3 keyLightDirection(const BaseCamera& base, const glm::dvec3& up) {
    glm::dvec3 toCamera = glm::dvec3(base.eyeToWorld[2]);  // eye +Z points back towards the viewer
    glm::dvec3 horizontal = toCamera - up * glm::dot(toCamera, up);
    if (glm::length(horizontal) < 1e-6) horizontal = glm::abs(up.y) > 0.5 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, -1, 0);
    horizontal = glm::normalize(horizontal);
    glm::dvec3 right = glm::normalize(glm::cross(up, horizontal));  // the viewer's right
    // Rotate the camera direction 45 degrees towards the viewer's left, then lift 50 degrees.
    double az = glm::radians(45.0), el = glm::radians(50.0);
    glm::dvec3 h = std::cos(az) * horizontal - std::sin(az) * right;
    return glm::normalize(std::cos(el) * h + std::sin(el) * up);
}

glm::dmat4 shadowViewProj(const glm::dvec3& toLight, const SceneSphere& sphere, const glm::dvec3& up) {
    glm::dvec3 l = glm::normalize(toLight);
    glm::dvec3 u = up;
    if (std::abs(glm::dot(l, u)) > 0.99) u = std::abs(l.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 0, 1);
    double r = sphere.radius * 1.02;
    glm::dmat4 view = glm::lookAtRH(sphere.center + l * (2.0 * r), sphere.center, u);
    glm::dmat4 proj = glm::orthoRH_ZO(-r, r, -r, r, r * 0.5, r * 3.5);
    return proj * view;
}

}  // namespace heliograph::render
