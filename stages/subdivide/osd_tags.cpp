#include "stages/subdivide/osd_tags.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace heliograph::subdivide::detail {

namespace Sdc = OpenSubdiv::Sdc;

Sdc::SchemeType schemeType(scene::SubdivisionScheme s) {
    switch (s) {
        case scene::SubdivisionScheme::Loop: return Sdc::SCHEME_LOOP;
        case scene::SubdivisionScheme::Bilinear: return Sdc::SCHEME_BILINEAR;
        default: return Sdc::SCHEME_CATMARK;
    }
}

Sdc::Options schemeOptions(const Cage& cage, const RefineOptions& options) {
    const scene::SubdivisionTags& tags = cage.mesh->subdivision;
    Sdc::Options o;  // Sdc defaults (boundary none, fvar all) stand where a token is unknown, as in pxOsd

    // pxOsd works around an OpenSubdiv 3.0 bug that dropped bilinear boundary faces by forcing
    // edgeAndCorner for bilinear meshes; keep that so bilinear cages match Hydra's.
    const std::string& ib =
        tags.scheme == scene::SubdivisionScheme::Bilinear ? std::string("edgeAndCorner") : tags.interpolateBoundary;
    if (ib.empty() || ib == "edgeAndCorner")
        o.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
    else if (ib == "none")
        o.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_NONE);
    else if (ib == "edgeOnly")
        o.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_ONLY);
    else
        warn(*cage.mesh, options, "unknown interpolateBoundary '" + ib + "'");

    const std::string& fv = tags.faceVaryingLinearInterpolation;
    if (fv.empty() || fv == "none")
        o.SetFVarLinearInterpolation(Sdc::Options::FVAR_LINEAR_NONE);
    else if (fv == "cornersOnly")
        o.SetFVarLinearInterpolation(Sdc::Options::FVAR_LINEAR_CORNERS_ONLY);
    else if (fv == "cornersPlus1")
        o.SetFVarLinearInterpolation(Sdc::Options::FVAR_LINEAR_CORNERS_PLUS1);
    else if (fv == "cornersPlus2")
        o.SetFVarLinearInterpolation(Sdc::Options::FVAR_LINEAR_CORNERS_PLUS2);
    else if (fv == "boundaries")
        o.SetFVarLinearInterpolation(Sdc::Options::FVAR_LINEAR_BOUNDARIES);
    else if (fv == "all")
        o.SetFVarLinearInterpolation(Sdc::Options::FVAR_LINEAR_ALL);
    else
        warn(*cage.mesh, options, "unknown faceVaryingLinearInterpolation '" + fv + "'");

    const std::string& tr = tags.triangleSubdivisionRule;
    if (tr.empty() || tr == "catmullClark")
        o.SetTriangleSubdivision(Sdc::Options::TRI_SUB_CATMARK);
    else if (tr == "smooth")
        o.SetTriangleSubdivision(Sdc::Options::TRI_SUB_SMOOTH);
    else
        warn(*cage.mesh, options, "unknown triangleSubdivisionRule '" + tr + "'");
    return o;
}

Tags componentTags(const Cage& cage, const RefineOptions& options) {
    const scene::Mesh& m = *cage.mesh;
    const scene::SubdivisionTags& t = m.subdivision;
    Tags out;

    const std::size_t numCreases = t.creaseLengths.size();
    bool creasesOk = true;
    std::size_t numEdges = 0, numIndices = 0;
    for (int len : t.creaseLengths) {
        if (len < 0) creasesOk = false;
        numIndices += static_cast<std::size_t>(std::max(len, 0));
        numEdges += static_cast<std::size_t>(std::max(len - 1, 0));
    }
    const bool perEdge = t.creaseSharpnesses.size() != numCreases;
    if (!creasesOk || numIndices > t.creaseIndices.size()) {
        warn(m, options, "creaseLengths do not match creaseIndices; creases ignored");
        creasesOk = false;
    } else if (perEdge && t.creaseSharpnesses.size() != numEdges) {
        warn(m, options, "invalid length of creaseSharpnesses; creases ignored");
        creasesOk = false;
    }
    for (std::size_t i = 0, cindex = 0, sindex = 0; creasesOk && i < numCreases; ++i) {
        const int segments = std::max(t.creaseLengths[i] - 1, 0);
        for (int j = 0; j < segments; ++j) {
            const int v0 = t.creaseIndices[cindex + j];
            const int v1 = t.creaseIndices[cindex + j + 1];
            const float s = t.creaseSharpnesses[perEdge ? sindex : i];
            if (perEdge) ++sindex;
            if (v0 < 0 || v0 >= cage.numPoints || v1 < 0 || v1 >= cage.numPoints) {
                warn(m, options, "crease edge (" + std::to_string(v0) + ", " + std::to_string(v1) + ") is out of range");
                continue;
            }
            out.creasePairs.push_back(v0);
            out.creasePairs.push_back(v1);
            out.creaseWeights.push_back(std::isnan(s) ? 0.0f : std::max(0.0f, s));
        }
        cindex += static_cast<std::size_t>(t.creaseLengths[i]);
    }

    if (t.cornerSharpnesses.size() != t.cornerIndices.size()) {
        if (!t.cornerIndices.empty()) warn(m, options, "invalid length of cornerSharpnesses; corners ignored");
    } else {
        for (std::size_t i = 0; i < t.cornerIndices.size(); ++i) {
            const int v = t.cornerIndices[i];
            if (v < 0 || v >= cage.numPoints) {
                warn(m, options, "corner vertex " + std::to_string(v) + " does not exist");
                continue;
            }
            const float s = t.cornerSharpnesses[i];
            out.corners.push_back(v);
            out.cornerWeights.push_back(std::isnan(s) ? 0.0f : std::max(0.0f, s));
        }
    }

    out.isHole.assign(cage.numFaces, 0);
    for (int f : t.holeIndices) {
        if (f < 0 || f >= cage.numFaces) {
            warn(m, options, "hole face " + std::to_string(f) + " does not exist");
            continue;
        }
        if (!out.isHole[f]) out.holes.push_back(f);
        out.isHole[f] = 1;
    }
    return out;
}

}  // namespace heliograph::subdivide::detail
