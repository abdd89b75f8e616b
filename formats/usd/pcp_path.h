// Path queries composition needs beyond SdfPath's own (Sdf's GetParentPath, GetPathElementCount,
// IsPrimVariantSelectionPath, ...), as free functions over the text form.
#pragma once

#include <string>
#include <utility>

#include "formats/usd/value.h"

namespace heliograph::usd::pcp {

// Sdf's GetParentPath: "/A{v=x}B" -> "/A{v=x}", "/A{v=x}" -> "/A", "/A" -> "/", "/" -> "".
SdfPath parentPath(const SdfPath& p);
// Sdf's GetPathElementCount: prim names and variant selections: "/" 0, "/A{v=x}B" 3.
int elementCount(const SdfPath& p);
// Prim names only (PcpNode_GetNonVariantPathElementCount): "/A{v=x}B" 2.
inline int namespaceDepth(const SdfPath& p) { return p.depth(); }
// "/A{v=x}": the path ends in a variant selection.
inline bool isVariantSelectionPath(const SdfPath& p) { return !p.str().empty() && p.str().back() == '}'; }
// {set, selection} of the last variant selection of a variant selection path.
std::pair<std::string, std::string> variantSelection(const SdfPath& p);
// "/A": one prim name below the pseudo-root.
inline bool isRootPrimPath(const SdfPath& p) {
    return p.depth() == 1 && !p.hasVariantSelection() && !p.isPropertyPath();
}
// The last prim name.
inline std::string nameOf(const SdfPath& p) { return p.name(); }
// Longest common ancestor (prim paths).
SdfPath commonPrefix(const SdfPath& a, const SdfPath& b);
// Sdf's HasPrefix with the empty path as no prefix of anything.
inline bool hasPrefix(const SdfPath& p, const SdfPath& prefix) { return !prefix.empty() && p.hasPrefix(prefix); }

}  // namespace heliograph::usd::pcp
