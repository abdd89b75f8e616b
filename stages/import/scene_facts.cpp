#include "stages/import/scene_facts.h"

#include "formats/scene_codec.h"
#include "formats/scene_fields.h"
#include "pipeline/core/hash.h"

#include <algorithm>

namespace heliograph::import {

SceneFacts sceneFacts(const scene::Scene& s) {
    SceneFacts f;
    scene::Scene anonymous = s;
    anonymous.sourcePath.clear();
    f.contentHash = hashBytes(scene::encodeScene(anonymous));
    f.meshes = s.meshes.size();
    for (const auto& m : s.meshes)
        if (m.subdivision.scheme != scene::SubdivisionScheme::None && !m.faceVertexCounts.empty())
            f.subdivide.push_back(m.name);
    render::RenderSettings noKey;
    noKey.keyLight = false;
    f.needs = render::needs(s, noKey);
    for (const auto& m : s.materials)
        for (const scene::TextureRef* t : scene::materialTextures(m))
            if (!t->path.empty() && t->bytes.empty() &&
                std::find(f.textures.begin(), f.textures.end(), t->path) == f.textures.end())
                f.textures.push_back(t->path);
    f.upAxis = s.upAxis;
    f.metersPerUnit = s.metersPerUnit;
    for (const auto& l : s.lights) {
        if (l.type != scene::LightType::Dome) continue;
        DomeFacts d;
        d.name = l.name;
        d.file = l.textureFile;
        d.format = l.textureFormat;
        d.intensity = l.intensity;
        d.exposure = l.exposure;
        d.color = l.color;
        // The transform's rotation alone: columns normalised, so a scaled dome turns the same.
        glm::dmat3 r(l.worldTransform);
        for (int c = 0; c < 3; ++c) r[c] = glm::length(r[c]) > 0 ? glm::normalize(r[c]) : r[c];
        for (int row = 0; row < 3; ++row)
            for (int col = 0; col < 3; ++col) d.rotation[3 * row + col] = r[col][row];
        f.dome = d;
        break;
    }
    f.warnings = s.warnings;
    // A scene is lit by its first DomeLight: any other is said to be ignored, not dropped silently.
    for (const auto& l : s.lights)
        if (l.type == scene::LightType::Dome && f.dome && l.name != f.dome->name)
            f.warnings.push_back(s.sourcePath + ": DomeLight <" + l.name + "> is ignored: a scene is lit by one "
                                 "DomeLight, its first (<" + f.dome->name + ">)");
    return f;
}

}  // namespace heliograph::import
