// Text helpers shared by scene_layer.cpp and scene_layer_materials.cpp: numbers as the shortest
// text that reads back as the same value (fmt's default), tuples, arrays and prim names.
#pragma once

#include "formats/scene.h"

#include <fmt/format.h>

#include <cctype>
#include <set>
#include <string>
#include <vector>

namespace heliograph::usd::layer_text {

inline std::string num(double v) { return v == 0.0 ? "0" : fmt::format("{}", v); }
inline std::string num(float v) { return v == 0.0f ? "0" : fmt::format("{}", v); }

inline std::string tuple(const glm::vec2& v) { return fmt::format("({}, {})", num(v.x), num(v.y)); }
inline std::string tuple(const glm::vec3& v) { return fmt::format("({}, {}, {})", num(v.x), num(v.y), num(v.z)); }
inline std::string tuple(const glm::vec4& v) {
    return fmt::format("({}, {}, {}, {})", num(v.x), num(v.y), num(v.z), num(v.w));
}
inline std::string tuple(int v) { return fmt::format("{}", v); }
inline std::string tuple(float v) { return num(v); }

template <typename T>
std::string array(const std::vector<T>& values) {
    std::string s = "[";
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (i) s += ", ";
        s += tuple(values[i]);
    }
    return s + "]";
}

// USD's row-vector matrix: row i is glm's column i (translation in the fourth row).
inline std::string matrix(const glm::dmat4& m) {
    std::string s = "(";
    for (int c = 0; c < 4; ++c)
        s += fmt::format("{}({}, {}, {}, {})", c ? ", " : "", num(m[c][0]), num(m[c][1]), num(m[c][2]), num(m[c][3]));
    return s + ")";
}

inline std::string quoted(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        if (c == '\n') {
            out += "\\n";
            continue;
        }
        out += c;
    }
    return out + "\"";
}

// A valid, unique prim name (an identifier: letters, digits, '_', not starting with a digit).
inline std::string primName(const std::string& wanted, std::set<std::string>& taken, const std::string& fallback) {
    std::string n;
    const std::size_t start = wanted.find_first_not_of('/');  // a path's leading '/' names nothing
    for (char c : wanted.substr(start == std::string::npos ? wanted.size() : start)) n += (std::isalnum(static_cast<unsigned char>(c)) || c == '_') ? c : '_';
    while (n.size() > 1 && n.back() == '_') n.pop_back();
    while (n.size() > 1 && n.front() == '_' && n[1] == '_') n.erase(0, 1);
    if (n.empty() || n == "_") n = fallback;
    if (std::isdigit(static_cast<unsigned char>(n[0]))) n = "_" + n;
    std::string unique = n;
    for (int i = 1; taken.count(unique); ++i) unique = n + "_" + std::to_string(i);
    taken.insert(unique);
    return unique;
}

}  // namespace heliograph::usd::layer_text
