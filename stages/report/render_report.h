// `heliograph report --render`: the renderer's image-based lighting against an exact reference
// (sphere_reference.h). A unit sphere of one material, seen through a USD camera of the scene, is
// rendered with --tonemap none under each environment, with the seed's shading and with the
// default, and the pixels the sphere fully covers are compared with the brute-force radiance of
// the same surface point (the primary ray through the pixel centre): single scattering for the
// seed (what its split sum approximates), with the multiple-scattering lobe for the default (its
// energy compensation). The error is the signed relative error of the summed luminance per band
// of NdotV, per roughness x metallic.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipeline/gpu/device.h"
#include "pipeline/gpu/texture_pool.h"
#include "stages/bake/baker.h"
#include "stages/bake/reference.h"

namespace heliograph::report {

inline constexpr int kNdotVBands = 5;  // [0, 0.2), [0.2, 0.4), ... [0.8, 1]

struct SphereBands {
    double roughness = 0, metallic = 0;
    bool seedShading = false;
    double error[kNdotVBands] = {};  // signed: (rendered - reference) / reference, band-summed luminance
    int pixels[kNdotVBands] = {};
    double rendered[kNdotVBands] = {}, reference[kNdotVBands] = {};  // mean luminance of the band's pixels
    double worst = 0;                                                // largest |error| over the bands
    double frameMs = 0, gpuMs = 0;                                   // the frame's wall and GPU time (warm)
};

struct RenderReportOptions {
    std::uint32_t imageSize = 96;
    std::uint32_t referenceWidth = 256;  // the environment is box-downsampled to at most this for the brute force
    std::uint32_t pixelsPerBand = 400;   // at most this many pixels of a band are compared (an even stride)
    std::vector<double> roughnesses{0.3, 0.6, 0.9};
    std::vector<double> metallics{0.0, 1.0};
    std::filesystem::path out;  // empty: no files
};

struct SphereMeasurement {
    std::vector<SphereBands> bands;
    double referenceSeconds = 0;  // the brute force's wall time
    std::size_t referenceTexels = 0;
};

// One environment: bakes it with the defaults, renders and measures every roughness x metallic
// with both shadings.
SphereMeasurement measureSphereBands(const std::shared_ptr<gpu::Device>& device,
                                     const std::shared_ptr<gpu::TexturePool>& pool, bake::Baker& baker,
                                     const bake::reference::LatLong& env, const std::string& name,
                                     const RenderReportOptions& options);

// Every environment: render_report.md and render_report.json under options.out.
nlohmann::json runRenderReport(const std::shared_ptr<gpu::Device>& device,
                               const std::shared_ptr<gpu::TexturePool>& pool, bake::Baker& baker,
                               const std::vector<std::pair<std::string, bake::reference::LatLong>>& envs,
                               const RenderReportOptions& options);

}  // namespace heliograph::report
