// glTF 2.0 → scene::Scene. tinygltf parses the JSON and the glb container; everything it hands
// back (indices into arrays, accessor ranges, node graphs) is checked here before use.
#include "formats/gltf/gltf_import.h"

#include "formats/gltf/gltf_detail.h"
#include "pipeline/core/error.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

namespace heliograph::gltf {

namespace detail {

void fail(const Context& ctx, const std::string& what) { throw InputError(ctx.file.string(), what); }

void warn(const Context& ctx, const std::string& what) { ctx.scene->warnings.push_back(ctx.file.string() + ": " + what); }

}  // namespace detail

namespace {

using detail::Context;
using detail::fail;
using detail::warn;

// ---- Loading ---------------------------------------------------------------------------------

struct ImageCapture {
    const tinygltf::Model* model = nullptr;
    std::map<int, std::vector<std::uint8_t>>* embedded = nullptr;
};

// tinygltf hands every image's encoded bytes to this callback. We keep embedded ones (glb
// buffer views, data URIs) as bytes and external ones as paths, and decode nothing: the renderer
// owns decoding. tinygltf does not check an image's buffer view against its buffer, so we do.
bool captureImage(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int,
                  const unsigned char* bytes, int size, void* user) {
    auto* cap = static_cast<ImageCapture*>(user);
    if (!image->uri.empty()) return true;  // external file: referenced by path
    if (image->bufferView >= 0) {
        const tinygltf::Model& m = *cap->model;
        const auto& view = m.bufferViews.at(static_cast<std::size_t>(image->bufferView));  // tinygltf checked the index
        const auto& buffer = m.buffers.at(static_cast<std::size_t>(view.buffer));
        if (static_cast<unsigned __int128>(view.byteOffset) + view.byteLength > buffer.data.size()) {
            if (err) *err += "image[" + std::to_string(index) + "] bufferView runs past its buffer\n";
            return false;
        }
    }
    if (size < 0 || (size > 0 && !bytes)) return false;
    (*cap->embedded)[index].assign(bytes, bytes + size);
    return true;
}

bool isBinary(const Context& ctx) {
    std::string ext = ctx.file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext == ".glb") return true;
    if (ext == ".gltf") return false;
    char magic[4] = {};
    if (ctx.memory) std::memcpy(magic, ctx.memory->data(), std::min<std::size_t>(4, ctx.memory->size()));
    else std::ifstream(ctx.file, std::ios::binary).read(magic, 4);
    return std::memcmp(magic, "glTF", 4) == 0;
}

std::string firstLines(const std::string& s) {
    std::string out = s;
    while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
    std::replace(out.begin(), out.end(), '\n', ';');
    return out;
}

std::vector<unsigned char> readFile(const Context& ctx) {
    if (ctx.memory) {
        if (ctx.memory->size() > 0xFFFFFFFFull) fail(ctx, "glb files are limited to 4 GiB");
        return {ctx.memory->begin(), ctx.memory->end()};
    }
    std::ifstream in(ctx.file, std::ios::binary | std::ios::ate);
    if (!in) fail(ctx, "cannot open the file");
    const std::streamoff size = in.tellg();
    if (size < 0 || static_cast<std::uint64_t>(size) > 0xFFFFFFFFull) fail(ctx, "glb files are limited to 4 GiB");
    std::vector<unsigned char> bytes(static_cast<std::size_t>(size));
    in.seekg(0);
    if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), size)) fail(ctx, "cannot read the file");
    return bytes;
}

// The glb container, checked before tinygltf sees it: tinygltf 2.7 compares the BIN chunk's
// length with the file without its 8-byte chunk header, so a crafted length reads past the end.
void checkGlbContainer(const Context& ctx, const std::vector<unsigned char>& b) {
    auto u32 = [&](std::size_t at) {
        return std::uint32_t(b[at]) | std::uint32_t(b[at + 1]) << 8 | std::uint32_t(b[at + 2]) << 16 | std::uint32_t(b[at + 3]) << 24;
    };
    if (b.size() < 20) fail(ctx, "glb is truncated (" + std::to_string(b.size()) + " bytes)");
    if (std::memcmp(b.data(), "glTF", 4) != 0) fail(ctx, "not a glb file (bad magic)");
    if (u32(4) != 2) fail(ctx, "glb version " + std::to_string(u32(4)) + " is not 2");
    const std::uint64_t length = u32(8);
    if (length > b.size()) fail(ctx, "glb header says " + std::to_string(length) + " bytes, the file has " + std::to_string(b.size()));
    std::uint64_t at = 12;
    for (int chunk = 0; at < length; ++chunk) {
        if (at + 8 > length) fail(ctx, "glb chunk " + std::to_string(chunk) + " header is truncated");
        const std::uint64_t chunkLength = u32(static_cast<std::size_t>(at));
        if (at + 8 + chunkLength > length)
            fail(ctx, "glb chunk " + std::to_string(chunk) + " length " + std::to_string(chunkLength) + " runs past the file");
        at += 8 + chunkLength;
    }
}

// tinygltf reads external buffers and images through this: a uri such as "../../etc/passwd" that
// resolves outside the asset root is refused before any byte is read.
struct RootedFs {
    const Context* ctx;
    std::string refused;  // the first path refused, for the error message
};

std::string rootsText(const std::vector<std::filesystem::path>& roots) {
    std::string s;
    for (const auto& r : roots) s += (s.empty() ? "" : ", ") + std::filesystem::absolute(r).lexically_normal().string();
    return s;
}

bool readInsideRoot(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
    auto* fs = static_cast<RootedFs*>(user);
    if (fs->ctx->memory) {
        if (err) *err = "'" + path + "' is not available: the file was given in memory";
        return false;
    }
    if (!fs->ctx->allowOutsideRoot) {
        std::filesystem::path p = std::filesystem::weakly_canonical(path);
        bool inside = false;
        for (const auto& r : fs->ctx->assetRoots) {
            auto rel = p.lexically_relative(std::filesystem::weakly_canonical(r));
            inside = inside || (!rel.empty() && *rel.begin() != "..");
        }
        if (!inside) {
            if (fs->refused.empty()) fs->refused = path;
            if (err) *err = "'" + path + "' is outside the asset root";
            return false;
        }
    }
    return tinygltf::ReadWholeFile(out, err, path, nullptr);
}

// glTF 2.0, "Specifying Extensions": a loader refuses an asset whose extensionsRequired names an
// extension it does not support; one it merely uses and we do not is ignored, and said so.
// NEAREST sampler filters are rendered with linear filtering, and said so.
void checkExtensions(const Context& ctx, const tinygltf::Model& model) {
    static const std::set<std::string> supported = {"KHR_lights_punctual", "KHR_texture_transform",
                                                    "KHR_materials_emissive_strength", "KHR_materials_ior",
                                                    "KHR_mesh_quantization"};
    // Texture formats we read through their fallback image, when the asset gives one.
    static const std::set<std::string> withFallback = {"KHR_texture_basisu", "EXT_texture_webp", "EXT_texture_avif",
                                                       "MSFT_texture_dds"};
    for (const auto& e : model.extensionsRequired)
        if (!supported.count(e))
            fail(ctx, "requires the extension " + e + ", which Heliograph does not support");
    for (const auto& e : model.extensionsUsed)
        if (!supported.count(e))
            warn(ctx, "extension " + e + (withFallback.count(e) ? " is not supported: its fallback image is used"
                                                                : " is not supported: ignored"));
    for (std::size_t i = 0; i < model.samplers.size(); ++i) {
        const auto& s = model.samplers[i];
        constexpr int kNearest = 9728, kNearestMipmapNearest = 9984, kNearestMipmapLinear = 9986;
        if (s.magFilter == kNearest || s.minFilter == kNearest || s.minFilter == kNearestMipmapNearest ||
            s.minFilter == kNearestMipmapLinear)
            warn(ctx, "sampler " + std::to_string(i) + " asks for NEAREST filtering: rendered with linear filtering");
    }
}

void load(Context& ctx, tinygltf::Model& model) {
    std::error_code ec;
    if (!ctx.memory && !std::filesystem::is_regular_file(ctx.file, ec)) fail(ctx, "no such file");
    tinygltf::TinyGLTF loader;
    RootedFs rooted{&ctx, {}};
    loader.SetFsCallbacks({&tinygltf::FileExists, &tinygltf::ExpandFilePath, &readInsideRoot, &tinygltf::WriteWholeFile,
                           &rooted});
    ImageCapture cap{&model, &ctx.embeddedImages};
    loader.SetImageLoader(captureImage, &cap);
    std::string err, warnText;
    bool ok = false;
    try {
        if (isBinary(ctx)) {
            const std::vector<unsigned char> bytes = readFile(ctx);
            checkGlbContainer(ctx, bytes);
            std::string base = ctx.file.parent_path().string();
            if (base.empty()) base = ".";
            ok = loader.LoadBinaryFromMemory(&model, &err, &warnText, bytes.data(), static_cast<unsigned int>(bytes.size()), base);
        } else if (ctx.memory) {
            std::string base = ctx.file.parent_path().string();
            ok = loader.LoadASCIIFromString(&model, &err, &warnText, reinterpret_cast<const char*>(ctx.memory->data()),
                                            static_cast<unsigned int>(ctx.memory->size()), base.empty() ? "." : base);
        } else {
            ok = loader.LoadASCIIFromFile(&model, &err, &warnText, ctx.file.string());
        }
    } catch (const InputError&) {
        throw;
    } catch (const std::exception& e) {
        fail(ctx, std::string("not a readable glTF file: ") + e.what());
    }
    if (!rooted.refused.empty())
        fail(ctx, "'" + rooted.refused + "' is outside the asset root " + rootsText(ctx.assetRoots) +
                      " (--asset-root DIR widens the root; --allow-outside-root reads it anyway)");
    if (!ok) fail(ctx, "not a readable glTF file: " + firstLines(err.empty() ? warnText : err));
    std::istringstream lines(warnText);
    for (std::string line; std::getline(lines, line);)
        if (!line.empty()) warn(ctx, line);
    checkExtensions(ctx, model);
}

// ---- Meshes ----------------------------------------------------------------------------------

int findAttribute(const tinygltf::Primitive& p, const char* name) {
    auto it = p.attributes.find(name);
    return it == p.attributes.end() ? -1 : it->second;
}

// Triangle list of a primitive in glTF's counter-clockwise order; strips and fans unrolled.
std::vector<int> triangles(const Context& ctx, const tinygltf::Primitive& prim, std::size_t vertexCount,
                           const std::string& what) {
    std::vector<std::uint32_t> idx;
    if (prim.indices >= 0) {
        idx = detail::readIndices(ctx, prim.indices, what + " indices");
        for (std::size_t i = 0; i < idx.size(); ++i)
            if (idx[i] >= vertexCount)
                fail(ctx, what + ": index " + std::to_string(idx[i]) + " at " + std::to_string(i) + " is past the " +
                              std::to_string(vertexCount) + " vertices");
    } else {
        idx.resize(vertexCount);
        for (std::size_t i = 0; i < vertexCount; ++i) idx[i] = static_cast<std::uint32_t>(i);
    }
    std::vector<int> out;
    const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    auto emit = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, bool dropDegenerate) {
        if (dropDegenerate && (a == b || b == c || a == c)) return;  // strip restarts
        out.push_back(static_cast<int>(a));
        out.push_back(static_cast<int>(b));
        out.push_back(static_cast<int>(c));
    };
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        if (idx.size() % 3 != 0) warn(ctx, what + ": " + std::to_string(idx.size()) + " indices is not a whole number of triangles; the rest is dropped");
        out.reserve(idx.size());
        for (std::size_t i = 0; i + 2 < idx.size(); i += 3) emit(idx[i], idx[i + 1], idx[i + 2], false);
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        for (std::size_t i = 0; i + 2 < idx.size(); ++i) {
            // Odd triangles swap their first two vertices so every triangle keeps the strip's winding.
            if (i % 2 == 0)
                emit(idx[i], idx[i + 1], idx[i + 2], true);
            else
                emit(idx[i + 1], idx[i], idx[i + 2], true);
        }
    } else if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
        for (std::size_t i = 1; i + 1 < idx.size(); ++i) emit(idx[0], idx[i], idx[i + 1], true);
    }
    return out;
}

// One primitive → one triangle cage, or -1 when it is skipped (points, lines, no POSITION).
int importPrimitive(Context& ctx, int meshIndex, int primIndex, int& defaultMaterial) {
    const tinygltf::Primitive& prim = ctx.model->meshes[meshIndex].primitives[primIndex];
    const std::string name = "mesh[" + std::to_string(meshIndex) + "]/primitive[" + std::to_string(primIndex) + "]";
    const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) {
        if (mode >= TINYGLTF_MODE_POINTS && mode <= TINYGLTF_MODE_LINE_STRIP)
            warn(ctx, name + ": points and lines are not drawn; primitive skipped");
        else
            fail(ctx, name + ": unknown primitive mode " + std::to_string(mode));
        return -1;
    }
    const int posIndex = findAttribute(prim, "POSITION");
    if (posIndex < 0) {
        warn(ctx, name + ": no POSITION; primitive skipped");
        return -1;
    }
    constexpr int F = TINYGLTF_COMPONENT_TYPE_FLOAT, UB = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                  US = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, B = TINYGLTF_COMPONENT_TYPE_BYTE,
                  S = TINYGLTF_COMPONENT_TYPE_SHORT;
    scene::Mesh mesh;
    mesh.name = name;
    mesh.subdivision.scheme = scene::SubdivisionScheme::None;
    int comps = 0;
    // KHR_mesh_quantization allows integer positions, normals and tangents; plain glTF is float.
    const std::vector<float> pos = detail::readFloats(ctx, posIndex, {TINYGLTF_TYPE_VEC3}, {F, B, UB, S, US}, false, name + " POSITION", &comps);
    const std::size_t n = pos.size() / 3;
    mesh.points.resize(n);
    for (std::size_t i = 0; i < n; ++i) mesh.points[i] = glm::vec3(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]);

    auto attribute = [&](const char* attr, const std::vector<int>& types, const std::vector<int>& cts, bool forceNorm) {
        const int a = findAttribute(prim, attr);
        if (a < 0) return std::vector<float>{};
        std::vector<float> v = detail::readFloats(ctx, a, types, cts, forceNorm, name + " " + attr, &comps);
        if (v.size() / comps != n)
            fail(ctx, name + ": " + attr + " has " + std::to_string(v.size() / comps) + " elements, POSITION has " + std::to_string(n));
        return v;
    };
    const std::vector<float> nrm = attribute("NORMAL", {TINYGLTF_TYPE_VEC3}, {F, B, S}, false);
    for (std::size_t i = 0; i * 3 < nrm.size(); ++i) mesh.normals.values.push_back({nrm[3 * i], nrm[3 * i + 1], nrm[3 * i + 2]});
    const std::vector<float> tan = attribute("TANGENT", {TINYGLTF_TYPE_VEC4}, {F, B, S}, false);
    for (std::size_t i = 0; i * 4 < tan.size(); ++i)
        mesh.tangents.values.push_back({tan[4 * i], tan[4 * i + 1], tan[4 * i + 2], tan[4 * i + 3]});
    const std::vector<float> uv = attribute("TEXCOORD_0", {TINYGLTF_TYPE_VEC2}, {F, UB, US, B, S}, false);
    // glTF's uv origin is the image's top-left; the scene model's is the bottom-left.
    for (std::size_t i = 0; i * 2 < uv.size(); ++i) mesh.st.values.push_back({uv[2 * i], 1.0f - uv[2 * i + 1]});
    const std::vector<float> col = attribute("COLOR_0", {TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4}, {F, UB, US}, true);
    if (!col.empty()) {
        const std::size_t c = col.size() / n;
        for (std::size_t i = 0; i < n; ++i) {
            mesh.displayColor.values.push_back({col[c * i], col[c * i + 1], col[c * i + 2]});
            if (c == 4) mesh.displayOpacity.values.push_back(col[c * i + 3]);
        }
    }

    const std::vector<int> tris = triangles(ctx, prim, n, name);
    mesh.faceVertexIndices = tris;
    mesh.faceVertexCounts.assign(tris.size() / 3, 3);

    if (prim.material >= 0 && static_cast<std::size_t>(prim.material) < ctx.model->materials.size()) {
        mesh.material = prim.material;
    } else {
        if (prim.material >= 0) warn(ctx, name + ": material " + std::to_string(prim.material) + " does not exist; using the default");
        if (defaultMaterial < 0) {
            // glTF's default material: white, fully metallic, fully rough (spec §3.9.6).
            scene::Material def;
            def.name = "gltf:default";
            def.baseColorFactor = glm::vec4(1.0f);
            def.metallicFactor = 1.0f;
            def.roughnessFactor = 1.0f;
            def.vertexColor = true;
            defaultMaterial = static_cast<int>(ctx.scene->materials.size());
            ctx.scene->materials.push_back(def);
        }
        mesh.material = defaultMaterial;
    }
    mesh.doubleSided = ctx.scene->materials[mesh.material].doubleSided;
    ctx.scene->meshes.push_back(std::move(mesh));
    return static_cast<int>(ctx.scene->meshes.size()) - 1;
}

// ---- Nodes -----------------------------------------------------------------------------------

glm::dmat4 localTransform(const Context& ctx, const tinygltf::Node& node, const std::string& what) {
    auto finite = [](const std::vector<double>& v) {
        return std::all_of(v.begin(), v.end(), [](double d) { return std::isfinite(d); });
    };
    if (!node.matrix.empty()) {
        if (node.matrix.size() != 16 || !finite(node.matrix)) fail(ctx, what + ": matrix must be 16 finite numbers");
        return glm::make_mat4(node.matrix.data());  // column-major, like glm
    }
    glm::dmat4 m(1.0);
    if (!node.translation.empty()) {
        if (node.translation.size() != 3 || !finite(node.translation)) fail(ctx, what + ": translation must be 3 finite numbers");
        m = glm::translate(m, glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
    }
    if (!node.rotation.empty()) {
        if (node.rotation.size() != 4 || !finite(node.rotation)) fail(ctx, what + ": rotation must be 4 finite numbers");
        glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);  // glTF stores x, y, z, w
        const double len = glm::length(q);
        if (len > 0.0) m *= glm::mat4_cast(q / len);
    }
    if (!node.scale.empty()) {
        if (node.scale.size() != 3 || !finite(node.scale)) fail(ctx, what + ": scale must be 3 finite numbers");
        m = glm::scale(m, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
    }
    return m;
}

void addCamera(Context& ctx, int index, const glm::dmat4& world, const std::string& path) {
    const tinygltf::Camera& c = ctx.model->cameras[index];
    scene::Camera cam;
    cam.name = c.name.empty() ? path : c.name;
    cam.worldTransform = world;
    if (c.type == "orthographic") {
        cam.perspective = false;
        // USD apertures are in tenths of a scene unit; xmag/ymag are half-extents in units.
        cam.horizontalAperture = static_cast<float>(2.0 * c.orthographic.xmag * 10.0);
        cam.verticalAperture = static_cast<float>(2.0 * c.orthographic.ymag * 10.0);
        cam.nearClip = static_cast<float>(c.orthographic.znear);
        cam.farClip = static_cast<float>(c.orthographic.zfar);
    } else {
        const double yfov = c.perspective.yfov;
        if (!(yfov > 0.0 && yfov < 3.14159))
            fail(ctx, "camera " + std::to_string(index) + ": yfov " + std::to_string(yfov) + " is outside (0, pi)");
        // Keep USD's default vertical aperture and pick the focal length that gives yfov.
        cam.focalLength = static_cast<float>(0.5 * cam.verticalAperture / std::tan(0.5 * yfov));
        if (c.perspective.aspectRatio > 0.0)
            cam.horizontalAperture = static_cast<float>(cam.verticalAperture * c.perspective.aspectRatio);
        cam.nearClip = static_cast<float>(c.perspective.znear);
        if (c.perspective.zfar > 0.0) cam.farClip = static_cast<float>(c.perspective.zfar);  // else infinite: keep 1e6
    }
    ctx.scene->cameras.push_back(cam);
}

void addLight(Context& ctx, const tinygltf::Node& node, const glm::dmat4& world, const std::string& path) {
    auto it = node.extensions.find("KHR_lights_punctual");
    if (it == node.extensions.end() || !it->second.IsObject() || !it->second.Has("light")) return;
    const tinygltf::Value& v = it->second.Get("light");
    const int index = v.IsNumber() ? static_cast<int>(v.GetNumberAsDouble()) : -1;
    if (index < 0 || static_cast<std::size_t>(index) >= ctx.model->lights.size()) {
        warn(ctx, path + ": light " + std::to_string(index) + " does not exist");
        return;
    }
    const tinygltf::Light& g = ctx.model->lights[index];
    scene::Light l;
    l.name = g.name.empty() ? path : g.name;
    l.worldTransform = world;
    if (g.type == "directional") {
        l.type = scene::LightType::Distant;
        l.angle = 0.0f;  // punctual: no angular size
    } else if (g.type == "point") {
        l.type = scene::LightType::Point;
    } else if (g.type == "spot") {
        l.type = scene::LightType::Spot;
        l.innerConeAngle = static_cast<float>(g.spot.innerConeAngle);
        l.outerConeAngle = static_cast<float>(g.spot.outerConeAngle);
    } else {
        warn(ctx, path + ": light type '" + g.type + "' is unknown; skipped");
        return;
    }
    if (g.color.size() == 3) l.color = glm::vec3(g.color[0], g.color[1], g.color[2]);
    l.intensity = static_cast<float>(g.intensity);
    l.range = static_cast<float>(g.range);
    ctx.scene->lights.push_back(l);
}

struct Walk {
    Context& ctx;
    const std::vector<std::vector<int>>& primitiveMeshes;  // glTF mesh → scene mesh per primitive
    std::vector<char> visited;

    void run(int root) {
        struct Item {
            int node;
            glm::dmat4 parent;
            std::string parentPath;
        };
        std::vector<Item> stack{{root, glm::dmat4(1.0), ""}};
        const auto& nodes = ctx.model->nodes;
        while (!stack.empty()) {
            Item it = std::move(stack.back());
            stack.pop_back();
            if (it.node < 0 || static_cast<std::size_t>(it.node) >= nodes.size())
                fail(ctx, "node " + std::to_string(it.node) + " does not exist");
            if (visited[it.node]) {
                // A node with two parents (or a cycle) is invalid glTF; placing it once keeps the
                // walk finite whatever the graph.
                warn(ctx, "node " + std::to_string(it.node) + " is reached twice; placed once");
                continue;
            }
            visited[it.node] = 1;
            const tinygltf::Node& node = nodes[it.node];
            std::string seg = node.name.empty() ? "node[" + std::to_string(it.node) + "]" : node.name;
            std::replace(seg.begin(), seg.end(), '/', '_');
            const std::string path = it.parentPath + "/" + seg;
            const glm::dmat4 world = it.parent * localTransform(ctx, node, "node " + std::to_string(it.node));
            if (node.mesh >= 0) {
                if (static_cast<std::size_t>(node.mesh) >= primitiveMeshes.size())
                    fail(ctx, "node " + std::to_string(it.node) + ": mesh " + std::to_string(node.mesh) + " does not exist");
                const auto& prims = primitiveMeshes[node.mesh];
                for (std::size_t j = 0; j < prims.size(); ++j) {
                    if (prims[j] < 0) continue;
                    scene::Instance inst;
                    inst.path = path + "/primitive[" + std::to_string(j) + "]";
                    inst.mesh = prims[j];
                    inst.worldTransform = world;
                    ctx.scene->instances.push_back(inst);
                }
            }
            if (node.camera >= 0) {
                if (static_cast<std::size_t>(node.camera) >= ctx.model->cameras.size())
                    warn(ctx, "node " + std::to_string(it.node) + ": camera " + std::to_string(node.camera) + " does not exist");
                else
                    addCamera(ctx, node.camera, world, path);
            }
            addLight(ctx, node, world, path);
            for (auto c = node.children.rbegin(); c != node.children.rend(); ++c) stack.push_back({*c, world, path});
        }
    }
};

scene::Scene importFrom(const std::filesystem::path& path, const std::span<const std::uint8_t>* memory,
                        const GltfOptions& options) {
    scene::Scene out;
    out.sourcePath = path.string();
    out.upAxis = scene::UpAxis::Y;
    out.metersPerUnit = 1.0;
    Context ctx;
    ctx.file = path;
    ctx.scene = &out;
    for (const auto& r : options.assetRoots) ctx.assetRoots.emplace_back(r);
    if (ctx.assetRoots.empty()) ctx.assetRoots.push_back(std::filesystem::absolute(path).parent_path());
    ctx.allowOutsideRoot = options.allowOutsideRoot;
    ctx.memory = memory;
    tinygltf::Model model;
    ctx.model = &model;
    load(ctx, model);

    detail::importMaterials(ctx);
    int defaultMaterial = -1;
    std::vector<std::vector<int>> primitiveMeshes(model.meshes.size());
    for (std::size_t i = 0; i < model.meshes.size(); ++i)
        for (std::size_t j = 0; j < model.meshes[i].primitives.size(); ++j)
            primitiveMeshes[i].push_back(importPrimitive(ctx, static_cast<int>(i), static_cast<int>(j), defaultMaterial));

    Walk walk{ctx, primitiveMeshes, std::vector<char>(model.nodes.size(), 0)};
    if (!model.scenes.empty()) {
        const int s = model.defaultScene >= 0 && static_cast<std::size_t>(model.defaultScene) < model.scenes.size()
                          ? model.defaultScene
                          : 0;
        for (int root : model.scenes[s].nodes) walk.run(root);
    } else {
        // No scene: every node without a parent is a root (glTF allows files of bare nodes).
        std::vector<char> isChild(model.nodes.size(), 0);
        for (const auto& n : model.nodes)
            for (int c : n.children)
                if (c >= 0 && static_cast<std::size_t>(c) < model.nodes.size()) isChild[c] = 1;
        for (std::size_t i = 0; i < model.nodes.size(); ++i)
            if (!isChild[i]) walk.run(static_cast<int>(i));
    }
    return out;
}

}  // namespace

scene::Scene importGltf(const std::filesystem::path& path, const GltfOptions& options) {
    return importFrom(path, nullptr, options);
}

scene::Scene importGltfBytes(std::span<const std::uint8_t> bytes, const std::filesystem::path& path,
                             const GltfOptions& options) {
    return importFrom(path, &bytes, options);
}

}  // namespace heliograph::gltf
