// A namespace mapping between the two ends of a composition arc (OpenUSD's PcpMapFunction,
// pxr/usd/pcp/mapFunction.cpp): source-to-target path pairs, an optional root identity (/ -> /),
// and blocks (a pair with an empty target stops a path from mapping). A path maps through the
// pair with the longest matching prefix, and only if the result maps back to it (the mapping is
// kept a bijection). Time offsets are not modelled: Heliograph composes one static frame.
#pragma once

#include <utility>
#include <vector>

#include "formats/usd/value.h"

namespace heliograph::usd::pcp {

class MapFunction {
public:
    using Pair = std::pair<SdfPath, SdfPath>;

    MapFunction() = default;  // maps nothing
    static MapFunction identity();
    // Canonicalises `pairs` (drops entries that change nothing); a "/" -> "/" pair becomes the
    // root identity.
    static MapFunction create(std::vector<Pair> pairs);

    SdfPath mapSourceToTarget(const SdfPath& path) const { return map(path, false); }
    SdfPath mapTargetToSource(const SdfPath& path) const { return map(path, true); }

    // This function applied after `inner`.
    MapFunction compose(const MapFunction& inner) const;
    MapFunction inverse() const;
    MapFunction addRootIdentity() const;

    bool isIdentity() const { return pairs_.empty() && rootIdentity_; }
    bool hasRootIdentity() const { return rootIdentity_; }
    bool isNull() const { return pairs_.empty() && !rootIdentity_; }
    const std::vector<Pair>& pairs() const { return pairs_; }
    bool operator==(const MapFunction& o) const { return rootIdentity_ == o.rootIdentity_ && pairs_ == o.pairs_; }
    bool operator!=(const MapFunction& o) const { return !(*this == o); }

private:
    SdfPath map(const SdfPath& path, bool invert) const;

    std::vector<Pair> pairs_;  // sorted by source element count, then source text
    bool rootIdentity_ = false;
};

// The implied class arc of `classArc` carried across `transfer` (PcpMapFunction::ImpliedClass).
MapFunction impliedClass(const MapFunction& transfer, const MapFunction& classArc);

}  // namespace heliograph::usd::pcp
