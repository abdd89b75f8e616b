#include "formats/scene.h"

#include <algorithm>
#include <cmath>

namespace heliograph::scene {

glm::vec3 Light::radiance() const { return color * (intensity * std::exp2(exposure)); }

float Camera::verticalFov() const {
    // USD authors focal length and aperture in the same unit (tenths of a scene unit), so the
    // ratio alone gives the angle.
    return 2.0f * std::atan(0.5f * verticalAperture / focalLength);
}

void Bounds::extend(const glm::dvec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
}

Bounds Scene::worldBounds() const {
    Bounds b;
    for (const Instance& inst : instances) {
        if (inst.mesh < 0 || inst.mesh >= static_cast<int>(meshes.size())) continue;
        for (const glm::vec3& p : meshes[inst.mesh].points)
            b.extend(glm::dvec3(inst.worldTransform * glm::dvec4(glm::dvec3(p), 1.0)));
    }
    return b;
}

}  // namespace heliograph::scene
