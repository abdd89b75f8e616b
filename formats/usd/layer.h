// A USD layer as data: specs addressed by path, each a spec type plus named fields, the way the
// binary crate stores them (SPECS / FIELDSETS), so the text parser and a future USDC reader
// produce the same thing.
#pragma once

#include "formats/usd/value.h"

#include <map>
#include <string>
#include <vector>

namespace heliograph::usd {

enum class SpecType { PseudoRoot, Prim, Attribute, Relationship, VariantSet, Variant };
enum class Specifier { Def, Over, Class };

struct TextPos {
    int line = 0;
    int column = 0;
};

struct Spec {
    SpecType specType = SpecType::Prim;
    Specifier specifier = Specifier::Over;  // prims only
    std::string typeName;                   // prim type, or attribute value type ("float3[]")
    // Field names follow Sdf: "default", "timeSamples", "connectionPaths", "targetPaths",
    // "references", "payload", "inherits", "specializes", "variantSetNames", "variantSelection",
    // "apiSchemas", "active", "kind", "interpolation", "variability", "relocates" (legacy prim
    // relocates: a List of (source, target) SdfPath tuples, made absolute; an empty target
    // relocates to nowhere), "primOrder" / "propertyOrder" (reorder statements), ... and any
    // unknown metadata.
    std::map<std::string, Value> fields;
    std::map<std::string, TextPos> fieldPos;  // where each field was authored (text layers)
    // Child lists (Sdf's primChildren / properties / variantSetChildren / variantChildren).
    std::vector<std::string> primChildren;
    std::vector<std::string> properties;
    std::vector<std::string> variantSetChildren;  // on prims and variants
    std::vector<std::string> variantChildren;     // on variant sets
    TextPos pos;

    const Value* field(const std::string& name) const {
        auto it = fields.find(name);
        return it == fields.end() ? nullptr : &it->second;
    }
};

struct Layer {
    std::string path;  // identifier: a file path, or "pkg.usdz[inner.usda]" for a package member
    // Pseudo-root fields (upAxis, subLayers, expressionVariables, "layerRelocates": the layer
    // metadata `relocates`, stored like a prim's "relocates" field, ...).
    std::map<std::string, Value> metadata;
    std::map<std::string, TextPos> metadataPos;  // where each layer metadata field was authored
    std::vector<TextPos> subLayerPos;            // one per subLayers entry
    std::map<SdfPath, Spec> specs;          // "/" is the pseudo-root, listing root prims
    // What a reader of another format (MaterialX) left out, one diagnostic line each; the stage
    // that opens the layer passes them on as its warnings.
    std::vector<std::string> warnings;

    const Spec* spec(const SdfPath& p) const {
        auto it = specs.find(p);
        return it == specs.end() ? nullptr : &it->second;
    }
    const Value* meta(const std::string& key) const {
        auto it = metadata.find(key);
        return it == metadata.end() ? nullptr : &it->second;
    }
    std::string defaultPrim() const;
};

}  // namespace heliograph::usd
