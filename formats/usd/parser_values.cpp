// The value rules of the usda grammar: numbers, tuples, arrays, dictionaries, time samples,
// reference and path lists.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <memory>

#include "formats/usd/parser_grammar.h"

namespace heliograph::usd {

namespace {
// Values in an array or tuple are separated by exactly one ','; a trailing one is allowed:
// "[1 2]" and "[1,, 2]" are errors. One instance tracks one list.
struct ListSeparators {
    const Lexer& lex;
    char close;        // ']' or ')'
    const char* what;  // "array" or "tuple"
    bool wantValue = true;
    void value(const Tok& t) {
        if (!wantValue) lex.fail(t, fmt::format("expected ',' or '{}' between {} values", close, what));
        wantValue = false;
    }
    void comma(const Tok& t) {
        if (wantValue) lex.fail(t, "unexpected ',', expected a value before ','");
        wantValue = true;
    }
};
}  // namespace

double Parser::toDouble(std::string_view s, bool& integral) {
    double d = 0.0;
    const char* b = s.data();
    const char* e = b + s.size();
    if (*b == '+') ++b;
    auto r = std::from_chars(b, e, d);
    if (r.ec == std::errc::result_out_of_range) {
        d = (*b == '-') ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
    }
    for (const char* p = b; p < e; ++p)
        if (*p == '.' || *p == 'e' || *p == 'E' || *p == 'i' || *p == 'n') integral = false;
    if (s == "-0") integral = false;
    return d;
}

void Parser::skipLayerOffset() {
    Tok open = expectPunct('(', "layer offset");
    for (;;) {
        Tok t = lex_.next();
        if (t.kind == TokKind::End) lex_.fail(open, "unterminated layer offset: missing ')'");
        if (t.kind == TokKind::Punct && t.text[0] == ')') return;
    }
}

Value Parser::parsePathList(const SdfPath& anchor) {
    Tok t = lex_.next();
    if (t.kind == TokKind::Path) return toPath(t, anchor);
    if (t.kind == TokKind::Ident && t.text == "None") return Value{};
    if (t.kind == TokKind::Punct && t.text[0] == '[') {
        List list;
        for (;;) {
            Tok i = lex_.next();
            if (i.kind == TokKind::Punct && i.text[0] == ']') break;
            if (i.kind == TokKind::Punct && i.text[0] == ',') continue;
            if (i.kind == TokKind::End) lex_.fail(t, "unterminated path list: missing ']'");
            if (i.kind != TokKind::Path) unexpected(i, "path");
            list.items.push_back(toPath(i, anchor));
        }
        return list;
    }
    unexpected(t, "path, list of paths or None");
}

Reference Parser::parseReferenceItem(const Tok& t, const SdfPath& anchor) {
    Reference r;
    r.line = t.line;
    r.column = t.column;
    if (t.kind == TokKind::Asset || t.kind == TokKind::String) {
        r.assetPath = t.kind == TokKind::String ? lex_.decodeString(t) : std::string(t.text);
        if (lex_.peek().kind == TokKind::Path) r.primPath = toPath(lex_.next(), SdfPath("/"));
    } else if (t.kind == TokKind::Path) {
        r.primPath = toPath(t, anchor);
    } else {
        unexpected(t, "reference (@asset@, @asset@</path> or </path>)");
    }
    if (lex_.peekPunct('(')) {
        Tok open = lex_.next();
        for (;;) {
            Tok k = lex_.next();
            if (k.kind == TokKind::End) lex_.fail(open, "unterminated layer offset: missing ')'");
            if (k.kind == TokKind::Punct && k.text[0] == ')') break;
            if (k.kind == TokKind::Ident && (k.text == "offset" || k.text == "scale")) {
                expectPunct('=', "layer offset");
                Tok n = lex_.next();
                bool integral = true;
                if (n.kind != TokKind::Number) unexpected(n, "number");
                (k.text == "offset" ? r.offset : r.scale) = toDouble(n.text, integral);
            } else if (k.kind == TokKind::Ident) {
                // customData = {...} on a reference: parse and drop.
                expectPunct('=', "reference metadata");
                parseValue();
            }
        }
    }
    return r;
}

Value Parser::parseReferenceList(const SdfPath& anchor) {
    Tok t = lex_.next();
    if (t.kind == TokKind::Ident && t.text == "None") return Value{};
    if (t.kind == TokKind::Punct && t.text[0] == '[') {
        List list;
        for (;;) {
            Tok i = lex_.next();
            if (i.kind == TokKind::Punct && i.text[0] == ']') break;
            if (i.kind == TokKind::Punct && i.text[0] == ',') continue;
            if (i.kind == TokKind::End) lex_.fail(t, "unterminated reference list: missing ']'");
            list.items.push_back(parseReferenceItem(i, anchor));
        }
        return list;
    }
    return parseReferenceItem(t, anchor);
}

Value Parser::parseNumberToken(const Tok& t) {
    bool integral = true;
    double d = toDouble(t.text, integral);
    if (integral) {
        std::int64_t i = 0;
        const char* b = t.text.data();
        if (*b == '+') ++b;
        auto r = std::from_chars(b, t.text.data() + t.text.size(), i);
        if (r.ec == std::errc()) return i;
        // Beyond int64 (uint64 values): keep as double.
    }
    return d;
}

void Parser::checkPathText(const Tok& t) const {
    int braces = 0;
    for (unsigned char c : t.text) {
        braces += c == '{' ? 1 : c == '}' ? -1 : 0;
        // Identifiers (ASCII or UTF-8), namespaces, '.', '..', '/', variant selections
        // ({set = sel}: spaces allowed inside, selections may hold '-' and '|'), targets ([...]).
        bool ok = c >= 0x80 || std::isalnum(c) || (braces > 0 && std::isspace(c)) ||
                  std::string_view("_:./{}=[]-|").find(char(c)) != std::string_view::npos;
        if (!ok) lex_.fail(t, "'<" + std::string(t.text) + ">' is not a scene path");
    }
}

Value Parser::parseValue() {
    Tok t = lex_.next();
    switch (t.kind) {
        case TokKind::Number:
            checkIntegerLiteral(t);
            return parseNumberToken(t);
        case TokKind::String:
            return lex_.decodeString(t);
        case TokKind::Asset:
            return AssetPath{std::string(t.text)};
        case TokKind::Path:
            return SdfPath(std::string(t.text));
        case TokKind::Ident:
            if (t.text == "true") return true;
            if (t.text == "false") return false;
            if (t.text == "None") return Value{};
            if (t.text == "inf" || t.text == "nan") {
                checkIntegerLiteral(t);
                return t.text == "inf" ? std::numeric_limits<double>::infinity()
                                       : std::numeric_limits<double>::quiet_NaN();
            }
            // Bare identifiers appear as values of a few legacy metadata keys (permission = public).
            if (lex_.peek().kind != TokKind::Punct || lex_.peek().text[0] != '=') return Token{std::string(t.text)};
            unexpected(t, "value");
        case TokKind::Punct:
            if (t.text[0] == '[') return parseArray(t);
            if (t.text[0] == '(') return parseTuple(t);
            if (t.text[0] == '{') return parseDictionary(t);
            unexpected(t, "value");
        case TokKind::End:
            unexpected(t, "value");
    }
    unexpected(t, "value");
}

void Parser::parseNumericTupleInto(std::vector<double>& out, bool& integral, const Tok& open) {
    DepthGuard guard(*this, open);
    ListSeparators sep{lex_, ')', "tuple"};
    for (;;) {
        Tok t = lex_.next();
        if (t.kind == TokKind::Number) {
            sep.value(t);
            checkIntegerLiteral(t);
            out.push_back(toDouble(t.text, integral));
        } else if (t.kind == TokKind::Punct) {
            char c = t.text[0];
            if (c == ')') return;
            if (c == ',') {
                sep.comma(t);
                continue;
            }
            if (c == '(') {
                sep.value(t);
                parseNumericTupleInto(out, integral, t);
                continue;
            }
            unexpected(t, "number or ')'");
        } else if (t.kind == TokKind::Ident && (t.text == "inf" || t.text == "nan")) {
            sep.value(t);
            checkIntegerLiteral(t);
            integral = false;
            out.push_back(t.text == "inf" ? std::numeric_limits<double>::infinity()
                                          : std::numeric_limits<double>::quiet_NaN());
        } else if (t.kind == TokKind::End) {
            lex_.fail(open, "unterminated tuple: missing ')'");
        } else {
            unexpected(t, "number");
        }
    }
}

Value Parser::parseTuple(const Tok& open) {
    DepthGuard guard(*this, open);
    const Tok& first = lex_.peek();
    if (first.kind == TokKind::Number || (first.kind == TokKind::Punct && first.text[0] == '(') ||
        (first.kind == TokKind::Ident && (first.text == "inf" || first.text == "nan"))) {
        NumArray a;
        a.tuple = true;
        parseNumericTupleInto(a.data, a.integral, open);
        a.width = static_cast<int>(a.data.size());
        return a;
    }
    List list = parseValueList(open, ')', "tuple");
    list.tuple = true;
    return list;
}

Value Parser::parseArray(const Tok& open) {
    DepthGuard guard(*this, open);
    const Tok& first = lex_.peek();
    bool numeric = first.kind == TokKind::Number || (first.kind == TokKind::Punct && first.text[0] == '(') ||
                   (first.kind == TokKind::Ident && (first.text == "inf" || first.text == "nan"));
    if (numeric) {
        // Fast path for the big arrays (points, indices): numbers go straight into one vector.
        NumArray a;
        a.width = 0;
        std::size_t elements = 0;
        ListSeparators sep{lex_, ']', "array"};
        for (;;) {
            Tok t = lex_.next();
            if (t.kind == TokKind::Number) {
                sep.value(t);
                checkIntegerLiteral(t);
                a.data.push_back(toDouble(t.text, a.integral));
                ++elements;
                if (a.width == 0)
                    a.width = 1;
                else if (a.width != 1)
                    lex_.fail(t, "array mixes numbers and tuples");
            } else if (t.kind == TokKind::Punct) {
                char c = t.text[0];
                if (c == ']') break;
                if (c == ',') {
                    sep.comma(t);
                    continue;
                }
                if (c != '(') unexpected(t, "number, tuple or ']'");
                sep.value(t);
                std::size_t before = a.data.size();
                parseNumericTupleInto(a.data, a.integral, t);
                int w = static_cast<int>(a.data.size() - before);
                if (a.width == 0)
                    a.width = w;
                else if (w != a.width)
                    lex_.fail(t, fmt::format("tuple of {} values in an array of {}-tuples", w, a.width));
                ++elements;
            } else if (t.kind == TokKind::Ident && (t.text == "inf" || t.text == "nan")) {
                sep.value(t);
                checkIntegerLiteral(t);
                a.integral = false;
                a.data.push_back(t.text == "inf" ? std::numeric_limits<double>::infinity()
                                                 : std::numeric_limits<double>::quiet_NaN());
                ++elements;
                if (a.width == 0) a.width = 1;
            } else if (t.kind == TokKind::End) {
                lex_.fail(open, "unterminated array: missing ']'");
            } else {
                unexpected(t, "number");
            }
        }
        if (a.width == 0) a.width = 1;
        return a;
    }
    return parseValueList(open, ']', "array");
}

List Parser::parseValueList(const Tok& open, char close, const char* what) {
    List list;
    ListSeparators sep{lex_, close, what};
    for (;;) {
        const Tok& t = lex_.peek();
        if (t.kind == TokKind::End) lex_.fail(open, fmt::format("unterminated {}: missing '{}'", what, close));
        if (acceptPunct(close)) break;
        if (lex_.peekPunct(',')) {
            sep.comma(lex_.next());
            continue;
        }
        sep.value(t);
        list.items.push_back(parseValue());
    }
    return list;
}

Value Parser::parseDictionary(const Tok& open) {
    DepthGuard guard(*this, open);
    auto dict = std::make_shared<Dictionary>();
    for (;;) {
        Tok t = lex_.next();
        if (t.kind == TokKind::End) lex_.fail(open, "unterminated dictionary: missing '}'");
        if (t.kind == TokKind::Punct && t.text[0] == '}') break;
        if (t.kind == TokKind::Punct && (t.text[0] == ';' || t.text[0] == ',')) continue;
        if (t.kind != TokKind::Ident) unexpected(t, "dictionary value type");
        std::string type(t.text);
        if (lex_.peekPunct('[')) {
            lex_.next();
            expectPunct(']', "array type");
            type += "[]";
        }
        Tok key = lex_.next();
        if (key.kind != TokKind::Ident && key.kind != TokKind::String) unexpected(key, "dictionary key");
        const ValueType& valueType = checkTypeName(t, type, true);
        std::string k = key.kind == TokKind::String ? lex_.decodeString(key) : std::string(key.text);
        expectPunct('=', "dictionary");
        Tok at = lex_.peek();
        Value v;
        {
            IntegerContext ints(*this, valueType, type, k);
            v = parseValue();
        }
        if (type == "dictionary") {
            if (!v.dictionary()) lex_.fail(at, fmt::format("wrong value type for '{}': expected dictionary", k));
        } else {
            checkType(type, v, at, k);
        }
        dict->entries[k] = std::move(v);
    }
    return std::shared_ptr<const Dictionary>(std::move(dict));
}

Value Parser::parseTimeSamples(const Tok& open) {
    DepthGuard guard(*this, open);
    auto ts = std::make_shared<TimeSamples>();
    for (;;) {
        Tok t = lex_.next();
        if (t.kind == TokKind::End) lex_.fail(open, "unterminated timeSamples: missing '}'");
        if (t.kind == TokKind::Punct && t.text[0] == '}') break;
        if (t.kind == TokKind::Punct && t.text[0] == ',') continue;
        if (t.kind != TokKind::Number) unexpected(t, "time code");
        bool integral = true;
        double time = toDouble(t.text, integral);
        expectPunct(':', "timeSamples");
        ts->samples.push_back({time, parseValue()});
    }
    std::stable_sort(ts->samples.begin(), ts->samples.end(),
                     [](const TimeSample& a, const TimeSample& b) { return a.time < b.time; });
    return std::shared_ptr<const TimeSamples>(std::move(ts));
}

}  // namespace heliograph::usd
