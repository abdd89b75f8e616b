// JSON and stage keys from field lists (pipeline/core/fields.h): a listed struct is written as an
// object keyed by its list's names, read back strictly (every listed key present, no other, each
// of its type), and added to a stage key one "name=value" line per listed field. Values:
// booleans, numbers, strings, enums (their integer), glm vectors and matrices (arrays; matrices
// column by column, as glm stores them), std::array, std::vector, std::optional (null when
// empty) and listed structs (objects).
#pragma once

#include "pipeline/core/fields.h"
#include "pipeline/engine/stage_key.h"

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace heliograph::fieldlist {

namespace detail {
template <typename T>
struct Shape {
    static constexpr bool vector = false, array = false, optional = false, glmVec = false, glmMat = false;
};
template <typename T, typename A>
struct Shape<std::vector<T, A>> {
    static constexpr bool vector = true, array = false, optional = false, glmVec = false, glmMat = false;
};
template <typename T, std::size_t N>
struct Shape<std::array<T, N>> {
    static constexpr bool vector = false, array = true, optional = false, glmVec = false, glmMat = false;
};
template <typename T>
struct Shape<std::optional<T>> {
    static constexpr bool vector = false, array = false, optional = true, glmVec = false, glmMat = false;
};
template <glm::length_t L, typename T, glm::qualifier Q>
struct Shape<glm::vec<L, T, Q>> {
    static constexpr bool vector = false, array = false, optional = false, glmVec = true, glmMat = false;
};
template <glm::length_t C, glm::length_t R, typename T, glm::qualifier Q>
struct Shape<glm::mat<C, R, T, Q>> {
    static constexpr bool vector = false, array = false, optional = false, glmVec = false, glmMat = true;
    static constexpr glm::length_t columns = C, rows = R;
};

[[noreturn]] inline void wrongType(const std::string& path, const char* expected) {
    throw std::runtime_error((path.empty() ? std::string("value") : path) + ": expected " + expected);
}
inline std::string member(const std::string& path, const char* name) {
    return path.empty() ? std::string(name) : path + "." + name;
}
}  // namespace detail

template <typename T>
nlohmann::json toJson(const T& v);

namespace detail {
struct ToJson {
    nlohmann::json out = nlohmann::json::object();
    template <typename F, typename... Tags>
    void operator()(const char* name, const F& f, Tags...) {
        out[name] = toJson(f);
    }
};
}  // namespace detail

template <typename T>
nlohmann::json toJson(const T& v) {
    using S = detail::Shape<T>;
    if constexpr (std::is_same_v<T, bool> || std::is_arithmetic_v<T> || std::is_same_v<T, std::string>) {
        return v;
    } else if constexpr (std::is_enum_v<T>) {
        return static_cast<std::underlying_type_t<T>>(v);
    } else if constexpr (S::vector || S::array) {
        nlohmann::json a = nlohmann::json::array();
        for (const auto& e : v) a.push_back(toJson(e));
        return a;
    } else if constexpr (S::optional) {
        return v ? toJson(*v) : nlohmann::json(nullptr);
    } else if constexpr (S::glmVec) {
        nlohmann::json a = nlohmann::json::array();
        for (glm::length_t i = 0; i < v.length(); ++i) a.push_back(v[i]);
        return a;
    } else if constexpr (S::glmMat) {
        nlohmann::json a = nlohmann::json::array();
        for (glm::length_t c = 0; c < S::columns; ++c)
            for (glm::length_t r = 0; r < S::rows; ++r) a.push_back(v[c][r]);
        return a;
    } else {
        static_assert(Listed<T>, "toJson: a type with no field list");
        detail::ToJson w;
        fieldlist::visit(w, v);
        return w.out;
    }
}

template <typename T>
void fromJson(const nlohmann::json& j, T& out, const std::string& path = "");

namespace detail {
struct FromJson {
    const nlohmann::json& in;
    const std::string& path;
    template <typename F, typename... Tags>
    void operator()(const char* name, F& f, Tags...) {
        auto it = in.find(name);
        if (it == in.end()) throw std::runtime_error(member(path, name) + ": missing");
        fromJson(*it, f, member(path, name));
    }
};
struct Names {
    std::vector<std::string> names;
    template <typename F, typename... Tags>
    void operator()(const char* name, F&, Tags...) {
        names.emplace_back(name);
    }
};
template <typename T>
void numberFromJson(const nlohmann::json& j, T& out, const std::string& path) {
    if constexpr (std::is_same_v<T, bool>) {
        if (!j.is_boolean()) wrongType(path, "true or false");
        out = j.get<bool>();
    } else if constexpr (std::is_integral_v<T>) {
        if (!j.is_number_integer()) wrongType(path, "an integer");
        if constexpr (std::is_unsigned_v<T>) {
            if (j.is_number_unsigned() ? j.get<std::uint64_t>() > std::uint64_t(T(~T(0)))
                                       : j.get<std::int64_t>() < 0)
                wrongType(path, "a non-negative integer in range");
        } else {
            auto x = j.get<std::int64_t>();
            if (x < std::int64_t(std::numeric_limits<T>::min()) || x > std::int64_t(std::numeric_limits<T>::max()))
                wrongType(path, "an integer in range");
        }
        out = j.get<T>();
    } else {
        if (!j.is_number()) wrongType(path, "a number");
        out = j.get<T>();
    }
}
}  // namespace detail

template <typename T>
void fromJson(const nlohmann::json& j, T& out, const std::string& path) {
    using S = detail::Shape<T>;
    if constexpr (std::is_same_v<T, bool> || std::is_arithmetic_v<T>) {
        detail::numberFromJson(j, out, path);
    } else if constexpr (std::is_same_v<T, std::string>) {
        if (!j.is_string()) detail::wrongType(path, "a string");
        out = j.get<std::string>();
    } else if constexpr (std::is_enum_v<T>) {
        std::underlying_type_t<T> x{};
        detail::numberFromJson(j, x, path);
        out = static_cast<T>(x);
    } else if constexpr (S::vector) {
        if (!j.is_array()) detail::wrongType(path, "an array");
        out.clear();
        for (std::size_t i = 0; i < j.size(); ++i) fromJson(j[i], out.emplace_back(), path + "[" + std::to_string(i) + "]");
    } else if constexpr (S::array) {
        if (!j.is_array() || j.size() != out.size()) detail::wrongType(path, "an array of the right length");
        for (std::size_t i = 0; i < out.size(); ++i) fromJson(j[i], out[i], path + "[" + std::to_string(i) + "]");
    } else if constexpr (S::optional) {
        if (j.is_null()) {
            out.reset();
        } else {
            out.emplace();
            fromJson(j, *out, path);
        }
    } else if constexpr (S::glmVec) {
        if (!j.is_array() || j.size() != std::size_t(out.length())) detail::wrongType(path, "a vector of the right length");
        for (glm::length_t i = 0; i < out.length(); ++i) detail::numberFromJson(j[i], out[i], path);
    } else if constexpr (S::glmMat) {
        if (!j.is_array() || j.size() != std::size_t(S::columns * S::rows))
            detail::wrongType(path, "a matrix of the right size");
        for (glm::length_t c = 0; c < S::columns; ++c)
            for (glm::length_t r = 0; r < S::rows; ++r) detail::numberFromJson(j[c * S::rows + r], out[c][r], path);
    } else {
        static_assert(Listed<T>, "fromJson: a type with no field list");
        if (!j.is_object()) detail::wrongType(path, "an object");
        detail::Names n;
        fieldlist::visit(n, out);
        for (const auto& [key, value] : j.items())
            if (std::find(n.names.begin(), n.names.end(), key) == n.names.end())
                throw std::runtime_error(detail::member(path, key.c_str()) + ": not a known key");
        detail::FromJson r{j, path};
        fieldlist::visit(r, out);
    }
}

template <typename T>
T fromJson(const nlohmann::json& j, const std::string& path = "") {
    T out{};
    fromJson(j, out, path);
    return out;
}

namespace detail {
template <typename Keep>
struct KeyAdder {
    engine::KeyBuilder& key;
    Keep& keep;
    const std::string& prefix;
    template <typename F, typename... Tags>
    void operator()(const char* name, const F& f, Tags... tags) {
        if constexpr ((std::is_same_v<Tags, NotKeyed> || ...)) return;
        else if (keep(tags...)) add(prefix + name, f);
    }
    template <typename F>
    void add(const std::string& n, const F& f) {
        if constexpr (std::is_same_v<F, bool>) key.add(n, f);
        else if constexpr (std::is_integral_v<F>) key.add(n, std::int64_t(f));
        else if constexpr (std::is_floating_point_v<F>) key.add(n, double(f));
        else if constexpr (std::is_enum_v<F>) key.add(n, std::int64_t(f));
        else if constexpr (std::is_same_v<F, std::string>) key.add(n, f);
        else key.add(n, toJson(f).dump());
    }
};
}  // namespace detail

// One key line per listed field for which keep(tags...) is true (fields tagged NotKeyed never),
// named prefix + the list's name; scalars as KeyBuilder writes them (numbers exactly), anything
// else as its compact JSON.
template <typename T, typename Keep>
void addToKey(engine::KeyBuilder& key, const T& v, Keep keep, const std::string& prefix = "") {
    detail::KeyAdder<Keep> adder{key, keep, prefix};
    fieldlist::visit(adder, v);
}

template <typename T>
void addToKey(engine::KeyBuilder& key, const T& v, const std::string& prefix = "") {
    addToKey(key, v, [](auto...) { return true; }, prefix);
}

}  // namespace heliograph::fieldlist
