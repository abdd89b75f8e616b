#include "formats/usd/parser.h"

#include <fmt/format.h>

#include <algorithm>

#include "formats/usd/parser_checks.h"
#include "formats/usd/parser_grammar.h"
#include "formats/usd/parser_header.h"
#include "formats/usd/parser_integers.h"
#include "pipeline/core/error.h"

namespace heliograph::usd {

bool isListOpKeyword(std::string_view w) {
    return w == "prepend" || w == "append" || w == "delete" || w == "add" || w == "reorder";
}

Parser::DepthGuard::DepthGuard(Parser& parser, const Tok& at) : p(parser) {
    if (++p.depth_ > kMaxNestingDepth) p.lex_.fail(at, fmt::format("nesting deeper than {} levels", kMaxNestingDepth));
}

const ValueType& Parser::checkTypeName(const Tok& at, const std::string& typeName, bool inDictionary) {
    bool isArray = typeName.size() > 2 && typeName.compare(typeName.size() - 2, 2, "[]") == 0;
    const ValueType* t =
        findValueType(isArray ? std::string_view(typeName).substr(0, typeName.size() - 2) : std::string_view(typeName));
    if (!t || (isArray && !t->arrays) || (t->dictionaryOnly && !inDictionary))
        lex_.fail(at, unknownTypeMessage(typeName, inDictionary));
    return *t;
}

void Parser::checkIntegerLiteral(const Tok& t) {
    if (!intType_) return;
    std::string error = integerLiteralError(t.text, intType_->ints, *intName_, *intTypeName_);
    if (!error.empty()) lex_.fail(t, error);
}

void Parser::checkType(const std::string& typeName, const Value& v, const Tok& at, const std::string& name) {
    std::string error = valueTypeError(typeName, v, name);
    if (!error.empty()) lex_.fail(at, error);
}

void Parser::unexpected(const Tok& t, const char* expected) {
    if (t.kind == TokKind::End) lex_.fail(t, fmt::format("unexpected end of file, expected {}", expected));
    lex_.fail(t, fmt::format("unexpected '{}', expected {}", t.text, expected));
}

Tok Parser::expectPunct(char c, const char* context) {
    Tok t = lex_.next();
    if (t.kind != TokKind::Punct || t.text[0] != c) {
        if (t.kind == TokKind::End)
            lex_.fail(t, fmt::format("unterminated {}: expected '{}' before end of file", context, c));
        lex_.fail(t, fmt::format("unexpected '{}', expected '{}' in {}", t.text, c, context));
    }
    return t;
}

Tok Parser::expectIdent(const char* what) {
    Tok t = lex_.next();
    if (t.kind != TokKind::Ident) unexpected(t, what);
    return t;
}

std::string Parser::expectString(const char* what) {
    Tok t = lex_.next();
    if (t.kind != TokKind::String) unexpected(t, what);
    return lex_.decodeString(t);
}

void Parser::parseLayer() {
    Spec& root = layer_.specs[SdfPath::absoluteRoot()];
    root.specType = SpecType::PseudoRoot;
    if (lex_.peekPunct('(')) parseLayerMetadata();
    for (;;) {
        const Tok& t = lex_.peek();
        if (t.kind == TokKind::End) break;
        if (t.kind == TokKind::Punct && t.text[0] == ';') {
            lex_.next();
            continue;
        }
        if (t.kind == TokKind::Ident && (t.text == "def" || t.text == "over" || t.text == "class")) {
            parsePrim(SdfPath::absoluteRoot(), root.primChildren);
            continue;
        }
        unexpected(t, "'def', 'over' or 'class'");
    }
}

void Parser::parseLayerMetadata() {
    Tok open = expectPunct('(', "layer metadata");
    DepthGuard guard(*this, open);
    for (;;) {
        Tok t = lex_.peek();
        if (t.kind == TokKind::End) lex_.fail(open, "unterminated layer metadata: missing ')'");
        if (acceptPunct(')')) break;
        if (acceptPunct(';')) continue;
        if (t.kind == TokKind::String) {
            lex_.next();
            layer_.metadata["doc"] = lex_.decodeString(t);
            continue;
        }
        Tok key = expectIdent("layer metadata key");
        if (isListOpKeyword(key.text)) key = expectIdent("layer metadata key");
        expectPunct('=', "layer metadata");
        if (key.text == "subLayers") {
            layer_.metadataPos["subLayers"] = {key.line, key.column};
            parseSubLayers();
            continue;
        }
        // Layer-metadata relocates are Sdf's "layerRelocates" field.
        std::string name = key.text == "relocates" ? "layerRelocates" : std::string(key.text);
        layer_.metadataPos[name] = {key.line, key.column};
        if (key.text == "relocates") {
            layer_.metadata[name] = parseRelocates(SdfPath::absoluteRoot());
            continue;
        }
        Value v = parseValue();
        layer_.metadata[name] = std::move(v);
    }
}

void Parser::parseSubLayers() {
    Tok lb = expectPunct('[', "subLayers");
    List list;
    while (!acceptPunct(']')) {
        Tok item = lex_.next();
        // Sdf's grammar takes only asset references here (layer_ref: @path@), never strings.
        if (item.kind == TokKind::Asset) {
            list.items.push_back(AssetPath{std::string(item.text)});
            layer_.subLayerPos.push_back({item.line, item.column});
        } else if (item.kind == TokKind::End) {
            lex_.fail(lb, "unterminated subLayers list: missing ']'");
        } else {
            unexpected(item, "asset path in subLayers");
        }
        if (lex_.peekPunct('(')) skipLayerOffset();
        acceptPunct(',');
    }
    layer_.metadata["subLayers"] = std::move(list);
}

Value Parser::parseRelocates(const SdfPath& anchor) {
    Tok open = expectPunct('{', "relocates");
    DepthGuard guard(*this, open);
    List list;
    for (;;) {
        Tok t = lex_.next();
        if (t.kind == TokKind::End) lex_.fail(open, "unterminated relocates: missing '}'");
        if (t.kind == TokKind::Punct && t.text[0] == '}') break;
        if (t.kind == TokKind::Punct && t.text[0] == ',') continue;
        if (t.kind != TokKind::Path) unexpected(t, "relocation source path");
        expectPunct(':', "relocates");
        Tok target = lex_.next();
        if (target.kind != TokKind::Path) unexpected(target, "relocation target path");
        List pair;
        pair.tuple = true;
        pair.items.push_back(toPath(t, anchor));
        pair.items.push_back(toPath(target, anchor));
        list.items.push_back(std::move(pair));
    }
    return list;
}

void Parser::parsePrim(const SdfPath& parentPath, std::vector<std::string>& siblings) {
    Tok spec = lex_.next();
    DepthGuard guard(*this, spec);
    Specifier specifier = spec.text == "def"    ? Specifier::Def
                          : spec.text == "over" ? Specifier::Over
                                                : Specifier::Class;
    std::string typeName;
    Tok t = lex_.next();
    if (t.kind == TokKind::Ident) {
        typeName = std::string(t.text);
        // Types are plain identifiers; tolerate dotted schema names written by some exporters.
        while (lex_.peekPunct('.')) {
            lex_.next();
            typeName += "." + std::string(expectIdent("type name").text);
        }
        t = lex_.next();
    }
    if (t.kind != TokKind::String) unexpected(t, "prim name string");
    std::string name = lex_.decodeString(t);
    if (name.empty() || name.find_first_of("/.{}[]<>") != std::string::npos)
        lex_.fail(t, fmt::format("invalid prim name \"{}\"", name));
    SdfPath path = parentPath.appendChild(name);
    bool existed = layer_.specs.count(path) != 0;
    Spec& s = layer_.specs[path];
    if (existed && s.specType == SpecType::Prim) lex_.fail(t, fmt::format("duplicate prim <{}>", path.str()));
    s.specType = SpecType::Prim;
    s.specifier = specifier;
    s.typeName = typeName;
    s.pos = {spec.line, spec.column};
    siblings.push_back(name);
    if (lex_.peekPunct('(')) parsePrimMetadata(s, path.stripVariantSelections());
    Tok open = expectPunct('{', "prim");
    parsePrimBody(path, layer_.specs[path]);
    (void)open;
}

void Parser::parsePrimMetadata(Spec& spec, const SdfPath& anchor) {
    Tok open = expectPunct('(', "prim metadata");
    DepthGuard guard(*this, open);
    for (;;) {
        const Tok& t = lex_.peek();
        if (t.kind == TokKind::End) lex_.fail(open, "unterminated prim metadata: missing ')'");
        if (acceptPunct(')')) break;
        if (acceptPunct(';')) continue;
        parseMetadataEntry(spec, anchor, true);
    }
}

void Parser::storeListOp(Spec& spec, const std::string& field, std::string_view op, Value items, const Tok& at) {
    ValueList list;
    if (auto* l = items.get<List>())
        list = l->items;
    else if (!items.isNone())
        list.push_back(std::move(items));
    ListOp merged;
    if (const Value* old = spec.field(field); old && old->listOp()) merged = *old->listOp();
    if (op.empty()) {
        merged.isExplicit = true;
        merged.explicitItems = std::move(list);
    } else if (op == "prepend")
        merged.prepended = std::move(list);
    else if (op == "append")
        merged.appended = std::move(list);
    else if (op == "delete")
        merged.deleted = std::move(list);
    else if (op == "add")
        merged.added = std::move(list);
    else
        merged.ordered = std::move(list);
    spec.fields[field] = std::make_shared<const ListOp>(std::move(merged));
    spec.fieldPos[field] = {at.line, at.column};
}

void Parser::parseMetadataEntry(Spec& spec, const SdfPath& anchor, bool isPrim) {
    Tok t = lex_.next();
    if (t.kind == TokKind::String) {
        spec.fields["documentation"] = lex_.decodeString(t);
        return;
    }
    if (t.kind != TokKind::Ident) unexpected(t, "metadata key");
    std::string_view op;
    Tok key = t;
    if (isListOpKeyword(t.text) && lex_.peek().kind == TokKind::Ident) {
        op = t.text;
        key = lex_.next();
    }
    expectPunct('=', "metadata");
    std::string k(key.text);
    if (isPrim && (k == "references" || k == "payload")) {
        storeListOp(spec, k, op, parseReferenceList(anchor), key);
    } else if (isPrim && (k == "inherits" || k == "specializes")) {
        storeListOp(spec, k, op, parsePathList(anchor), key);
    } else if (isPrim && k == "variantSets") {
        storeListOp(spec, "variantSetNames", op, parseValue(), key);
    } else if (isPrim && k == "relocates") {
        spec.fields[k] = parseRelocates(anchor);
        spec.fieldPos[k] = {key.line, key.column};
    } else if (isPrim && k == "variants") {
        Value v = parseValue();
        if (!v.dictionary()) lex_.fail(key, "'variants' expects a dictionary of variant selections");
        spec.fields["variantSelection"] = std::move(v);
        spec.fieldPos["variantSelection"] = {key.line, key.column};
    } else if (!op.empty()) {
        storeListOp(spec, k, op, parseValue(), key);
    } else {
        spec.fields[k] = parseValue();
        spec.fieldPos[k] = {key.line, key.column};
    }
}

void Parser::parsePrimBody(const SdfPath& path, Spec& specRef) {
    // `specRef` may be invalidated by map insertions? std::map nodes are stable, so no.
    Spec& spec = specRef;
    for (;;) {
        const Tok& t = lex_.peek();
        if (t.kind == TokKind::End)
            lex_.fail(t, fmt::format("unterminated block: prim <{}> is missing '}}'", path.str()));
        if (acceptPunct('}')) return;
        if (acceptPunct(';')) continue;
        if (t.kind != TokKind::Ident) unexpected(t, "prim, property or '}'");
        std::string_view w = t.text;
        if (w == "def" || w == "over" || w == "class") {
            parsePrim(path, spec.primChildren);
        } else if (w == "variantSet") {
            parseVariantSet(path, spec);
        } else if (w == "reorder") {
            Tok kw = lex_.next();
            const Tok& what = lex_.peek();
            if (what.kind == TokKind::Ident && (what.text == "nameChildren" || what.text == "properties")) {
                Tok n = lex_.next();
                expectPunct('=', "reorder");
                spec.fields[n.text == "nameChildren" ? "primOrder" : "propertyOrder"] = parseValue();
            } else {
                parseProperty(path, spec, kw.text);
            }
        } else if (isListOpKeyword(w)) {
            Tok kw = lex_.next();
            parseProperty(path, spec, kw.text);
        } else {
            parseProperty(path, spec, {});
        }
    }
}

void Parser::parseVariantSet(const SdfPath& primPath, Spec& primSpec) {
    Tok kw = lex_.next();
    DepthGuard guard(*this, kw);
    std::string setName = expectString("variant set name");
    expectPunct('=', "variantSet");
    Tok open = expectPunct('{', "variantSet");
    if (std::find(primSpec.variantSetChildren.begin(), primSpec.variantSetChildren.end(), setName) ==
        primSpec.variantSetChildren.end())
        primSpec.variantSetChildren.push_back(setName);
    SdfPath setPath = primPath.appendVariantSelection(setName, "");
    Spec& setSpec = layer_.specs[setPath];
    setSpec.specType = SpecType::VariantSet;
    setSpec.pos = {kw.line, kw.column};
    for (;;) {
        Tok t = lex_.next();
        if (t.kind == TokKind::End)
            lex_.fail(open, fmt::format("unterminated block: variantSet \"{}\" is missing '}}'", setName));
        if (t.kind == TokKind::Punct && t.text[0] == '}') break;
        if (t.kind == TokKind::Punct && (t.text[0] == ';' || t.text[0] == ',')) continue;
        if (t.kind != TokKind::String) unexpected(t, "variant name string");
        std::string variant = lex_.decodeString(t);
        SdfPath vpath = primPath.appendVariantSelection(setName, variant);
        Spec& vs = layer_.specs[vpath];
        vs.specType = SpecType::Variant;
        vs.specifier = Specifier::Over;
        vs.pos = {t.line, t.column};
        setSpec.variantChildren.push_back(variant);
        if (lex_.peekPunct('(')) parsePrimMetadata(vs, primPath.stripVariantSelections());
        expectPunct('{', "variant");
        DepthGuard inner(*this, t);
        parsePrimBody(vpath, vs);
    }
}

Spec& Parser::propertySpec(const SdfPath& primPath, Spec& primSpec, const std::string& name, SpecType type) {
    SdfPath p = primPath.appendProperty(name);
    auto [it, inserted] = layer_.specs.try_emplace(p);
    if (inserted) {
        it->second.specType = type;
        primSpec.properties.push_back(name);
    }
    return it->second;
}

void Parser::parseProperty(const SdfPath& primPath, Spec& primSpec, std::string_view listOp) {
    bool custom = false;
    std::string variability;
    Tok t = lex_.next();
    for (;;) {
        if (t.kind != TokKind::Ident) unexpected(t, "property type");
        if (t.text == "custom") {
            custom = true;
            t = lex_.next();
            continue;
        }
        if (t.text == "uniform" || t.text == "config" || t.text == "varying") {
            variability = std::string(t.text);
            t = lex_.next();
            continue;
        }
        break;
    }
    if (t.text == "rel") return parseRelationship(primPath, primSpec, listOp, custom);
    Tok typeTok = t;
    std::string typeName(t.text);
    if (lex_.peekPunct('[')) {
        lex_.next();
        expectPunct(']', "array type");
        typeName += "[]";
    }
    Tok nameTok = lex_.next();
    if (nameTok.kind != TokKind::Ident) unexpected(nameTok, "attribute name");
    std::string name(nameTok.text);
    // name.connect / name.timeSamples / name.default (and dotted namespaces some tools write).
    std::string suffix;
    while (lex_.peekPunct('.')) {
        lex_.next();
        Tok s = expectIdent("'connect' or 'timeSamples'");
        if (s.text == "connect" || s.text == "timeSamples" || s.text == "default" || s.text == "spline") {
            suffix = std::string(s.text);
            break;
        }
        name += "." + std::string(s.text);
    }
    const ValueType& valueType = checkTypeName(typeTok, typeName, false);
    Spec& spec = propertySpec(primPath, primSpec, name, SpecType::Attribute);
    if (spec.typeName.empty()) spec.typeName = typeName;
    if (spec.pos.line == 0) spec.pos = {typeTok.line, typeTok.column};
    if (custom) spec.fields["custom"] = true;
    if (!variability.empty()) spec.fields["variability"] = Token{variability};
    SdfPath anchor = primPath.stripVariantSelections();
    if (suffix == "connect") {
        expectPunct('=', "connection");
        storeListOp(spec, "connectionPaths", listOp, parsePathList(anchor), nameTok);
    } else if (suffix == "timeSamples") {
        expectPunct('=', "timeSamples");
        Tok open = expectPunct('{', "timeSamples");
        IntegerContext ints(*this, valueType, typeName, name);
        spec.fields["timeSamples"] = parseTimeSamples(open);
        spec.fieldPos["timeSamples"] = {nameTok.line, nameTok.column};
    } else if (acceptPunct('=')) {
        Tok at = lex_.peek();
        Value v;
        {
            IntegerContext ints(*this, valueType, typeName, name);
            v = parseValue();
        }
        checkType(typeName, v, at, name);
        spec.fields["default"] = std::move(v);
        spec.fieldPos["default"] = {at.line, at.column};
    }
    if (lex_.peekPunct('(')) parsePropertyMetadata(spec, anchor);
}

void Parser::parseRelationship(const SdfPath& primPath, Spec& primSpec, std::string_view listOp, bool custom) {
    Tok nameTok = lex_.next();
    if (nameTok.kind != TokKind::Ident) unexpected(nameTok, "relationship name");
    std::string name(nameTok.text);
    while (lex_.peekPunct('.')) {
        lex_.next();
        Tok s = expectIdent("relationship name");
        if (s.text == "default" || s.text == "connect") break;
        name += "." + std::string(s.text);
    }
    Spec& spec = propertySpec(primPath, primSpec, name, SpecType::Relationship);
    if (spec.pos.line == 0) spec.pos = {nameTok.line, nameTok.column};
    if (custom) spec.fields["custom"] = true;
    SdfPath anchor = primPath.stripVariantSelections();
    if (acceptPunct('=')) storeListOp(spec, "targetPaths", listOp, parsePathList(anchor), nameTok);
    if (lex_.peekPunct('(')) parsePropertyMetadata(spec, anchor);
}

void Parser::parsePropertyMetadata(Spec& spec, const SdfPath& anchor) {
    Tok open = expectPunct('(', "property metadata");
    DepthGuard guard(*this, open);
    for (;;) {
        const Tok& t = lex_.peek();
        if (t.kind == TokKind::End) lex_.fail(open, "unterminated property metadata: missing ')'");
        if (acceptPunct(')')) break;
        if (acceptPunct(';')) continue;
        parseMetadataEntry(spec, anchor, false);
    }
}

std::shared_ptr<Layer> parseUsda(std::string_view text, const std::string& identifier) {
    auto layer = std::make_shared<Layer>();
    layer->path = identifier;
    if (text.size() >= 3 && static_cast<unsigned char>(text[0]) == 0xEF &&
        static_cast<unsigned char>(text[1]) == 0xBB && static_cast<unsigned char>(text[2]) == 0xBF)
        text.remove_prefix(3);
    if (text.substr(0, 8) == "PXR-USDC")
        throw InputError(identifier, "a binary USD (crate) file, not usda text (readLayer reads both)");
    checkUsdaHeader(text, identifier);
    Parser parser(text, identifier, *layer);
    parser.parseLayer();
    return layer;
}

}  // namespace heliograph::usd
