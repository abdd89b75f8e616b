// Tokenizer for the usda text format (OU pxr/usd/sdf/textFileFormat.ll, reimplemented): one
// pass over an in-memory buffer, tokens are views into it, newlines are plain whitespace.
#pragma once

#include <string>
#include <string_view>

namespace heliograph::usd {

enum class TokKind { End, Ident, Number, String, Asset, Path, Punct };

struct Tok {
    TokKind kind = TokKind::End;
    std::string_view text;  // raw text (for Punct: the character; for String/Asset/Path: the body)
    int line = 0;
    int column = 0;
    bool escaped = false;  // String: contains escapes, use Lexer::decodeString
};

class Lexer {
public:
    // `file` is only used for diagnostics.
    Lexer(std::string_view text, std::string file);

    const Tok& peek() { if (!hasPeek_) { peeked_ = scan(); hasPeek_ = true; } return peeked_; }
    Tok next() {
        if (hasPeek_) { hasPeek_ = false; return peeked_; }
        return scan();
    }
    bool peekPunct(char c) { const Tok& t = peek(); return t.kind == TokKind::Punct && t.text[0] == c; }
    bool peekIdent(std::string_view word) { const Tok& t = peek(); return t.kind == TokKind::Ident && t.text == word; }

    // Throws InputError at the token's position.
    [[noreturn]] void fail(const Tok& at, const std::string& message) const;
    [[noreturn]] void failAt(int line, int column, const std::string& message) const;
    const std::string& file() const { return file_; }

    // The string value of a String token, escapes decoded.
    std::string decodeString(const Tok& t) const;

private:
    Tok scan();
    void skipSpace();
    int column(const char* p) const { return static_cast<int>(p - lineStart_) + 1; }

    const char* cur_;
    const char* end_;
    const char* lineStart_;
    int line_ = 1;
    std::string file_;
    Tok peeked_;
    bool hasPeek_ = false;
};

}  // namespace heliograph::usd
