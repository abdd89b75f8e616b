// Cameras, framing and the turntable's motion: which camera looks at the scene, how frame i of
// n turns (camera, object or environment about the stage's up axis), where the key light sits
// and what box its shadow map covers.
#pragma once

#include <glm/glm.hpp>

#include <string>
#include <vector>

#include "formats/scene.h"
#include "stages/render/turntable.h"

namespace heliograph::render {

struct ViewSetup {
    glm::dmat4 view{1.0};  // world -> eye (looking down -Z, +Y up)
    glm::dmat4 proj{1.0};  // eye -> Vulkan clip (depth 0..1; y flipped by a negative viewport)
    glm::dvec3 eye{0.0};
};

// The stage's up axis as a unit vector.
glm::dvec3 upVector(scene::UpAxis axis);

// Bounds of what is drawn, and its bounding sphere (the turntable turns inside that sphere,
// so anything fitted to it holds for every frame).
struct SceneSphere {
    glm::dvec3 center{0.0};
    double radius = 1.0;
};
SceneSphere sceneSphere(const scene::Scene& scene);

// The camera frame 0 uses: the scene's camera when `settings.camera` names one (InputError if
// no camera has that name) or when there is exactly one; otherwise framed from the bounds: the
// whole bounding sphere in view with a 10% margin, seen from the front and 20 degrees above.
// Returns the camera's eye-to-world transform and its vertical field of view.
struct BaseCamera {
    glm::dmat4 eyeToWorld{1.0};
    double verticalFov = 0.5;
    double nearClip = 0.01, farClip = 100.0;
    bool fromScene = false;
    std::string name;
};
// What chooseCamera reads of a scene (kept by the renderer between frames).
struct SceneCameras {
    std::vector<scene::Camera> cameras;
    scene::UpAxis upAxis = scene::UpAxis::Y;
    std::string sourcePath;  // named by the error for a --camera that names none
};
SceneCameras sceneCameras(const scene::Scene& scene);
BaseCamera chooseCamera(const SceneCameras& scene, const RenderSettings& settings, const SceneSphere& sphere);
BaseCamera chooseCamera(const scene::Scene& scene, const RenderSettings& settings, const SceneSphere& sphere);

// Rotation by `degrees` about the up axis through `center`.
glm::dmat4 spinAbout(const glm::dvec3& up, const glm::dvec3& center, double degrees);

// The turntable angle of frame i of n: 360 (i mod n) / n, so frame n is frame 0 exactly.
double turntableDegrees(std::uint32_t index, std::uint32_t frames);

// The view of a frame: the base camera, orbited when spinning the camera; near and far planes
// fitted to the bounding sphere.
ViewSetup frameView(const BaseCamera& base, const SceneSphere& sphere, const glm::dvec3& up, double cameraDegrees,
                    double aspect);

// Direction towards the added key light: 45 degrees to the left of the base camera, 50 above.
glm::dvec3 keyLightDirection(const BaseCamera& base, const glm::dvec3& up);

// Orthographic light view-projection covering the bounding sphere, looking along -toLight.
glm::dmat4 shadowViewProj(const glm::dvec3& toLight, const SceneSphere& sphere, const glm::dvec3& up);

}  // namespace heliograph::render
