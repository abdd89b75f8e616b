// Crate specs → Layer specs. A crate spec is a path, a spec type and a run of fields; the layer
// model keeps the same, with the child lists (primChildren, properties, variantSetChildren,
// variantChildren), the specifier and the type name moved out of the fields, and the pseudo-root's
// fields as layer metadata, exactly as the usda parser fills them.
#include "formats/usd/crate.h"

#include "formats/usd/crate_cursor.h"
#include "formats/usd/crate_sections.h"
#include "formats/usd/crate_values.h"
#include "pipeline/core/error.h"

#include <optional>
#include <set>

namespace heliograph::usd {

namespace {

// The layer-model spec type of a crate spec type; nullopt for the ones the layer model has no
// place for (relationship targets, connections, mappers, expressions carry no opinions we use).
std::optional<SpecType> specType(CrateSpecType t) {
    switch (t) {
    case CrateSpecType::PseudoRoot: return SpecType::PseudoRoot;
    case CrateSpecType::Prim: return SpecType::Prim;
    case CrateSpecType::Attribute: return SpecType::Attribute;
    case CrateSpecType::Relationship: return SpecType::Relationship;
    case CrateSpecType::Variant: return SpecType::Variant;
    case CrateSpecType::VariantSet: return SpecType::VariantSet;
    default: return std::nullopt;
    }
}

const char* specTypeName(SpecType t) {
    switch (t) {
    case SpecType::PseudoRoot: return "pseudo-root";
    case SpecType::Prim: return "prim";
    case SpecType::Attribute: return "attribute";
    case SpecType::Relationship: return "relationship";
    case SpecType::VariantSet: return "variant set";
    case SpecType::Variant: return "variant";
    }
    return "";
}

// Whether `path` has the shape a spec of `type` lives at.
bool shapeFits(const SdfPath& path, SpecType type) {
    const std::string& s = path.str();
    switch (type) {
    case SpecType::PseudoRoot: return path.isAbsoluteRoot();
    case SpecType::Attribute:
    case SpecType::Relationship: return path.isPropertyPath();
    case SpecType::VariantSet: return s.size() > 2 && s.compare(s.size() - 2, 2, "=}") == 0;
    case SpecType::Variant: return !s.empty() && s.back() == '}' && s.compare(s.size() - 2, 2, "=}") != 0;
    case SpecType::Prim: return !path.isAbsoluteRoot() && !path.isPropertyPath() && s.back() != '}';
    }
    return false;
}

Specifier specifierOf(const Value& v) {
    std::string s;
    v.asString(s);
    return s == "def" ? Specifier::Def : s == "class" ? Specifier::Class : Specifier::Over;
}

// OU Sdf_CrateDataImpl::_ToPayloadListOpValue: a single payload (crate before 0.8.0) is an explicit
// list of it, or explicitly none when it names no asset (0.7 had no internal payloads).
Value payloadListOp(Value v) {
    const Reference* single = v.get<Reference>();
    if (!single) return v;
    auto op = std::make_shared<ListOp>();
    op->isExplicit = true;
    if (!single->assetPath.empty()) op->explicitItems.push_back(*single);
    return std::shared_ptr<const ListOp>(std::move(op));
}

// A child list's names are path elements: composition appends them to paths, so each must be one
// element (what the usda grammar allows for prim and property names).
std::vector<std::string> checkedNames(std::vector<std::string> names, const char* field, const SdfPath& at,
                                      bool property) {
    const char* forbidden = property ? "/{}[]<>" : "/.{}[]<>";
    for (const auto& n : names)
        if (n.empty() || n.find_first_of(forbidden) != std::string::npos)
            crateCorrupt(fmt::format("invalid name '{}' in {} of <{}>", n, field, at.str()));
    return names;
}

struct LayerBuilder {
    const CrateFile& file;
    CrateValueReader values;
    Layer& layer;

    void field(const SdfPath& path, Spec& spec, const std::string& name, std::uint64_t rep) {
        auto names = [&](bool property) { return checkedNames(values.names(rep), name.c_str(), path, property); };
        if (name == "primChildren") return void(spec.primChildren = names(false));
        if (name == "properties") return void(spec.properties = names(true));
        if (name == "variantSetChildren") return void(spec.variantSetChildren = names(false));
        if (name == "variantChildren") return void(spec.variantChildren = names(false));
        // Sdf's lists of relationship-target and connection specs: the layer model has none.
        if (name == "targetChildren" || name == "connectionChildren") return;
        Value v = values.decode(rep);
        if (name == "specifier" && (spec.specType == SpecType::Prim || spec.specType == SpecType::Variant))
            return void(spec.specifier = specifierOf(v));
        if (name == "typeName" && spec.specType != SpecType::PseudoRoot) return void(v.asString(spec.typeName));
        if (spec.specType == SpecType::PseudoRoot) return metadata(name, std::move(v));
        if (name == "payload") v = payloadListOp(std::move(v));
        // Crate stores fallbacks that usda leaves out: `custom = false`, and the variability of
        // every property (varying for attributes, uniform for relationships). Dropped, so both
        // formats give the same layer.
        if (name == "custom" && v.get<bool>() && !*v.get<bool>()) return;
        if (name == "variability" && v.get<Token>()) {
            const std::string& fallback = spec.specType == SpecType::Relationship ? "uniform" : "varying";
            if (v.get<Token>()->str == fallback) return;
        }
        spec.fields[name] = std::move(v);
    }

    // Pseudo-root fields are layer metadata, under the names the usda parser gives them.
    void metadata(const std::string& name, Value v) {
        if (name == "documentation") return void(layer.metadata["doc"] = std::move(v));
        if (name == "subLayerOffsets") return;  // layer offsets: not composed (usd-subset.md)
        if (name == "subLayers") {
            List assets;
            for (const std::string& s : v.asStringList()) assets.items.push_back(AssetPath{s});
            return void(layer.metadata["subLayers"] = std::move(assets));
        }
        layer.metadata[name] = std::move(v);
    }

    void spec(const CrateSpec& s, std::set<std::string>& seen) {
        const CratePath& at = file.paths[s.path];
        // OU drops such specs with an error, which fails the layer's open.
        if (at.path.empty()) crateCorrupt("a spec has the empty path");
        if (!at.usable) return;
        const auto type = specType(s.type);
        if (!type) return;
        if (!shapeFits(at.path, *type))
            crateCorrupt(fmt::format("spec <{}> is of type {}, which cannot live at that path", at.path.str(),
                                     specTypeName(*type)));
        if (!seen.insert(at.path.str()).second) crateCorrupt(fmt::format("spec <{}> repeated", at.path.str()));
        Spec& spec = layer.specs[at.path];
        spec.specType = *type;
        for (std::size_t i = s.fieldSet; file.fieldSets[i] != kFieldSetEnd; ++i) {
            const CrateField& f = file.fields[file.fieldSets[i]];
            field(at.path, spec, file.tokens[f.token], f.rep);
        }
    }
};

}  // namespace

std::shared_ptr<Layer> readCrate(SharedBytes bytes, const std::string& identifier) {
    auto layer = std::make_shared<Layer>();
    layer->path = identifier;
    layer->specs[SdfPath::absoluteRoot()].specType = SpecType::PseudoRoot;
    try {
        const CrateFile file = readCrateSections(std::move(bytes), identifier);
        LayerBuilder build{file, CrateValueReader(file), *layer};
        std::set<std::string> seen;
        for (const CrateSpec& s : file.specs) build.spec(s, seen);
    } catch (const CrateFormatError& e) {
        throw InputError(identifier, crateErrorMessage(e));
    }
    return layer;
}

}  // namespace heliograph::usd
