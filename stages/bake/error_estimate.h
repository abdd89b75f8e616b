// The error a bake reports beside its time: its irradiance and every prefiltered mip compared, at
// a fixed set of texels, with the fp64 references of reference.h over the bake's own source
// (rotated and scaled as the bake was).
#pragma once

#include "stages/bake/baker.h"
#include "stages/bake/reference.h"

#include <nlohmann/json.hpp>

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
// `maxReferenceWidth` bounds the reference's resolution (it is box-downsampled to at most that).
std::vector<ProductError> estimateErrors(const Baker& baker, const BakeResult& result, const BakeSettings& settings,
                                         const reference::LatLong& source, std::uint32_t texelsPerProduct = 48,
                                         std::uint32_t maxReferenceWidth = 512);

nlohmann::json errorsJson(const std::vector<ProductError>& errors, std::uint32_t referenceWidth);

}  // namespace heliograph::bake
