// One field list per serialised type. A type that is written somewhere (a binary artifact, a
// JSON summary, a stage key) lists its members once, in a free function found by ADL:
//
//   template <typename V> void fields(V& v, Camera& c) {
//       v("name", c.name);
//       v("focal_length", c.focalLength);
//       ...
//   }
//
// and every encoder, decoder and key builder is a visitor over that list, so none of them can
// miss a member the others see. C++20 has no reflection, so the list could still fall behind the
// struct: memberCount<T>() counts an aggregate's members (the largest N for which T{x1..xN}
// compiles with arguments that convert to anything) and listedCount<T>() counts the list; a test
// compares them for every listed type, so adding a member without listing it fails.
#pragma once

#include <cstddef>
#include <type_traits>

namespace heliograph::fieldlist {

namespace detail {
// Converts to any member type; only ever used unevaluated.
struct AnyMember {
    template <typename T>
    operator T() const;
};

struct Counter {
    std::size_t n = 0;
    template <typename F, typename... Tags>
    void operator()(const char*, F&, Tags...) {
        ++n;
    }
};
}  // namespace detail

// A field tag: the field is part of no stage key (where an output goes, not what it is).
struct NotKeyed {};

// The number of members of aggregate T (base classes would count as members: listed types have none).
template <typename T, typename... A>
consteval std::size_t memberCount() {
    if constexpr (requires { T{A{}..., detail::AnyMember{}}; })
        return memberCount<T, A..., detail::AnyMember>();
    else
        return sizeof...(A);
}

// Whether T lists its fields (fields(v, t) is found for it).
template <typename T>
concept Listed = requires(detail::Counter& c, T& t) { fields(c, t); };

// The number of entries in T's field list.
template <Listed T>
std::size_t listedCount() {
    detail::Counter c;
    T t{};
    fields(c, t);
    return c.n;
}

// Visits a const object with the same list (visitors that only read never write through it).
template <typename V, Listed T>
void visit(V& v, const T& t) {
    fields(v, const_cast<T&>(t));
}
template <typename V, Listed T>
void visit(V& v, T& t) {
    fields(v, t);
}

}  // namespace heliograph::fieldlist
