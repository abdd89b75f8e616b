// The usda grammar (OU pxr/usd/sdf/textFileFormat.yy, subset in usd-subset.md) as a recursive
// descent over Lexer tokens, filling one Layer. Internal to the parser: parser.cpp holds the
// layer, prim and property rules, parser_values.cpp the value rules.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "formats/usd/layer.h"
#include "formats/usd/lexer.h"
#include "formats/usd/parser.h"
#include "formats/usd/parser_types.h"

namespace heliograph::usd {

bool isListOpKeyword(std::string_view w);

class Parser {
public:
    Parser(std::string_view text, const std::string& identifier, Layer& layer)
        : lex_(text, identifier), layer_(layer) {}

    void parseLayer();

private:
    struct DepthGuard {
        Parser& p;
        DepthGuard(Parser& parser, const Tok& at);
        ~DepthGuard() { --p.depth_; }
    };

    // While alive, every number parsed belongs to a value of `type` named `name`.
    struct IntegerContext {
        Parser& p;
        const ValueType* savedType;
        const std::string* savedTypeName;
        const std::string* savedName;
        IntegerContext(Parser& parser, const ValueType& type, const std::string& typeName, const std::string& name)
            : p(parser), savedType(p.intType_), savedTypeName(p.intTypeName_), savedName(p.intName_) {
            p.intType_ = &type;
            p.intTypeName_ = &typeName;
            p.intName_ = &name;
        }
        ~IntegerContext() {
            p.intType_ = savedType;
            p.intTypeName_ = savedTypeName;
            p.intName_ = savedName;
        }
    };

    Tok expectPunct(char c, const char* context);
    Tok expectIdent(const char* what);
    std::string expectString(const char* what);
    bool acceptPunct(char c) {
        if (lex_.peekPunct(c)) {
            lex_.next();
            return true;
        }
        return false;
    }
    [[noreturn]] void unexpected(const Tok& t, const char* expected);

    // parser.cpp: layer, prims, properties, metadata.
    void parseLayerMetadata();
    void parseSubLayers();
    // `{ <source>: <target>, ... }` (layer or prim relocates), paths made absolute against
    // `anchor`; stored as a List of (source, target) tuples.
    Value parseRelocates(const SdfPath& anchor);
    void parsePrim(const SdfPath& parentPath, std::vector<std::string>& siblings);
    void parsePrimMetadata(Spec& spec, const SdfPath& primPath);
    void parsePrimBody(const SdfPath& path, Spec& spec);
    void parseVariantSet(const SdfPath& primPath, Spec& primSpec);
    void parseProperty(const SdfPath& primPath, Spec& primSpec, std::string_view listOp);
    void parseRelationship(const SdfPath& primPath, Spec& primSpec, std::string_view listOp, bool custom);
    void parsePropertyMetadata(Spec& spec, const SdfPath& anchor);
    void parseMetadataEntry(Spec& spec, const SdfPath& anchor, bool isPrim);
    Spec& propertySpec(const SdfPath& primPath, Spec& primSpec, const std::string& name, SpecType type);
    void storeListOp(Spec& spec, const std::string& field, std::string_view op, Value items, const Tok& at);

    // parser_values.cpp: values.
    Value parseValue();
    Value parseNumberToken(const Tok& t);
    Value parseArray(const Tok& open);
    Value parseTuple(const Tok& open);
    // The items of a non-numeric array or tuple up to `close`, after its opening token.
    List parseValueList(const Tok& open, char close, const char* what);
    void parseNumericTupleInto(std::vector<double>& out, bool& integral, const Tok& open);
    Value parseDictionary(const Tok& open);
    Value parseTimeSamples(const Tok& open);
    Value parseReferenceList(const SdfPath& anchor);
    Reference parseReferenceItem(const Tok& t, const SdfPath& anchor);
    Value parsePathList(const SdfPath& anchor);
    void skipLayerOffset();

    // Refuses a value whose shape does not fit `typeName` (parser_checks.h) at `at`.
    void checkType(const std::string& typeName, const Value& v, const Tok& at, const std::string& name);
    // Refuses a type name OpenUSD does not register (`flaot`, `opaque[]`, `dictionary` outside a
    // dictionary) at `at`. Returns the type.
    const ValueType& checkTypeName(const Tok& at, const std::string& typeName, bool inDictionary);
    // Refuses a number written for an integer type that is not an integer literal or does not
    // fit the type (parser_integers.h); a no-op outside an IntegerContext or for other types.
    void checkIntegerLiteral(const Tok& t);

    SdfPath toPath(const Tok& t, const SdfPath& anchor) {
        checkPathText(t);
        SdfPath p{std::string(t.text)};
        if (p.empty()) return p;
        return p.makeAbsolute(anchor);
    }
    // Refuses path text that Sdf's path grammar cannot read: whitespace, quotes and the other
    // characters no prim name, property name, variant selection or target path may hold, as
    // Sdf's parser refuses `<not a path>` where a missing layer would only be a warning.
    void checkPathText(const Tok& t) const;
    static double toDouble(std::string_view s, bool& integral);

    Lexer lex_;
    Layer& layer_;
    int depth_ = 0;
    const ValueType* intType_ = nullptr;
    const std::string* intTypeName_ = nullptr;
    const std::string* intName_ = nullptr;
};

}  // namespace heliograph::usd
