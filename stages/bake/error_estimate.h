// The error a bake reports beside its time: its irradiance and every prefiltered mip compared, at
// a fixed set of texels, with the fp64 references of reference.h over the bake's own source
// (rotated and scaled as the bake was).
#pragma once

#include "stages/bake/baker.h"
#include "stages/bake/reference.h"

#include <nlohmann/json.hpp>

#include <array>
#include <string>
#include <vector>

namespace heliograph::bake {

struct ProductError {
    std::string product;  // "irradiance" | "prefiltered"
    std::uint32_t mip = 0;
    double roughness = 0.0;
    double mean = 0.0, max = 0.0;  // relative to the texel's largest channel
    std::uint32_t texels = 0;
};

// `source` is the lat-long the bake read (as uploaded, before --intensity and --rotate);
// `maxReferenceWidth` bounds the reference's resolution (it is box-downsampled to at most that,
// and summed at full resolution where the kernel is not smooth). Besides `texelsPerProduct`
// fixed texels, each product is probed at `ringTexels` texels around each of the bake's
// brightest sources whose horizon passes through it (where a bright source is partly seen).
std::vector<ProductError> estimateErrors(const Baker& baker, const BakeResult& result, const BakeSettings& settings,
                                         const reference::LatLong& source, std::uint32_t texelsPerProduct = 48,
                                         std::uint32_t maxReferenceWidth = 512, std::uint32_t ringTexels = 16);

// Up to `count` texels (face, x, y) of a size^2 cube, one per sector of azimuth around `source`,
// each the closest in its sector to the great circle n.source = 0.
std::vector<std::array<std::uint32_t, 3>> horizonRingTexels(std::uint32_t size, const glm::dvec3& source,
                                                            std::uint32_t count);

nlohmann::json errorsJson(const std::vector<ProductError>& errors, std::uint32_t referenceWidth);

}  // namespace heliograph::bake
