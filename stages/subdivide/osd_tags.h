// USD subdivision tags → OpenSubdiv Sdc options and Far component tags, as pxOsd maps them
// (OpenUSD pxr/imaging/pxOsd/refinerFactory.cpp).
#pragma once

#include "stages/subdivide/cage.h"

#include <opensubdiv/sdc/options.h>
#include <opensubdiv/sdc/types.h>

#include <vector>

namespace heliograph::subdivide::detail {

OpenSubdiv::Sdc::SchemeType schemeType(scene::SubdivisionScheme s);

// Unknown tokens warn and leave Sdc's own default, as pxOsd does.
OpenSubdiv::Sdc::Options schemeOptions(const Cage& cage, const RefineOptions& options);

// Crease edges, corners and holes in TopologyDescriptor's flat form, with pxOsd's leniency:
// tags that do not fit the mesh are dropped with a warning, never read out of range. USD's
// SHARPNESS_INFINITE (10) is Sdc::Crease::SHARPNESS_INFINITE (Sdc treats >= 10 as infinite),
// so sharpness values pass through unchanged apart from pxOsd's max(0, s).
struct Tags {
    std::vector<int> creasePairs;
    std::vector<float> creaseWeights;
    std::vector<int> corners;
    std::vector<float> cornerWeights;
    std::vector<int> holes;
    std::vector<char> isHole;  // per base face
};

Tags componentTags(const Cage& cage, const RefineOptions& options);

}  // namespace heliograph::subdivide::detail
