// Smooth schemes through OpenSubdiv Far: the USD tags map onto Sdc options and Far component tags
// as pxOsd/refinerFactory.cpp maps them; points and primvars are refined uniformly with
// PrimvarRefiner, then projected to the limit surface with limit derivatives for normals.
#include "stages/subdivide/cage.h"
#include "stages/subdivide/osd_tags.h"

#include "pipeline/core/error.h"

#include <opensubdiv/far/error.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>

#include <tbb/parallel_for.h>

#include <array>
#include <cmath>
#include <memory>
#include <mutex>
#include <unordered_map>

namespace heliograph::subdivide {

namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

namespace detail {
namespace {

// ---- Primvar containers in the shape PrimvarRefiner expects (Clear / AddWithWeight) ----------

struct Vec3 {
    float x, y, z;
    void Clear() { x = y = z = 0.0f; }
    void AddWithWeight(const Vec3& s, float w) {
        x += w * s.x;
        y += w * s.y;
        z += w * s.z;
    }
};

// Limit() writes positions straight into the output's glm vectors through this.
struct GlmPoints {
    glm::vec3* p;
    struct Ref {
        glm::vec3* q;
        void Clear() const { *q = glm::vec3(0.0f); }
        void AddWithWeight(const Vec3& s, float w) const {
            q->x += w * s.x;
            q->y += w * s.y;
            q->z += w * s.z;
        }
    };
    Ref operator[](int i) const { return {p + i}; }
};

// A row of `n` floats inside a flat buffer; rows of several primvars travel together.
struct RowRef {
    float* p;
    int n;
    void Clear() const {
        for (int i = 0; i < n; ++i) p[i] = 0.0f;
    }
    void AddWithWeight(const RowRef& s, float w) const {
        for (int i = 0; i < n; ++i) p[i] += w * s.p[i];
    }
};

struct Rows {
    float* base;
    int width;
    RowRef operator[](int i) const { return {base + static_cast<std::size_t>(i) * width, width}; }
};

// ---- Far diagnostics -----------------------------------------------------------------------
// Far reports through process-wide callbacks; route them to whichever refinement runs on this
// thread (Far calls them synchronously from the calling thread).

thread_local std::vector<std::string>* tlsErrors = nullptr;
thread_local std::vector<std::string>* tlsWarnings = nullptr;

void onFarError(Far::ErrorType, const char* message) {
    if (tlsErrors) tlsErrors->emplace_back(message ? message : "unknown OpenSubdiv error");
}

void onFarWarning(const char* message) {
    if (tlsWarnings) tlsWarnings->emplace_back(message ? message : "unknown OpenSubdiv warning");
}

struct FarDiagnostics {
    std::vector<std::string> errors, warnings;
    FarDiagnostics() {
        static std::once_flag installed;
        std::call_once(installed, [] {
            Far::SetErrorCallback(onFarError);
            Far::SetWarningCallback(onFarWarning);
        });
        tlsErrors = &errors;
        tlsWarnings = &warnings;
    }
    ~FarDiagnostics() {
        tlsErrors = nullptr;
        tlsWarnings = nullptr;
    }
    FarDiagnostics(const FarDiagnostics&) = delete;
    FarDiagnostics& operator=(const FarDiagnostics&) = delete;
};

// ---- Face-varying data -----------------------------------------------------------------------
// Every faceVarying (and uniform) primvar shares one Far channel. A channel value is a distinct
// (point, value of each primvar) combination, so a value never belongs to two vertices and a seam
// in any primvar splits the vertex there.

struct FVarChannel {
    int width = 0;
    std::vector<const Attribute*> attrs;
    std::vector<int> offsets;      // row offset of each attribute
    std::vector<int> cornerValue;  // per oriented corner
    std::vector<float> values;     // rows of `width`
};

FVarChannel buildFVarChannel(const Cage& cage, const std::vector<Attribute>& attrs) {
    FVarChannel ch;
    for (const Attribute& a : attrs) {
        if (a.interpolation != scene::Interpolation::FaceVarying && a.interpolation != scene::Interpolation::Uniform)
            continue;
        ch.attrs.push_back(&a);
        ch.offsets.push_back(ch.width);
        ch.width += a.width;
    }
    if (ch.attrs.empty()) return ch;
    using Key = std::array<int, 4>;
    struct KeyHash {
        std::size_t operator()(const Key& k) const {
            std::uint64_t h = 1469598103934665603ull;
            for (int v : k) h = (h ^ static_cast<std::uint32_t>(v)) * 1099511628211ull;
            return static_cast<std::size_t>(h ^ (h >> 29));
        }
    };
    std::unordered_map<Key, int, KeyHash> valueOf;
    valueOf.reserve(static_cast<std::size_t>(cage.numCorners));
    ch.cornerValue.resize(cage.numCorners);
    const scene::Mesh& m = *cage.mesh;
    for (int f = 0; f < cage.numFaces; ++f) {
        for (int k = 0; k < cage.faceSize(f); ++k) {
            const int c = cage.authoredCorner(f, k);
            const int p = m.faceVertexIndices[c];
            Key key{p, -1, -1, -1};
            for (std::size_t i = 0; i < ch.attrs.size(); ++i)
                key[1 + i] = ch.attrs[i]->valueIndex(ch.attrs[i]->element(f, c, p));
            auto [it, inserted] = valueOf.try_emplace(key, static_cast<int>(valueOf.size()));
            if (inserted) {
                for (std::size_t i = 0; i < ch.attrs.size(); ++i) {
                    const float* r = ch.attrs[i]->row(key[1 + i]);
                    ch.values.insert(ch.values.end(), r, r + ch.attrs[i]->width);
                }
            }
            ch.cornerValue[cage.faceStart[f] + k] = it->second;
        }
    }
    return ch;
}

// Vertex (or varying) primvars packed in rows for one Interpolate pass.
struct VertexRows {
    int width = 0;
    std::vector<const Attribute*> attrs;
    std::vector<int> offsets;
};

VertexRows packVertexRows(const std::vector<Attribute>& attrs, scene::Interpolation which) {
    VertexRows r;
    for (const Attribute& a : attrs) {
        if (a.interpolation != which) continue;
        r.attrs.push_back(&a);
        r.offsets.push_back(r.width);
        r.width += a.width;
    }
    return r;
}

std::vector<float> baseRows(const VertexRows& r, int numPoints) {
    std::vector<float> rows(static_cast<std::size_t>(numPoints) * r.width);
    for (std::size_t i = 0; i < r.attrs.size(); ++i)
        for (int p = 0; p < numPoints; ++p) {
            const float* src = r.attrs[i]->row(r.attrs[i]->valueIndex(p));
            std::copy(src, src + r.attrs[i]->width, rows.data() + static_cast<std::size_t>(p) * r.width + r.offsets[i]);
        }
    return rows;
}

// Writes an attribute's refined row into the output vertex.
void store(scene::TriangleMesh& out, std::size_t v, Slot slot, const float* r) {
    switch (slot) {
        case Slot::Uv: out.uvs[v] = glm::vec2(r[0], r[1]); break;
        case Slot::Color: out.colors[v] = glm::vec4(r[0], r[1], r[2], out.colors[v].w); break;
        case Slot::Opacity: out.colors[v].w = r[0]; break;
        default: break;
    }
}

std::unique_ptr<Far::TopologyRefiner> createRefiner(const Cage& cage, const Tags& tags, const FVarChannel& fvar,
                                                    const std::vector<int>& orientedIndices,
                                                    const RefineOptions& options, FarDiagnostics& diag) {
    const scene::Mesh& m = *cage.mesh;
    Far::TopologyDescriptor desc;
    desc.numVertices = cage.numPoints;
    desc.numFaces = cage.numFaces;
    desc.numVertsPerFace = m.faceVertexCounts.data();
    desc.vertIndicesPerFace = orientedIndices.data();
    desc.numCreases = static_cast<int>(tags.creaseWeights.size());
    desc.creaseVertexIndexPairs = tags.creasePairs.data();
    desc.creaseWeights = tags.creaseWeights.data();
    desc.numCorners = static_cast<int>(tags.corners.size());
    desc.cornerVertexIndices = tags.corners.data();
    desc.cornerWeights = tags.cornerWeights.data();
    desc.numHoles = static_cast<int>(tags.holes.size());
    desc.holeIndices = tags.holes.data();
    Far::TopologyDescriptor::FVarChannel channel;
    if (fvar.width > 0) {
        channel.numValues = static_cast<int>(fvar.values.size() / fvar.width);
        channel.valueIndices = fvar.cornerValue.data();
        desc.numFVarChannels = 1;
        desc.fvarChannels = &channel;
    }
    using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
    Factory::Options fo(schemeType(m.subdivision.scheme), schemeOptions(cage, options));
    std::unique_ptr<Far::TopologyRefiner> refiner(Factory::Create(desc, fo));
    for (const std::string& w : diag.warnings) warn(m, options, "OpenSubdiv: " + w);
    diag.warnings.clear();
    if (!refiner || !diag.errors.empty()) {
        const std::string why = diag.errors.empty() ? std::string("topology rejected") : diag.errors.front();
        fail(m, options, "OpenSubdiv cannot refine this mesh: " + why);
    }
    return refiner;
}

// Area-weighted face normals summed per refined vertex: the fallback where the limit tangents
// degenerate (isolated or fully creased corners) and the normal of bilinear surfaces.
std::vector<glm::vec3> averagedNormals(const Far::TopologyLevel& level, const std::vector<glm::vec3>& pos,
                                       const std::vector<char>& skipFace) {
    std::vector<glm::vec3> n(level.GetNumVertices(), glm::vec3(0.0f));
    for (int f = 0; f < level.GetNumFaces(); ++f) {
        if (skipFace[f]) continue;
        Far::ConstIndexArray fv = level.GetFaceVertices(f);
        glm::vec3 fn(0.0f);
        for (int k = 1; k + 1 < fv.size(); ++k)
            fn += glm::cross(pos[fv[k]] - pos[fv[0]], pos[fv[k + 1]] - pos[fv[0]]);
        for (int k = 0; k < fv.size(); ++k) n[fv[k]] += fn;
    }
    for (glm::vec3& v : n) {
        const float len = glm::length(v);
        v = len > 0.0f ? v / len : glm::vec3(0.0f, 0.0f, 1.0f);
    }
    return n;
}

}  // namespace

scene::TriangleMesh refineCage(const Cage& cage, int level, const RefineOptions& options) {
    const scene::Mesh& m = *cage.mesh;
    scene::TriangleMesh out;
    out.doubleSided = m.doubleSided;
    if (cage.numFaces == 0) return out;

    const bool loop = m.subdivision.scheme == scene::SubdivisionScheme::Loop;
    const bool bilinear = m.subdivision.scheme == scene::SubdivisionScheme::Bilinear;
    if (loop)
        for (int f = 0; f < cage.numFaces; ++f)
            if (cage.faceSize(f) != 3)
                fail(m, options, "loop subdivision needs triangles, face " + std::to_string(f) + " has " +
                                     std::to_string(cage.faceSize(f)) + " vertices");
    // Far counts in int; refuse before it overflows rather than after.
    const double faceEstimate = (loop ? double(cage.numFaces) : double(cage.numCorners)) * std::pow(4.0, std::max(level - 1, 0)) * (loop ? 4.0 : 1.0);
    if (faceEstimate > double(1 << 28))
        fail(m, options, "refinement level " + std::to_string(level) + " would make " +
                             std::to_string(static_cast<long long>(faceEstimate)) + " faces");

    std::vector<int> oriented(cage.numCorners);
    for (int f = 0; f < cage.numFaces; ++f)
        for (int k = 0; k < cage.faceSize(f); ++k)
            oriented[cage.faceStart[f] + k] = m.faceVertexIndices[cage.authoredCorner(f, k)];

    const Tags tags = componentTags(cage, options);
    const std::vector<Attribute> attrs = usableAttributes(cage, options, false);
    const FVarChannel fvar = buildFVarChannel(cage, attrs);
    const VertexRows vtxRows = packVertexRows(attrs, scene::Interpolation::Vertex);
    const VertexRows varRows = packVertexRows(attrs, scene::Interpolation::Varying);

    FarDiagnostics diag;
    std::unique_ptr<Far::TopologyRefiner> refiner = createRefiner(cage, tags, fvar, oriented, options, diag);
    if (level > 0) {
        Far::TopologyRefiner::UniformOptions uo(level);
        uo.fullTopologyInLastLevel = true;  // Limit() needs the last level's vertex neighbourhoods
        refiner->RefineUniform(uo);
    }
    if (!diag.errors.empty()) fail(m, options, "OpenSubdiv refinement failed: " + diag.errors.front());
    const int L = refiner->GetMaxLevel();
    const Far::TopologyLevel& last = refiner->GetLevel(L);
    const int nv = last.GetNumVertices();

    // Refine points and primvars level by level in buffers that hold every level.
    Far::PrimvarRefiner primvars(*refiner);
    // Left uninitialised: Interpolate writes every child vertex, and these buffers are large
    // enough that zero-filling them first costs as much as refining into them.
    std::unique_ptr<Vec3[]> pts(new Vec3[refiner->GetNumVerticesTotal()]);
    for (int p = 0; p < cage.numPoints; ++p) pts[p] = {m.points[p].x, m.points[p].y, m.points[p].z};
    std::vector<float> vtx(static_cast<std::size_t>(refiner->GetNumVerticesTotal()) * vtxRows.width);
    std::vector<float> var(static_cast<std::size_t>(refiner->GetNumVerticesTotal()) * varRows.width);
    std::vector<float> fv(static_cast<std::size_t>(fvar.width > 0 ? refiner->GetNumFVarValuesTotal(0) : 0) * fvar.width);
    if (vtxRows.width) { auto b = baseRows(vtxRows, cage.numPoints); std::copy(b.begin(), b.end(), vtx.begin()); }
    if (varRows.width) { auto b = baseRows(varRows, cage.numPoints); std::copy(b.begin(), b.end(), var.begin()); }
    if (fvar.width) std::copy(fvar.values.begin(), fvar.values.end(), fv.begin());
    std::size_t vOff = 0, fOff = 0;
    for (int l = 1; l <= L; ++l) {
        const std::size_t nPrev = refiner->GetLevel(l - 1).GetNumVertices();
        const std::size_t fPrev = fvar.width ? refiner->GetLevel(l - 1).GetNumFVarValues(0) : 0;
        Vec3* src = pts.get() + vOff;
        Vec3* dst = src + nPrev;
        primvars.Interpolate(l, src, dst);
        if (vtxRows.width) {
            Rows s{vtx.data() + vOff * vtxRows.width, vtxRows.width}, d{s.base + nPrev * vtxRows.width, vtxRows.width};
            primvars.Interpolate(l, s, d);
        }
        if (varRows.width) {
            Rows s{var.data() + vOff * varRows.width, varRows.width}, d{s.base + nPrev * varRows.width, varRows.width};
            primvars.InterpolateVarying(l, s, d);
        }
        if (fvar.width) {
            Rows s{fv.data() + fOff * fvar.width, fvar.width}, d{s.base + fPrev * fvar.width, fvar.width};
            primvars.InterpolateFaceVarying(l, s, d, 0);
        }
        vOff += nPrev;
        fOff += fPrev;
    }

    // Limit positions and the tangents whose cross product is the normal.
    const bool smooth = !bilinear;
    std::vector<glm::vec3> pos(nv), nrm(nv);
    std::vector<char> degenerate(nv, 0);
    if (smooth) {
        std::unique_ptr<Vec3[]> du(new Vec3[nv]), dv(new Vec3[nv]);
        const bool useLimit = options.limitPositions;
        GlmPoints limitPos{pos.data()};
        primvars.Limit(pts.get() + vOff, limitPos, du, dv);
        tbb::parallel_for(0, nv, [&](int v) {
            if (!useLimit) pos[v] = glm::vec3(pts[vOff + v].x, pts[vOff + v].y, pts[vOff + v].z);
            const glm::vec3 a(du[v].x, du[v].y, du[v].z), b(dv[v].x, dv[v].y, dv[v].z);
            const glm::vec3 n = glm::cross(a, b);
            const float len2 = glm::dot(n, n);
            const float scale = glm::dot(a, a) * glm::dot(b, b);
            if (!(len2 > 1e-12f * scale) || !std::isfinite(len2)) {
                degenerate[v] = 1;
            } else {
                nrm[v] = n / std::sqrt(len2);
            }
        });
        if (useLimit && vtxRows.width) {
            std::vector<float> lim(static_cast<std::size_t>(nv) * vtxRows.width);
            Rows s{vtx.data() + vOff * vtxRows.width, vtxRows.width}, d{lim.data(), vtxRows.width};
            primvars.Limit(s, d);
            std::copy(lim.begin(), lim.end(), vtx.begin() + vOff * vtxRows.width);
        }
        if (useLimit && fvar.width) {
            const std::size_t n = last.GetNumFVarValues(0);
            std::vector<float> lim(n * fvar.width);
            Rows s{fv.data() + fOff * fvar.width, fvar.width}, d{lim.data(), fvar.width};
            primvars.LimitFaceVarying(s, d, 0);
            std::copy(lim.begin(), lim.end(), fv.begin() + fOff * fvar.width);
        }
    } else {
        for (int v = 0; v < nv; ++v) pos[v] = glm::vec3(pts[vOff + v].x, pts[vOff + v].y, pts[vOff + v].z);
        degenerate.assign(nv, 1);
    }
    if (!diag.errors.empty()) fail(m, options, "OpenSubdiv limit evaluation failed: " + diag.errors.front());

    // Each last-level face's base face, through the parent links of every level.
    std::vector<int> baseFace(cage.numFaces);
    for (int f = 0; f < cage.numFaces; ++f) baseFace[f] = f;
    for (int l = 1; l <= L; ++l) {
        const Far::TopologyLevel& lv = refiner->GetLevel(l);
        std::vector<int> next(lv.GetNumFaces());
        tbb::parallel_for(0, lv.GetNumFaces(), [&](int f) { next[f] = baseFace[lv.GetFaceParentFace(f)]; });
        baseFace.swap(next);
    }
    const int nf = last.GetNumFaces();
    const std::vector<int> baseMaterial = faceMaterials(cage, options);
    std::vector<int> material(nf);
    std::vector<int> trianglesPerFace(nf);
    std::vector<char> skip(nf);
    tbb::parallel_for(0, nf, [&](int f) {
        skip[f] = tags.isHole[baseFace[f]];
        material[f] = skip[f] ? -2 : baseMaterial[baseFace[f]];
        trianglesPerFace[f] = last.GetFaceVertices(f).size() - 2;
    });

    bool anyDegenerate = false;
    for (char d : degenerate) anyDegenerate |= d != 0;
    if (anyDegenerate) {
        const std::vector<glm::vec3> avg = averagedNormals(last, pos, skip);
        for (int v = 0; v < nv; ++v)
            if (degenerate[v]) nrm[v] = avg[v];
    }

    // Output vertices: one per face-varying value when there is a channel (its vertex is unique),
    // else one per refined vertex.
    std::vector<int> vertexOf;  // output vertex → refined vertex
    if (fvar.width) {
        vertexOf.assign(last.GetNumFVarValues(0), 0);
        for (int f = 0; f < nf; ++f) {
            Far::ConstIndexArray fverts = last.GetFaceVertices(f), fvals = last.GetFaceFVarValues(f, 0);
            for (int k = 0; k < fverts.size(); ++k) vertexOf[fvals[k]] = fverts[k];
        }
    }
    const std::size_t nOut = fvar.width ? vertexOf.size() : static_cast<std::size_t>(nv);
    const bool identity = fvar.width == 0;  // output vertex o is refined vertex o
    if (identity) {
        out.positions.swap(pos);
        out.normals.swap(nrm);
    } else {
        out.positions.resize(nOut);
        out.normals.resize(nOut);
    }
    bool hasUv = false, hasColor = false;
    for (const Attribute& a : attrs) {
        hasUv |= a.slot == Slot::Uv;
        hasColor |= a.slot != Slot::Uv;
    }
    if (hasUv) out.uvs.resize(nOut);
    if (hasColor) out.colors.assign(nOut, glm::vec4(1.0f));
    const std::size_t vtxBase = vOff * vtxRows.width, varBase = vOff * varRows.width, fvBase = fOff * fvar.width;
    tbb::parallel_for(std::size_t(0), nOut, [&](std::size_t o) {
        const int v = identity ? static_cast<int>(o) : vertexOf[o];
        if (!identity) {
            out.positions[o] = pos[v];
            out.normals[o] = nrm[v];
        }
        for (const Attribute& a : attrs)
            if (a.interpolation == scene::Interpolation::Constant) store(out, o, a.slot, a.row(a.valueIndex(0)));
        for (std::size_t i = 0; i < vtxRows.attrs.size(); ++i)
            store(out, o, vtxRows.attrs[i]->slot, vtx.data() + vtxBase + std::size_t(v) * vtxRows.width + vtxRows.offsets[i]);
        for (std::size_t i = 0; i < varRows.attrs.size(); ++i)
            store(out, o, varRows.attrs[i]->slot, var.data() + varBase + std::size_t(v) * varRows.width + varRows.offsets[i]);
        for (std::size_t i = 0; i < fvar.attrs.size(); ++i)
            store(out, o, fvar.attrs[i]->slot, fv.data() + fvBase + o * fvar.width + fvar.offsets[i]);
    });

    const std::vector<std::uint32_t> first = layoutTriangles(material, trianglesPerFace, out);
    tbb::parallel_for(0, nf, [&](int f) {
        if (skip[f]) return;
        Far::ConstIndexArray c = fvar.width ? last.GetFaceFVarValues(f, 0) : last.GetFaceVertices(f);
        std::uint32_t* dst = out.indices.data() + std::size_t(first[f]) * 3;
        // Quads split along their 0-2 diagonal; larger base faces (level 0) fan from corner 0.
        for (int t = 0; t + 2 < c.size(); ++t) {
            *dst++ = static_cast<std::uint32_t>(c[0]);
            *dst++ = static_cast<std::uint32_t>(c[t + 1]);
            *dst++ = static_cast<std::uint32_t>(c[t + 2]);
        }
    });
    compactVertices(out);
    if (options.wantTangents) computeTangents(out);
    return out;
}

}  // namespace detail

int complexityLevel(std::string_view name) {
    if (name == "low") return 0;
    if (name == "medium") return 1;
    if (name == "high") return 2;
    if (name == "veryhigh") return 3;
    throw InputError("--complexity", "unknown complexity '" + std::string(name) +
                                         "' (expected low, medium, high or veryhigh)");
}

scene::TriangleMesh refineMesh(const scene::Mesh& cage, int level, const RefineOptions& options) {
    if (level < 0 || level > 8)
        throw InputError(options.source.empty() ? cage.name : options.source,
                         "refinement level " + std::to_string(level) + " is outside 0..8");
    const detail::Cage c = detail::validateCage(cage, options);
    if (cage.subdivision.scheme == scene::SubdivisionScheme::None) return detail::triangulateCage(c, options);
    return detail::refineCage(c, level, options);
}

}  // namespace heliograph::subdivide
