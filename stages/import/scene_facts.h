// What import learned about a scene that the planner decides with, without loading the scene:
// kept as Import's summary (summary.json in its cache entry), written and read through one
// field list, strictly (a missing or unknown key is a damaged summary, never a default).
#pragma once

#include "formats/scene.h"
#include "pipeline/core/fields.h"
#include "stages/render/render_fields.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace heliograph::import {

// The first DomeLight of a scene.
struct DomeFacts {
    std::string name;
    std::string file;    // inputs:texture:file, resolved; empty: a dome of one colour
    std::string format;  // inputs:texture:format
    float intensity = 1.0f;
    float exposure = 0.0f;
    glm::vec3 color{1.0f};
    std::array<double, 9> rotation{1, 0, 0, 0, 1, 0, 0, 0, 1};  // row-major, dome -> world
};

struct SceneFacts {
    // The imported scene's bytes (formats/scene_codec.h) without its source path: consumers are
    // keyed by it, so a comment added to a layer, or a renamed file, re-renders nothing.
    std::string contentHash;
    std::uint64_t meshes = 0;
    std::vector<std::string> subdivide;  // meshes whose scheme is not none (OpenSubdiv runs)
    render::RenderPlan needs;            // the renderer's needs() without a key light
    std::vector<std::string> textures;   // every external texture file a material names
    scene::UpAxis upAxis = scene::UpAxis::Y;
    double metersPerUnit = 0.01;
    std::optional<DomeFacts> dome;
    std::vector<std::string> warnings;
};

SceneFacts sceneFacts(const scene::Scene& scene);

template <typename V>
void fields(V& v, DomeFacts& d) {
    v("name", d.name);
    v("file", d.file);
    v("format", d.format);
    v("intensity", d.intensity);
    v("exposure", d.exposure);
    v("color", d.color);
    v("rotation", d.rotation);
}

template <typename V>
void fields(V& v, SceneFacts& f) {
    v("content_hash", f.contentHash);
    v("meshes", f.meshes);
    v("subdivide", f.subdivide);
    v("needs", f.needs);
    v("textures", f.textures);
    v("up_axis", f.upAxis);
    v("meters_per_unit", f.metersPerUnit);
    v("dome", f.dome);
    v("warnings", f.warnings);
}

}  // namespace heliograph::import
