// Authoring into a Layer the way the usda parser stores what it reads (prim and property specs,
// child lists, list-op fields), for readers that build a layer from another format: the
// MaterialX reader presents a .mtlx document as such a layer.
#pragma once

#include <string>

#include "formats/usd/layer.h"

namespace heliograph::usd {

class SpecWriter {
public:
    explicit SpecWriter(Layer& layer);

    // `def <typeName> "<name>"` at `path` (its parent must exist); returns the existing spec when
    // the prim was authored before.
    Spec& prim(const SdfPath& path, const std::string& typeName, TextPos pos);
    bool hasPrim(const SdfPath& path) const { return layer_.spec(path) != nullptr; }
    // An attribute `typeName name` on prim `primPath` (created on first use).
    Spec& attribute(const SdfPath& primPath, const std::string& name, const std::string& typeName, TextPos pos);
    // `name.connect = <source>` (explicit, one target).
    void connect(const SdfPath& primPath, const std::string& name, const std::string& typeName, const SdfPath& source,
                 TextPos pos);
    // `prepend references = </target>`: an internal reference.
    void referenceInternal(const SdfPath& primPath, const SdfPath& target, TextPos pos);

private:
    Layer& layer_;
};

}  // namespace heliograph::usd
