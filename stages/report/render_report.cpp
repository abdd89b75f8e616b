#include "stages/report/render_report.h"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <numbers>

#include "pipeline/core/atomic_file.h"
#include "stages/render/turntable.h"
#include "stages/render/view_setup.h"
#include "stages/report/sphere_reference.h"

namespace heliograph::report {

namespace {

// A UV sphere of radius 1 at the origin with exact vertex normals; fine enough that the facets
// sit within 1e-4 of the sphere the reference intersects.
scene::Mesh unitSphere(int segments = 192, int rings = 96) {
    scene::Mesh m;
    m.name = "/sphere";
    m.subdivision.scheme = scene::SubdivisionScheme::None;
    for (int r = 0; r <= rings; ++r) {
        const double theta = std::numbers::pi * r / rings;
        for (int s = 0; s <= segments; ++s) {
            const double phi = 2.0 * std::numbers::pi * s / segments;
            glm::dvec3 n(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
            m.points.push_back(glm::vec3(n));
            m.normals.values.push_back(glm::vec3(n));
        }
    }
    auto idx = [&](int r, int s) { return r * (segments + 1) + s; };
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            m.faceVertexCounts.push_back(4);
            for (int i : {idx(r, s), idx(r + 1, s), idx(r + 1, s + 1), idx(r, s + 1)}) m.faceVertexIndices.push_back(i);
        }
    m.normals.interpolation = scene::Interpolation::Vertex;
    return m;
}

// The sphere and a USD camera 4 units out on +Z looking at it (a 50 mm lens on 36 mm film).
scene::Scene sphereScene(const SphereMaterial& sm) {
    scene::Scene s;
    s.sourcePath = "render_report.usda";
    scene::Material m;
    m.name = "/material";
    m.baseColorFactor = glm::vec4(glm::vec3(sm.baseColor), 1.0f);
    m.metallicFactor = float(sm.metallic);
    m.roughnessFactor = float(sm.roughness);
    s.materials.push_back(m);
    scene::Mesh mesh = unitSphere();
    mesh.material = 0;
    s.meshes.push_back(std::move(mesh));
    scene::Instance inst;
    inst.path = "/sphere";
    inst.mesh = 0;
    s.instances.push_back(inst);
    scene::Camera cam;
    cam.name = "/camera";
    cam.worldTransform = glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, 4));
    cam.horizontalAperture = cam.verticalAperture = 36.0f;
    cam.nearClip = 0.1f;
    s.cameras.push_back(cam);
    return s;
}

SphereMaterial sphereMaterial(double metallic, double roughness) {
    SphereMaterial sm;
    sm.metallic = metallic;
    sm.roughness = roughness;
    sm.baseColor = metallic > 0.5 ? glm::dvec3(1.0, 0.766, 0.336) : glm::dvec3(0.8);  // gold, grey
    return sm;
}

render::RenderSettings sphereSettings(std::uint32_t size) {
    render::RenderSettings rs;
    rs.width = rs.height = size;
    rs.frames = 1;
    rs.keyLight = false;
    rs.tonemap = render::RenderSettings::Tonemap::None;
    rs.background = render::RenderSettings::Background::Transparent;  // alpha = coverage
    return rs;
}

double luminance(const glm::dvec3& c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

// A compared pixel: where its centre's primary ray meets the sphere.
struct SpherePixel {
    std::size_t index = 0;
    glm::dvec3 n{0.0}, v{0.0};
    int band = 0;
};

// The pixels the sphere covers fully (coverage from a rendered frame), at most `perBand` of each
// NdotV band by an even stride. The rays come from the renderer's own camera choice.
std::vector<SpherePixel> spherePixels(const scene::Scene& scene, const render::RenderSettings& rs,
                                      const render::RenderedFrame& f, std::uint32_t perBand) {
    auto sphere = render::sceneSphere(scene);
    auto view = render::frameView(render::chooseCamera(scene, rs, sphere), sphere, glm::dvec3(0, 1, 0), 0.0, 1.0);
    const glm::dmat4 clipToWorld = glm::inverse(view.proj * view.view);
    std::vector<SpherePixel> bands[kNdotVBands];
    for (std::uint32_t y = 0; y < f.height; ++y)
        for (std::uint32_t x = 0; x < f.width; ++x) {
            SpherePixel p;
            p.index = std::size_t(y) * f.width + x;
            if (f.linearRgba[p.index * 4 + 3] < 1.0f) continue;  // silhouette pixels mix in the background
            glm::dvec2 ndc((x + 0.5) / f.width * 2 - 1,
                           1 - (y + 0.5) / f.height * 2);  // row 0 = top = +y (flipped viewport)
            glm::dvec4 a = clipToWorld * glm::dvec4(ndc, 0, 1), c = clipToWorld * glm::dvec4(ndc, 1, 1);
            glm::dvec3 o = glm::dvec3(a) / a.w, d = glm::normalize(glm::dvec3(c) / c.w - o), hit;
            if (!hitUnitSphere(o, d, hit)) continue;
            p.n = glm::normalize(hit);
            p.v = -d;
            p.band = std::clamp(int(glm::dot(p.n, p.v) * kNdotVBands), 0, kNdotVBands - 1);
            bands[p.band].push_back(p);
        }
    std::vector<SpherePixel> out;
    for (const auto& b : bands) {
        const std::size_t stride = (b.size() + perBand - 1) / std::max<std::size_t>(perBand, 1);
        for (std::size_t i = 0; i < b.size(); i += std::max<std::size_t>(stride, 1)) out.push_back(b[i]);
    }
    return out;
}

SphereBands compare(const render::RenderedFrame& f, const std::vector<SpherePixel>& pixels,
                    const std::vector<SurfaceSums>& sums, const SphereReference& ref, std::size_t lobe,
                    const SphereMaterial& sm, bool seed) {
    SphereBands b;
    b.roughness = sm.roughness;
    b.metallic = sm.metallic;
    b.seedShading = seed;
    b.frameMs = f.wallMs;
    b.gpuMs = f.gpuMs;
    double got[kNdotVBands] = {}, want[kNdotVBands] = {};
    for (std::size_t i = 0; i < pixels.size(); ++i) {
        const SpherePixel& p = pixels[i];
        const float* c = &f.linearRgba[p.index * 4];
        got[p.band] += luminance({c[0], c[1], c[2]});
        want[p.band] += luminance(ref.radiance(sums[i], lobe, glm::dot(p.n, p.v), sm, !seed));
        ++b.pixels[p.band];
    }
    for (int k = 0; k < kNdotVBands; ++k) {
        b.error[k] = want[k] > 0 ? got[k] / want[k] - 1.0 : 0.0;
        if (b.pixels[k] > 0) b.rendered[k] = got[k] / b.pixels[k], b.reference[k] = want[k] / b.pixels[k];
        if (b.pixels[k] > 0) b.worst = std::max(b.worst, std::abs(b.error[k]));
    }
    return b;
}

}  // namespace

SphereMeasurement measureSphereBands(const std::shared_ptr<gpu::Device>& device,
                                     const std::shared_ptr<gpu::TexturePool>& pool, bake::Baker& baker,
                                     const bake::reference::LatLong& env, const std::string& name,
                                     const RenderReportOptions& options) {
    bake::BakeSettings bs;
    auto lut = baker.bakeBrdfLut(bs, nullptr);
    EnvironmentPtr baked = baker.bakeLatLong(env.rgba.data(), env.width, env.height, bs, lut, name).environment;
    const render::RenderSettings base = sphereSettings(options.imageSize);

    // Coverage (the same for every material) from one frame, then the reference at those pixels.
    // One renderer for every material (setScene replaces the scene; the pipelines stay).
    render::TurntableRenderer r(device, pool);
    std::vector<SpherePixel> pixels;
    {
        scene::Scene scene = sphereScene(sphereMaterial(1.0, 0.5));
        r.setScene(scene, base);
        pixels = spherePixels(scene, base, r.renderFrame(0, base, baked), options.pixelsPerBand);
    }
    SphereMeasurement out;
    auto start = std::chrono::steady_clock::now();
    SphereReference ref(env, options.referenceWidth, options.roughnesses);
    std::vector<SurfaceSums> sums(pixels.size());
    tbb::parallel_for(std::size_t(0), pixels.size(),
                      [&](std::size_t i) { sums[i] = ref.surfaceSums(pixels[i].n, pixels[i].v); });
    out.referenceSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.referenceTexels = ref.texels();

    for (double metallic : options.metallics)
        for (std::size_t lobe = 0; lobe < options.roughnesses.size(); ++lobe) {
            const SphereMaterial sm = sphereMaterial(metallic, options.roughnesses[lobe]);
            r.setScene(sphereScene(sm), base);
            for (bool seed : {true, false}) {
                render::RenderSettings rs = base;
                rs.energyCompensation = !seed;  // a frame constant: same pipelines
                r.renderFrame(0, rs, baked);    // warm-up, so the timed frame is a steady one
                out.bands.push_back(compare(r.renderFrame(0, rs, baked), pixels, sums, ref, lobe, sm, seed));
            }
        }
    return out;
}

nlohmann::json runRenderReport(const std::shared_ptr<gpu::Device>& device,
                               const std::shared_ptr<gpu::TexturePool>& pool, bake::Baker& baker,
                               const std::vector<std::pair<std::string, bake::reference::LatLong>>& envs,
                               const RenderReportOptions& options) {
    nlohmann::json doc = {
        {"reference", fmt::format("brute force over every texel of the environment (box-downsampled "
                                  "to at most {} wide): GGX, height-correlated Smith, Schlick; single "
                                  "scattering for --shading seed, plus Kulla-Conty 2017 multiple "
                                  "scattering for the default",
                                  options.referenceWidth)},
        {"image_size", options.imageSize},
        {"environments", nlohmann::json::array()}};
    std::string md = fmt::format(
        "# Renderer IBL error against an exact sphere reference\n\n"
        "Signed relative error of the summed luminance per NdotV band (the pixels a unit sphere covers "
        "fully, {0}x{0}, --tonemap none, at most {1} pixels a band). Seed: `--shading seed` against single "
        "scattering; default: against single + multiple scattering. Gold (1, 0.766, 0.336) metal, grey 0.8 "
        "dielectric.\n",
        options.imageSize, options.pixelsPerBand);
    for (const auto& [name, env] : envs) {
        SphereMeasurement m = measureSphereBands(device, pool, baker, env, name, options);
        nlohmann::json rows = nlohmann::json::array();
        md += fmt::format(
            "\n## {}\n\nReference: {} texels, {:.1f} s.\n\n| shading | metallic | roughness | NdotV "
            "0-0.2 | 0.2-0.4 | 0.4-0.6 | 0.6-0.8 | 0.8-1 | worst | frame ms (GPU) |\n"
            "|---|---|---|---|---|---|---|---|---|---|\n",
            name, m.referenceTexels, m.referenceSeconds);
        for (const SphereBands& b : m.bands) {
            rows.push_back({{"shading", b.seedShading ? "seed" : "default"},
                            {"metallic", b.metallic},
                            {"roughness", b.roughness},
                            {"band_error", std::vector<double>(b.error, b.error + kNdotVBands)},
                            {"band_pixels", std::vector<int>(b.pixels, b.pixels + kNdotVBands)},
                            {"worst", b.worst},
                            {"frame_ms", b.frameMs},
                            {"gpu_ms", b.gpuMs}});
            md += fmt::format("| {} | {} | {} |", b.seedShading ? "seed" : "default", b.metallic, b.roughness);
            for (int k = 0; k < kNdotVBands; ++k) md += fmt::format(" {:+.1f} % |", 100 * b.error[k]);
            md += fmt::format(" {:.1f} % | {:.1f} ({:.1f}) |\n", 100 * b.worst, b.frameMs, b.gpuMs);
        }
        doc["environments"].push_back({{"name", name},
                                       {"reference_seconds", m.referenceSeconds},
                                       {"reference_texels", m.referenceTexels},
                                       {"spheres", rows}});
    }
    if (!options.out.empty()) {
        std::filesystem::create_directories(options.out);
        writeFileAtomic(options.out / "render_report.md", md);
        writeFileAtomic(options.out / "render_report.json", doc.dump(2));
    }
    return doc;
}

}  // namespace heliograph::report
