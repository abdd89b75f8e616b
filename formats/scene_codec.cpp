#include "formats/scene_codec.h"

#include "formats/scene_fields.h"

#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace heliograph::scene {
namespace {

constexpr char kMagic[8] = {'H', 'G', 'S', 'C', 'E', 'N', 'E', char('0' + kSceneCodecVersion)};

template <typename T>
struct IsVector : std::false_type {};
template <typename T, typename A>
struct IsVector<std::vector<T, A>> : std::true_type {};

// Plain bytes: scalars, enums and the glm types (trivially copyable, no field list of their own).
template <typename T>
concept Pod = std::is_trivially_copyable_v<T> && !fieldlist::Listed<T>;

// Every value is written as: a Pod's bytes; a string or vector as a u64 count, then its
// elements (a vector of Pods as one block); a listed struct as its fields in list order.
class Out {
public:
    template <typename T, typename... Tags>
    void operator()(const char*, const T& v, Tags...) {
        put(v);
    }
    template <typename T>
    void put(const T& v) {
        if constexpr (Pod<T>) {
            const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
            bytes.insert(bytes.end(), p, p + sizeof(T));
        } else if constexpr (std::is_same_v<T, std::string>) {
            put(std::uint64_t(v.size()));
            bytes.insert(bytes.end(), v.begin(), v.end());
        } else if constexpr (IsVector<T>::value) {
            put(std::uint64_t(v.size()));
            if constexpr (Pod<typename T::value_type>) {
                const auto* p = reinterpret_cast<const std::uint8_t*>(v.data());
                bytes.insert(bytes.end(), p, p + v.size() * sizeof(typename T::value_type));
            } else {
                for (const auto& e : v) put(e);
            }
        } else {
            fieldlist::visit(*this, v);
        }
    }
    std::vector<std::uint8_t> bytes;
};

// The fewest bytes a value of T can take (empty strings and vectors): the decoder refuses a
// count that the bytes left could not hold before it allocates anything.
template <typename T>
std::size_t minBytes();

struct MinBytes {
    std::size_t n = 0;
    template <typename T, typename... Tags>
    void operator()(const char*, T&, Tags...) {
        n += minBytes<T>();
    }
};

template <typename T>
std::size_t minBytes() {
    if constexpr (Pod<T>) return sizeof(T);
    else if constexpr (std::is_same_v<T, std::string> || IsVector<T>::value) return sizeof(std::uint64_t);
    else {
        MinBytes m;
        T t{};
        fieldlist::visit(m, t);
        return m.n;
    }
}

class In {
public:
    explicit In(std::span<const std::uint8_t> b) : b_(b) {}
    template <typename T, typename... Tags>
    void operator()(const char*, T& v, Tags...) {
        get(v);
    }
    template <typename T>
    void get(T& v) {
        if constexpr (Pod<T>) {
            need(sizeof(T));
            std::memcpy(&v, b_.data() + at_, sizeof(T));
            at_ += sizeof(T);
        } else if constexpr (std::is_same_v<T, std::string>) {
            auto n = count(1);
            v.assign(reinterpret_cast<const char*>(b_.data() + at_), n);
            at_ += n;
        } else if constexpr (IsVector<T>::value) {
            using E = typename T::value_type;
            auto n = count(minBytes<E>());
            v.clear();
            if constexpr (Pod<E>) {
                v.resize(n);
                if (n) std::memcpy(v.data(), b_.data() + at_, n * sizeof(E));
                at_ += n * sizeof(E);
            } else {
                v.reserve(n);
                for (std::uint64_t i = 0; i < n; ++i) get(v.emplace_back());
            }
        } else {
            fieldlist::visit(*this, v);
        }
    }
    bool atEnd() const { return at_ == b_.size(); }

private:
    void need(std::size_t n) const {
        if (n > b_.size() - at_) throw std::runtime_error("scene data is truncated");
    }
    // An element count, checked against the bytes left before anything is allocated.
    std::uint64_t count(std::size_t elementBytes) {
        std::uint64_t n = 0;
        get(n);
        if (n > (b_.size() - at_) / std::max<std::size_t>(1, elementBytes))
            throw std::runtime_error("scene data is truncated");
        return n;
    }
    std::span<const std::uint8_t> b_;
    std::size_t at_ = 0;
};

}  // namespace

std::vector<std::uint8_t> encodeScene(const Scene& s) {
    Out o;
    for (char c : kMagic) o.put(c);
    o.put(s);
    return std::move(o.bytes);
}

Scene decodeScene(std::span<const std::uint8_t> bytes) {
    In in(bytes);
    for (char c : kMagic) {
        char got = 0;
        in.get(got);
        if (got != c) throw std::runtime_error("not a heliograph scene artifact (or another version)");
    }
    Scene s;
    in.get(s);
    if (!in.atEnd()) throw std::runtime_error("scene data has trailing bytes");
    return s;
}

}  // namespace heliograph::scene
