#include "formats/usd/variable_expression.h"

#include <fmt/format.h>

#include <cctype>
#include <variant>
#include <vector>

namespace heliograph::usd {

namespace {
// An expression's value: None, a bool, an integer or a string.
using ExprValue = std::variant<std::monostate, bool, std::int64_t, std::string>;

struct Failure {
    std::string message;
};

class ExpressionParser {
public:
    ExpressionParser(std::string_view text, const std::map<std::string, Value>& vars) : s_(text), vars_(vars) {}

    ExprValue parse() {
        ExprValue v = expression();
        skipSpace();
        if (at_ != s_.size()) fail(fmt::format("Unexpected '{}' at character {}", s_[at_], at_));
        return v;
    }

private:
    [[noreturn]] void fail(std::string message) const { throw Failure{std::move(message)}; }
    void skipSpace() {
        while (at_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[at_]))) ++at_;
    }

    ExprValue variable(std::size_t start) {
        // after "${"
        std::size_t close = s_.find('}', at_);
        if (close == std::string_view::npos) fail(fmt::format("Missing ending '}}' at character {}", s_.size()));
        std::string name(s_.substr(at_, close - at_));
        at_ = close + 1;
        if (name.empty()) fail(fmt::format("Empty variable name at character {}", start));
        auto it = vars_.find(name);
        if (it == vars_.end()) fail(fmt::format("No value for variable '{}'", name));
        const Value& v = it->second;
        if (auto* b = v.get<bool>()) return *b;
        if (auto* i = v.get<std::int64_t>()) return *i;
        std::string str;
        if (v.asString(str)) return str;
        if (v.isNone()) return std::monostate{};
        fail(fmt::format("Variable '{}' has unsupported type {}", name, v.typeLabel()));
    }

    ExprValue stringLiteral() {
        const char quote = s_[at_++];
        std::string out;
        for (;;) {
            if (at_ >= s_.size()) fail(fmt::format("Missing ending {} at character {}", quote, s_.size()));
            char c = s_[at_];
            if (c == quote) {
                ++at_;
                return out;
            }
            if (c == '\\' && at_ + 1 < s_.size()) {
                out += s_[at_ + 1];
                at_ += 2;
                continue;
            }
            if (c == '$' && at_ + 1 < s_.size() && s_[at_ + 1] == '{') {
                std::size_t start = at_;
                at_ += 2;
                ExprValue v = variable(start);
                if (auto* str = std::get_if<std::string>(&v))
                    out += *str;
                else if (auto* i = std::get_if<std::int64_t>(&v))
                    out += std::to_string(*i);
                else if (auto* b = std::get_if<bool>(&v))
                    out += *b ? "true" : "false";
                continue;
            }
            out += c;
            ++at_;
        }
    }

    static bool truthy(const ExprValue& v) {
        if (auto* b = std::get_if<bool>(&v)) return *b;
        if (auto* i = std::get_if<std::int64_t>(&v)) return *i != 0;
        if (auto* s = std::get_if<std::string>(&v)) return !s->empty();
        return false;
    }

    std::vector<ExprValue> arguments() {
        std::vector<ExprValue> args;
        skipSpace();
        if (at_ < s_.size() && s_[at_] == ')') return ++at_, args;
        for (;;) {
            args.push_back(expression());
            skipSpace();
            if (at_ < s_.size() && s_[at_] == ',') {
                ++at_;
                continue;
            }
            if (at_ < s_.size() && s_[at_] == ')') return ++at_, args;
            fail(fmt::format("Expected ',' or ')' at character {}", at_));
        }
    }

    ExprValue call(const std::string& name, std::size_t start) {
        if (name == "defined") {  // defined(A, B): every named variable exists
            std::vector<std::string> names;
            for (;;) {
                skipSpace();
                std::size_t b = at_;
                while (at_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[at_])) || s_[at_] == '_')) ++at_;
                names.emplace_back(s_.substr(b, at_ - b));
                skipSpace();
                if (at_ < s_.size() && s_[at_] == ',') {
                    ++at_;
                    continue;
                }
                if (at_ < s_.size() && s_[at_] == ')') {
                    ++at_;
                    break;
                }
                fail(fmt::format("Expected ',' or ')' at character {}", at_));
            }
            for (auto& n : names)
                if (!vars_.count(n)) return false;
            return true;
        }
        std::vector<ExprValue> a = arguments();
        if (name == "if" && (a.size() == 2 || a.size() == 3))
            return truthy(a[0]) ? a[1] : a.size() == 3 ? a[2] : ExprValue{};
        if (name == "not" && a.size() == 1) return !truthy(a[0]);
        if (name == "and" && a.size() >= 2) {
            for (auto& v : a)
                if (!truthy(v)) return false;
            return true;
        }
        if (name == "or" && a.size() >= 2) {
            for (auto& v : a)
                if (truthy(v)) return true;
            return false;
        }
        if ((name == "eq" || name == "neq") && a.size() == 2) return (a[0] == a[1]) == (name == "eq");
        fail(fmt::format("Unknown function '{}' at character {}", name, start));
    }

    ExprValue expression() {
        skipSpace();
        if (at_ >= s_.size()) fail(fmt::format("Expected an expression at character {}", at_));
        char c = s_[at_];
        if (c == '"' || c == '\'') return stringLiteral();
        if (c == '$' && at_ + 1 < s_.size() && s_[at_ + 1] == '{') {
            std::size_t start = at_;
            at_ += 2;
            return variable(start);
        }
        std::size_t start = at_;
        if (c == '-' || std::isdigit(static_cast<unsigned char>(c))) {
            ++at_;
            while (at_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[at_]))) ++at_;
            return std::stoll(std::string(s_.substr(start, at_ - start)));
        }
        while (at_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[at_])) || s_[at_] == '_')) ++at_;
        std::string word(s_.substr(start, at_ - start));
        if (word.empty()) fail(fmt::format("Unexpected '{}' at character {}", c, start));
        if (word == "None") return std::monostate{};
        if (word == "true" || word == "True") return true;
        if (word == "false" || word == "False") return false;
        skipSpace();
        if (at_ < s_.size() && s_[at_] == '(') {
            ++at_;
            return call(word, start);
        }
        fail(fmt::format("Unexpected '{}' at character {}", word, start));
    }

    std::string_view s_;
    const std::map<std::string, Value>& vars_;
    std::size_t at_ = 0;
};
}  // namespace

bool isVariableExpression(const std::string& s) { return s.size() >= 2 && s.front() == '`' && s.back() == '`'; }

std::string evaluateVariableExpression(const std::string& expression, const std::map<std::string, Value>& variables,
                                       std::string& error) {
    std::string_view body(expression);
    if (isVariableExpression(expression)) body = body.substr(1, body.size() - 2);
    try {
        ExprValue v = ExpressionParser(body, variables).parse();
        if (auto* s = std::get_if<std::string>(&v)) return *s;
        if (std::holds_alternative<std::monostate>(v)) return {};
        error = "Expression evaluated to a non-string value";
    } catch (const Failure& f) {
        error = f.message;
    }
    return {};
}

}  // namespace heliograph::usd
