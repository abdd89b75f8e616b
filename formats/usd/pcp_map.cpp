#include "formats/usd/pcp_map.h"

#include <algorithm>

#include "formats/usd/pcp_path.h"

namespace heliograph::usd::pcp {

namespace {
using Pair = MapFunction::Pair;
using Iter = std::vector<Pair>::const_iterator;

bool pairLess(const Pair& a, const Pair& b) {
    int ca = elementCount(a.first), cb = elementCount(b.first);
    if (ca != cb) return ca < cb;
    if (a.first != b.first) return a.first < b.first;
    return a.second < b.second;
}

// The pair whose source is the longest prefix of `path`, with at least `minCount` elements.
Iter bestSourceMatch(const SdfPath& path, Iter begin, Iter end, int minCount = 0) {
    Iter best = end;
    int bestCount = -1;
    for (Iter i = begin; i != end; ++i) {
        int c = elementCount(i->first);
        if (c < minCount || c <= bestCount) continue;
        if (path.hasPrefix(i->first)) best = i, bestCount = c;
    }
    return best;
}

Iter bestTargetMatch(const SdfPath& path, Iter begin, Iter end, int minCount = 0) {
    Iter best = end;
    int bestCount = minCount;
    for (Iter i = begin; i != end; ++i) {
        if (i->second.empty()) continue;
        int c = elementCount(i->second);
        if (c >= bestCount && path.hasPrefix(i->second)) best = i, bestCount = c;
    }
    return best;
}

// Is there an entry that matches `target` (a mapped path) better than `match`, the entry that
// produced it? Then the mapping would not be invertible.
bool hasBetterTargetMatch(const SdfPath& target, Iter begin, Iter end, Iter match, bool invert) {
    int minCount = match == end ? 0 : elementCount(invert ? match->first : match->second);
    Iter other = invert ? bestSourceMatch(target, begin, end, minCount) : bestTargetMatch(target, begin, end, minCount);
    return other != end && other != match;
}

bool isRedundant(Iter entry, Iter begin, Iter end) {
    const SdfPath& source = entry->first;
    const SdfPath& target = entry->second;
    Iter best = bestSourceMatch(parentPath(source), begin, end);
    if (target.empty()) {  // a block is redundant where nothing would map the source anyway
        if (best == end || best->second.empty()) return true;
        SdfPath wouldBe = source.replacePrefix(best->first, best->second);
        return hasBetterTargetMatch(wouldBe, begin, end, best, false);
    }
    if (source.name() != target.name()) return false;
    if (best == end || best->second.empty()) return false;
    if (best->first.isAbsoluteRoot() && best->second.isAbsoluteRoot() && source == target) return true;
    if (elementCount(target) - elementCount(best->second) != elementCount(source) - elementCount(best->first))
        return false;
    if (source.replacePrefix(best->first, best->second) != target) return false;
    return !hasBetterTargetMatch(parentPath(target), begin, end, best, false);
}

// Removes redundant entries; returns whether a root identity was present (and drops it).
bool canonicalize(std::vector<Pair>& pairs) {
    for (std::size_t i = 0; i < pairs.size();) {
        if (isRedundant(pairs.begin() + static_cast<long>(i), pairs.begin(), pairs.end()))
            pairs.erase(pairs.begin() + static_cast<long>(i));
        else
            ++i;
    }
    if (!pairs.empty() && pairs.front().first.isAbsoluteRoot() && pairs.front().second.isAbsoluteRoot()) {
        pairs.erase(pairs.begin());
        return true;
    }
    return false;
}
}  // namespace

MapFunction MapFunction::identity() {
    MapFunction f;
    f.rootIdentity_ = true;
    return f;
}

MapFunction MapFunction::create(std::vector<Pair> pairs) {
    std::sort(pairs.begin(), pairs.end(), pairLess);
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    MapFunction f;
    f.rootIdentity_ = canonicalize(pairs);
    f.pairs_ = std::move(pairs);
    return f;
}

SdfPath MapFunction::map(const SdfPath& path, bool invert) const {
    Iter begin = pairs_.begin(), end = pairs_.end();
    Iter best = invert ? bestTargetMatch(path, begin, end) : bestSourceMatch(path, begin, end);
    SdfPath result;
    if (best == end) {
        if (rootIdentity_) result = path;
    } else if (invert) {
        result = path.replacePrefix(best->second, best->first);
    } else if (!best->second.empty()) {
        result = path.replacePrefix(best->first, best->second);
    }
    if (result.empty()) return result;
    if (hasBetterTargetMatch(result, begin, end, best, invert)) return SdfPath();
    return result;
}

MapFunction MapFunction::compose(const MapFunction& inner) const {
    if (isIdentity()) return inner;
    if (inner.isIdentity()) return *this;
    std::vector<Pair> pairs;
    if (rootIdentity_ && inner.rootIdentity_) pairs.emplace_back(SdfPath::absoluteRoot(), SdfPath::absoluteRoot());
    for (const Pair& p : inner.pairs_)
        pairs.emplace_back(p.first, p.second.empty() ? SdfPath() : mapSourceToTarget(p.second));
    const std::size_t fromInner = pairs.size();
    for (const Pair& p : pairs_) {
        SdfPath source = inner.mapTargetToSource(p.first);
        if (source.empty()) continue;
        bool seen = std::any_of(pairs.begin(), pairs.begin() + static_cast<long>(fromInner),
                                [&](const Pair& q) { return q.first == source; });
        if (!seen) pairs.emplace_back(source, p.second);
    }
    std::sort(pairs.begin(), pairs.end(), pairLess);
    MapFunction f;
    f.rootIdentity_ = canonicalize(pairs);
    f.pairs_ = std::move(pairs);
    return f;
}

MapFunction MapFunction::inverse() const {
    MapFunction f;
    f.rootIdentity_ = rootIdentity_;
    for (const Pair& p : pairs_)
        if (!p.second.empty()) f.pairs_.emplace_back(p.second, p.first);
    std::sort(f.pairs_.begin(), f.pairs_.end(), pairLess);
    return f;
}

MapFunction MapFunction::addRootIdentity() const {
    if (rootIdentity_) return *this;
    std::vector<Pair> pairs = pairs_;
    pairs.emplace_back(SdfPath::absoluteRoot(), SdfPath::absoluteRoot());
    return create(std::move(pairs));
}

MapFunction impliedClass(const MapFunction& transfer, const MapFunction& classArc) {
    if (transfer.isIdentity()) return classArc;
    return transfer.compose(classArc.compose(transfer.inverse())).addRootIdentity();
}

}  // namespace heliograph::usd::pcp
