// Accessor reads that check everything a hostile file can get wrong: indices into the model's
// arrays, component and element types, byte ranges against the buffer view and the buffer
// (in 128-bit arithmetic, so no product wraps), and sparse substitutions.
#include "formats/gltf/gltf_detail.h"

#include <algorithm>
#include <cstring>

namespace heliograph::gltf::detail {

namespace {

using u128 = unsigned __int128;

int componentSize(int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
        default: return 0;
    }
}

int componentsOf(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return 1;
        case TINYGLTF_TYPE_VEC2: return 2;
        case TINYGLTF_TYPE_VEC3: return 3;
        case TINYGLTF_TYPE_VEC4: return 4;
        default: return 0;  // matrices: no attribute here uses them
    }
}

std::string componentName(int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: return "BYTE";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "UNSIGNED_BYTE";
        case TINYGLTF_COMPONENT_TYPE_SHORT: return "SHORT";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "UNSIGNED_SHORT";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "UNSIGNED_INT";
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT";
        default: return "component type " + std::to_string(componentType);
    }
}

float readComponent(const std::uint8_t* p, int componentType, bool normalize) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            std::int8_t v;
            std::memcpy(&v, p, 1);
            return normalize ? std::max(float(v) / 127.0f, -1.0f) : float(v);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalize ? float(*p) / 255.0f : float(*p);
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            std::int16_t v;
            std::memcpy(&v, p, 2);
            return normalize ? std::max(float(v) / 32767.0f, -1.0f) : float(v);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t v;
            std::memcpy(&v, p, 2);
            return normalize ? float(v) / 65535.0f : float(v);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
            std::uint32_t v;
            std::memcpy(&v, p, 4);
            return normalize ? float(double(v) / 4294967295.0) : float(v);
        }
        default: {
            float v;
            std::memcpy(&v, p, 4);
            return v;
        }
    }
}

std::uint32_t readUnsigned(const std::uint8_t* p, int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *p;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t v;
            std::memcpy(&v, p, 2);
            return v;
        }
        default: {
            std::uint32_t v;
            std::memcpy(&v, p, 4);
            return v;
        }
    }
}

// `count` elements of `elementSize` bytes, `stride` apart, from `offset` inside buffer view
// `viewIndex`. Returns the first element's address after checking the whole range.
const std::uint8_t* checkedRange(const Context& ctx, int viewIndex, std::size_t offset, std::size_t count,
                                 std::size_t elementSize, std::size_t* stride, const std::string& what) {
    const tinygltf::Model& m = *ctx.model;
    if (viewIndex < 0 || static_cast<std::size_t>(viewIndex) >= m.bufferViews.size())
        fail(ctx, what + ": bufferView " + std::to_string(viewIndex) + " does not exist");
    const tinygltf::BufferView& view = m.bufferViews[viewIndex];
    if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= m.buffers.size())
        fail(ctx, what + ": buffer " + std::to_string(view.buffer) + " does not exist");
    const tinygltf::Buffer& buffer = m.buffers[view.buffer];
    if (u128(view.byteOffset) + view.byteLength > buffer.data.size())
        fail(ctx, what + ": bufferView " + std::to_string(viewIndex) + " (offset " + std::to_string(view.byteOffset) +
                      ", length " + std::to_string(view.byteLength) + ") runs past its buffer of " +
                      std::to_string(buffer.data.size()) + " bytes");
    if (stride) {
        if (view.byteStride != 0 && view.byteStride < elementSize)
            fail(ctx, what + ": byteStride " + std::to_string(view.byteStride) + " is smaller than the element (" +
                          std::to_string(elementSize) + " bytes)");
        *stride = view.byteStride != 0 ? view.byteStride : elementSize;
    }
    const std::size_t s = stride ? *stride : elementSize;
    if (count > 0 && u128(offset) + u128(s) * (count - 1) + elementSize > view.byteLength)
        fail(ctx, what + ": " + std::to_string(count) + " elements from offset " + std::to_string(offset) +
                      " run past bufferView " + std::to_string(viewIndex) + " (" + std::to_string(view.byteLength) +
                      " bytes)");
    if (count == 0) return nullptr;
    return buffer.data.data() + view.byteOffset + offset;
}

struct Checked {
    const tinygltf::Accessor* accessor = nullptr;
    int components = 0;
    std::size_t elementSize = 0;
};

Checked checkAccessor(const Context& ctx, int index, const std::vector<int>& types,
                      const std::vector<int>& componentTypes, const std::string& what) {
    const tinygltf::Model& m = *ctx.model;
    if (index < 0 || static_cast<std::size_t>(index) >= m.accessors.size())
        fail(ctx, what + ": accessor " + std::to_string(index) + " does not exist");
    const tinygltf::Accessor& a = m.accessors[index];
    if (std::find(types.begin(), types.end(), a.type) == types.end() || componentsOf(a.type) == 0)
        fail(ctx, what + ": accessor " + std::to_string(index) + " has an unexpected type");
    if (std::find(componentTypes.begin(), componentTypes.end(), a.componentType) == componentTypes.end() ||
        componentSize(a.componentType) == 0)
        fail(ctx, what + ": accessor " + std::to_string(index) + " has unexpected " + componentName(a.componentType));
    Checked c;
    c.accessor = &a;
    c.components = componentsOf(a.type);
    c.elementSize = static_cast<std::size_t>(componentSize(a.componentType)) * c.components;
    return c;
}

// Checks the accessor's whole byte range (and its sparse part), then calls `allocate(count)`
// and `f(element, bytes)` for each element; elements without a bufferView read as zeros. Nothing
// is allocated or read before every range is known to be inside its buffer.
template <typename A, typename F>
void forEachElement(const Context& ctx, const Checked& c, const std::string& what, A&& allocate, F&& f) {
    const tinygltf::Accessor& a = *c.accessor;
    std::size_t stride = 0;
    const std::uint8_t* base = nullptr;
    if (a.bufferView >= 0) {
        base = checkedRange(ctx, a.bufferView, a.byteOffset, a.count, c.elementSize, &stride, what);
    } else if (a.count > (std::size_t(1) << 24)) {
        // glTF: an accessor without a bufferView is all zeros (sparse values may follow). Its
        // count is bounded by nothing in the file, so cap what we are willing to allocate.
        fail(ctx, what + ": accessor without data claims " + std::to_string(a.count) + " elements");
    }
    const auto& sp = a.sparse;
    const std::uint8_t* sparseIndices = nullptr;
    const std::uint8_t* sparseValues = nullptr;
    const int ict = sp.indices.componentType;
    std::size_t sparseCount = 0;
    if (a.sparse.isSparse) {
        if (sp.count < 0 || static_cast<std::size_t>(sp.count) > a.count)
            fail(ctx, what + ": sparse count " + std::to_string(sp.count) + " exceeds the accessor's " + std::to_string(a.count));
        if (ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            ict != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
            fail(ctx, what + ": sparse indices have " + componentName(ict));
        sparseCount = static_cast<std::size_t>(sp.count);
        sparseIndices = checkedRange(ctx, sp.indices.bufferView, static_cast<std::size_t>(std::max(sp.indices.byteOffset, 0)),
                                     sparseCount, static_cast<std::size_t>(componentSize(ict)), nullptr, what + " sparse indices");
        sparseValues = checkedRange(ctx, sp.values.bufferView, static_cast<std::size_t>(std::max(sp.values.byteOffset, 0)),
                                    sparseCount, c.elementSize, nullptr, what + " sparse values");
    }
    allocate(a.count);
    static const std::uint8_t zeros[16] = {};
    for (std::size_t i = 0; i < a.count; ++i) f(i, base ? base + i * stride : zeros);
    for (std::size_t i = 0; i < sparseCount; ++i) {
        const std::uint32_t target = readUnsigned(sparseIndices + i * componentSize(ict), ict);
        if (target >= a.count)
            fail(ctx, what + ": sparse index " + std::to_string(target) + " is past the accessor's " + std::to_string(a.count) + " elements");
        f(target, sparseValues + i * c.elementSize);
    }
}

}  // namespace

std::vector<float> readFloats(const Context& ctx, int index, const std::vector<int>& types,
                              const std::vector<int>& componentTypes, bool forceNormalize, const std::string& what,
                              int* components) {
    const Checked c = checkAccessor(ctx, index, types, componentTypes, what);
    const int ct = c.accessor->componentType;
    const bool normalize = ct != TINYGLTF_COMPONENT_TYPE_FLOAT && (c.accessor->normalized || forceNormalize);
    const int cs = componentSize(ct);
    if (components) *components = c.components;
    std::vector<float> out;
    forEachElement(ctx, c, what, [&](std::size_t n) { out.resize(n * c.components); },
                   [&](std::size_t i, const std::uint8_t* p) {
        for (int k = 0; k < c.components; ++k) out[i * c.components + k] = readComponent(p + k * cs, ct, normalize);
    });
    return out;
}

std::vector<std::uint32_t> readIndices(const Context& ctx, int index, const std::string& what) {
    const Checked c = checkAccessor(ctx, index, {TINYGLTF_TYPE_SCALAR},
                                    {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                     TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
                                    what);
    std::vector<std::uint32_t> out;
    const int ct = c.accessor->componentType;
    forEachElement(ctx, c, what, [&](std::size_t n) { out.resize(n); },
                   [&](std::size_t i, const std::uint8_t* p) { out[i] = readUnsigned(p, ct); });
    return out;
}

}  // namespace heliograph::gltf::detail
