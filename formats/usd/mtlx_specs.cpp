#include "formats/usd/mtlx_specs.h"

#include <memory>

namespace heliograph::usd {

SpecWriter::SpecWriter(Layer& layer) : layer_(layer) {
    Spec& root = layer_.specs[SdfPath::absoluteRoot()];
    root.specType = SpecType::PseudoRoot;
}

Spec& SpecWriter::prim(const SdfPath& path, const std::string& typeName, TextPos pos) {
    auto [it, inserted] = layer_.specs.try_emplace(path);
    Spec& s = it->second;
    if (inserted) {
        s.specType = SpecType::Prim;
        s.specifier = Specifier::Def;
        s.typeName = typeName;
        s.pos = pos;
        layer_.specs[path.parent()].primChildren.push_back(path.name());
    }
    return s;
}

Spec& SpecWriter::attribute(const SdfPath& primPath, const std::string& name, const std::string& typeName,
                            TextPos pos) {
    auto [it, inserted] = layer_.specs.try_emplace(primPath.appendProperty(name));
    Spec& s = it->second;
    if (inserted) {
        s.specType = SpecType::Attribute;
        s.typeName = typeName;
        s.pos = pos;
        layer_.specs[primPath].properties.push_back(name);
    }
    return s;
}

void SpecWriter::connect(const SdfPath& primPath, const std::string& name, const std::string& typeName,
                         const SdfPath& source, TextPos pos) {
    Spec& s = attribute(primPath, name, typeName, pos);
    ListOp op;
    op.isExplicit = true;
    op.explicitItems.push_back(Value(source));
    s.fields["connectionPaths"] = std::make_shared<const ListOp>(std::move(op));
    s.fieldPos["connectionPaths"] = pos;
}

void SpecWriter::referenceInternal(const SdfPath& primPath, const SdfPath& target, TextPos pos) {
    Spec& s = layer_.specs[primPath];
    ListOp op;
    if (const Value* old = s.field("references"); old && old->listOp()) op = *old->listOp();
    Reference r;
    r.primPath = target;
    r.line = pos.line;
    r.column = pos.column;
    op.prepended.push_back(Value(r));
    s.fields["references"] = std::make_shared<const ListOp>(std::move(op));
    s.fieldPos["references"] = pos;
}

}  // namespace heliograph::usd
