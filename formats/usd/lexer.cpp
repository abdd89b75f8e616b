#include "formats/usd/lexer.h"

#include "pipeline/core/error.h"

#include <fmt/format.h>

namespace heliograph::usd {

namespace {
bool isIdentStart(unsigned char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c >= 0x80;
}
bool isIdentChar(unsigned char c) {
    return isIdentStart(c) || (c >= '0' && c <= '9') || c == ':';
}
bool isDigit(char c) { return c >= '0' && c <= '9'; }
}  // namespace

Lexer::Lexer(std::string_view text, std::string file)
    : cur_(text.data()), end_(text.data() + text.size()), lineStart_(text.data()), file_(std::move(file)) {}

void Lexer::failAt(int line, int column, const std::string& message) const {
    throw InputError(SourceLocation{file_, line, column}, message);
}

void Lexer::fail(const Tok& at, const std::string& message) const { failAt(at.line, at.column, message); }

void Lexer::skipSpace() {
    while (cur_ < end_) {
        char c = *cur_;
        if (c == '\n') {
            ++line_;
            lineStart_ = ++cur_;
        } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
            ++cur_;
        } else if (c == '#' || (c == '/' && cur_ + 1 < end_ && cur_[1] == '/')) {
            while (cur_ < end_ && *cur_ != '\n') ++cur_;
        } else if (c == '/' && cur_ + 1 < end_ && cur_[1] == '*') {
            int line = line_, col = column(cur_);
            cur_ += 2;
            for (;;) {
                if (cur_ + 1 >= end_) failAt(line, col, "unterminated comment");
                if (cur_[0] == '*' && cur_[1] == '/') { cur_ += 2; break; }
                if (*cur_ == '\n') { ++line_; lineStart_ = cur_ + 1; }
                ++cur_;
            }
        } else {
            return;
        }
    }
}

Tok Lexer::scan() {
    skipSpace();
    Tok t;
    t.line = line_;
    t.column = column(cur_);
    if (cur_ >= end_) return t;
    const char* start = cur_;
    char c = *cur_;

    // Numbers: [+-]? digits [. digits] [e [+-] digits], or a signed inf/nan.
    if (isDigit(c) || ((c == '-' || c == '+' || c == '.') && cur_ + 1 < end_ &&
                       (isDigit(cur_[1]) || (cur_[1] == '.' && c != '.' && cur_ + 2 < end_ && isDigit(cur_[2]))))) {
        const char* p = cur_;
        if (*p == '-' || *p == '+') ++p;
        while (p < end_ && isDigit(*p)) ++p;
        if (p < end_ && *p == '.') { ++p; while (p < end_ && isDigit(*p)) ++p; }
        if (p < end_ && (*p == 'e' || *p == 'E')) {
            const char* q = p + 1;
            if (q < end_ && (*q == '+' || *q == '-')) ++q;
            if (q < end_ && isDigit(*q)) { p = q; while (p < end_ && isDigit(*p)) ++p; }
        }
        cur_ = p;
        t.kind = TokKind::Number;
        t.text = std::string_view(start, p - start);
        return t;
    }
    if ((c == '-' || c == '+') && end_ - cur_ >= 4 &&
        (std::string_view(cur_ + 1, 3) == "inf" || std::string_view(cur_ + 1, 3) == "nan")) {
        cur_ += 4;
        t.kind = TokKind::Number;
        t.text = std::string_view(start, 4);
        return t;
    }
    if (isIdentStart(static_cast<unsigned char>(c))) {
        const char* p = cur_ + 1;
        while (p < end_ && isIdentChar(static_cast<unsigned char>(*p))) ++p;
        cur_ = p;
        t.kind = TokKind::Ident;
        t.text = std::string_view(start, p - start);
        return t;
    }
    if (c == '"' || c == '\'') {
        bool triple = end_ - cur_ >= 3 && cur_[1] == c && cur_[2] == c;
        const char* p = cur_ + (triple ? 3 : 1);
        const char* body = p;
        for (;;) {
            if (p >= end_) fail(t, "unterminated string");
            if (*p == '\\') {
                t.escaped = true;
                if (p + 1 < end_ && p[1] == '\n') { ++line_; lineStart_ = p + 2; }
                p += 2;
                continue;
            }
            if (*p == '\n') {
                if (!triple) fail(t, "unterminated string");
                ++line_;
                lineStart_ = p + 1;
            }
            if (*p == c && (!triple || (end_ - p >= 3 && p[1] == c && p[2] == c))) break;
            ++p;
        }
        t.kind = TokKind::String;
        t.text = std::string_view(body, p - body);
        cur_ = p + (triple ? 3 : 1);
        return t;
    }
    if (c == '@') {
        bool triple = end_ - cur_ >= 3 && cur_[1] == '@' && cur_[2] == '@';
        const char* p = cur_ + (triple ? 3 : 1);
        const char* body = p;
        for (;;) {
            if (p >= end_ || *p == '\n') fail(t, "unterminated asset path");
            if (triple && *p == '\\' && end_ - p >= 4 && p[1] == '@') { p += 4; continue; }
            if (*p == '@' && (!triple || (end_ - p >= 3 && p[1] == '@' && p[2] == '@'))) break;
            ++p;
        }
        t.kind = TokKind::Asset;
        t.text = std::string_view(body, p - body);
        cur_ = p + (triple ? 3 : 1);
        return t;
    }
    if (c == '<') {
        const char* p = cur_ + 1;
        while (p < end_ && *p != '>' && *p != '\n') ++p;
        if (p >= end_ || *p != '>') fail(t, "unterminated path");
        t.kind = TokKind::Path;
        t.text = std::string_view(cur_ + 1, p - cur_ - 1);
        cur_ = p + 1;
        return t;
    }
    switch (c) {
    case '(': case ')': case '[': case ']': case '{': case '}': case '=': case ',': case ';':
    case ':': case '.': case '&':
        ++cur_;
        t.kind = TokKind::Punct;
        t.text = std::string_view(start, 1);
        return t;
    default:
        break;
    }
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) == 0x7f)
        fail(t, fmt::format("unexpected character 0x{:02x}", static_cast<unsigned char>(c)));
    fail(t, fmt::format("unexpected character '{}'", c));
}

std::string Lexer::decodeString(const Tok& t) const {
    if (!t.escaped) return std::string(t.text);
    std::string out;
    out.reserve(t.text.size());
    const char* p = t.text.data();
    const char* e = p + t.text.size();
    auto hex = [](char h) {
        if (h >= '0' && h <= '9') return h - '0';
        if (h >= 'a' && h <= 'f') return h - 'a' + 10;
        if (h >= 'A' && h <= 'F') return h - 'A' + 10;
        return -1;
    };
    while (p < e) {
        if (*p != '\\' || p + 1 >= e) { out += *p++; continue; }
        char n = p[1];
        p += 2;
        switch (n) {
        case 'n': out += '\n'; break;
        case 't': out += '\t'; break;
        case 'r': out += '\r'; break;
        case 'a': out += '\a'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'v': out += '\v'; break;
        case '\n': break;  // line continuation
        case 'x': {
            int v = 0, k = 0;
            while (k < 2 && p < e && hex(*p) >= 0) v = v * 16 + hex(*p++), ++k;
            out += static_cast<char>(v);
            break;
        }
        default:
            if (n >= '0' && n <= '7') {
                int v = n - '0', k = 1;
                while (k < 3 && p < e && *p >= '0' && *p <= '7') v = v * 8 + (*p++ - '0'), ++k;
                out += static_cast<char>(v);
            } else {
                out += n;  // \\ \' \" and unknown escapes keep the character
            }
        }
    }
    return out;
}

}  // namespace heliograph::usd
