// glTF materials → scene::Material: metallic-roughness factors, the five textures (with
// KHR_texture_transform and sampler wrap modes), alpha, double-sidedness and the common
// extensions (KHR_materials_emissive_strength, KHR_materials_ior).
#include "formats/gltf/gltf_detail.h"

#include <cmath>
#include <cstring>

namespace heliograph::gltf::detail {

namespace {

double number(const tinygltf::Value& v, const char* key, double fallback) {
    if (!v.IsObject() || !v.Has(key)) return fallback;
    const tinygltf::Value& n = v.Get(key);
    if (!n.IsNumber()) return fallback;
    const double d = n.GetNumberAsDouble();
    return std::isfinite(d) ? d : fallback;
}

const tinygltf::Value* extension(const tinygltf::ExtensionMap& ext, const char* name) {
    auto it = ext.find(name);
    return it == ext.end() ? nullptr : &it->second;
}

scene::Wrap wrapOf(int mode) {
    switch (mode) {
        case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE: return scene::Wrap::Clamp;
        case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT: return scene::Wrap::Mirror;
        default: return scene::Wrap::Repeat;
    }
}

std::string sniffMime(const std::vector<std::uint8_t>& b) {
    auto starts = [&](const char* magic, std::size_t n) { return b.size() >= n && std::memcmp(b.data(), magic, n) == 0; };
    if (starts("\x89PNG", 4)) return "image/png";
    if (starts("\xff\xd8\xff", 3)) return "image/jpeg";
    if (starts("\xabKTX 20", 7)) return "image/ktx2";
    if (b.size() >= 12 && std::memcmp(b.data(), "RIFF", 4) == 0 && std::memcmp(b.data() + 8, "WEBP", 4) == 0) return "image/webp";
    return "application/octet-stream";
}

// %XX escapes in a relative URI (glTF URIs are RFC 3986 references).
std::string percentDecode(const std::string& s) {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        auto hex = [](char c) { return c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1; };
        if (s[i] == '%' && i + 2 < s.size() && hex(s[i + 1]) >= 0 && hex(s[i + 2]) >= 0) {
            out += static_cast<char>(hex(s[i + 1]) * 16 + hex(s[i + 2]));
            i += 2;
        } else {
            out += s[i];
        }
    }
    return out;
}

// glTF's KHR_texture_transform works in its own uv space (origin top-left); the scene model's
// uvs are flipped, v' = 1 - v. Conjugating uv ↦ T + R(θ)·S·uv by that flip keeps θ and S and
// moves the offset to (tx + sy·sinθ, 1 − ty − sy·cosθ): the same texel lands on the same point.
scene::TextureTransform flippedTransform(glm::vec2 t, float rotation, glm::vec2 s) {
    scene::TextureTransform out;
    out.rotation = rotation;
    out.scale = s;
    out.offset = glm::vec2(t.x + s.y * std::sin(rotation), 1.0f - t.y - s.y * std::cos(rotation));
    return out;
}

scene::TextureRef textureRef(Context& ctx, int textureIndex, int texCoord, const tinygltf::ExtensionMap& infoExt,
                             const std::string& what) {
    scene::TextureRef ref;
    const tinygltf::Model& m = *ctx.model;
    if (textureIndex < 0) return ref;
    if (static_cast<std::size_t>(textureIndex) >= m.textures.size()) {
        warn(ctx, what + ": texture " + std::to_string(textureIndex) + " does not exist; using the factors");
        return ref;
    }
    const tinygltf::Texture& tex = m.textures[textureIndex];
    int source = tex.source;
    for (const char* e : {"KHR_texture_basisu", "EXT_texture_webp", "EXT_texture_avif", "MSFT_texture_dds"})
        if (const tinygltf::Value* v = extension(tex.extensions, e)) {
            const double s = number(*v, "source", -1);
            if (source < 0 && s >= 0) source = static_cast<int>(s);
        }
    if (source < 0 || static_cast<std::size_t>(source) >= m.images.size()) {
        warn(ctx, what + ": texture " + std::to_string(textureIndex) + " has no usable image; using the factors");
        return ref;
    }
    const tinygltf::Image& img = m.images[source];
    auto embedded = ctx.embeddedImages.find(source);
    if (embedded != ctx.embeddedImages.end()) {
        ref.bytes = embedded->second;
        ref.mimeType = img.mimeType.empty() ? sniffMime(ref.bytes) : img.mimeType;
    } else if (!img.uri.empty()) {
        const std::filesystem::path file = ctx.file.parent_path() / std::filesystem::u8path(percentDecode(img.uri));
        std::error_code ec;
        if (!std::filesystem::is_regular_file(file, ec)) {
            warn(ctx, what + ": image " + img.uri + " not found; using the factors");
            return ref;
        }
        ref.path = file.lexically_normal().string();
        ref.mimeType = img.mimeType;
    } else {
        warn(ctx, what + ": image " + std::to_string(source) + " has no data; using the factors");
        return ref;
    }
    ref.uvSet = texCoord;
    if (tex.sampler >= 0 && static_cast<std::size_t>(tex.sampler) < m.samplers.size()) {
        ref.wrapS = wrapOf(m.samplers[tex.sampler].wrapS);
        ref.wrapT = wrapOf(m.samplers[tex.sampler].wrapT);
    }
    if (const tinygltf::Value* tt = extension(infoExt, "KHR_texture_transform")) {
        glm::vec2 offset(0.0f), scale(1.0f);
        if (tt->Has("offset") && tt->Get("offset").IsArray() && tt->Get("offset").ArrayLen() == 2)
            for (int i = 0; i < 2; ++i)
                if (tt->Get("offset").Get(i).IsNumber()) offset[i] = float(tt->Get("offset").Get(i).GetNumberAsDouble());
        if (tt->Has("scale") && tt->Get("scale").IsArray() && tt->Get("scale").ArrayLen() == 2)
            for (int i = 0; i < 2; ++i)
                if (tt->Get("scale").Get(i).IsNumber()) scale[i] = float(tt->Get("scale").Get(i).GetNumberAsDouble());
        ref.transform = flippedTransform(offset, float(number(*tt, "rotation", 0.0)), scale);
        const double tc = number(*tt, "texCoord", -1.0);
        if (tc >= 0) ref.uvSet = static_cast<int>(tc);
    }
    return ref;
}

}  // namespace

void importMaterials(Context& ctx) {
    const tinygltf::Model& model = *ctx.model;
    for (std::size_t i = 0; i < model.materials.size(); ++i) {
        const tinygltf::Material& g = model.materials[i];
        const std::string what = "material " + std::to_string(i) + (g.name.empty() ? "" : " (" + g.name + ")");
        scene::Material mat;
        mat.name = g.name.empty() ? "material[" + std::to_string(i) + "]" : g.name;
        const auto& pbr = g.pbrMetallicRoughness;
        if (pbr.baseColorFactor.size() == 4)
            mat.baseColorFactor = glm::vec4(pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2],
                                            pbr.baseColorFactor[3]);
        else
            mat.baseColorFactor = glm::vec4(1.0f);
        mat.metallicFactor = static_cast<float>(pbr.metallicFactor);
        mat.roughnessFactor = static_cast<float>(pbr.roughnessFactor);
        if (g.emissiveFactor.size() == 3)
            mat.emissiveFactor = glm::vec3(g.emissiveFactor[0], g.emissiveFactor[1], g.emissiveFactor[2]);
        if (const tinygltf::Value* e = extension(g.extensions, "KHR_materials_emissive_strength"))
            mat.emissiveStrength = static_cast<float>(number(*e, "emissiveStrength", 1.0));
        if (const tinygltf::Value* e = extension(g.extensions, "KHR_materials_ior"))
            mat.ior = static_cast<float>(number(*e, "ior", 1.5));
        mat.alphaMode = g.alphaMode == "MASK" ? scene::AlphaMode::Mask
                        : g.alphaMode == "BLEND" ? scene::AlphaMode::Blend
                                                 : scene::AlphaMode::Opaque;
        mat.alphaCutoff = static_cast<float>(g.alphaCutoff);
        mat.doubleSided = g.doubleSided;
        mat.vertexColor = true;  // COLOR_0 multiplies the base colour (glTF 2.0)

        mat.baseColorTexture = textureRef(ctx, pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord,
                                          pbr.baseColorTexture.extensions, what + " baseColorTexture");
        mat.baseColorTexture.srgb = true;
        const scene::TextureRef mr = textureRef(ctx, pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord,
                                                pbr.metallicRoughnessTexture.extensions, what + " metallicRoughnessTexture");
        mat.metallicTexture = mr;
        mat.metallicTexture.channel = 2;  // glTF packs metalness in B
        mat.roughnessTexture = mr;
        mat.roughnessTexture.channel = 1;  // and roughness in G
        mat.normalTexture = textureRef(ctx, g.normalTexture.index, g.normalTexture.texCoord, g.normalTexture.extensions,
                                       what + " normalTexture");
        mat.normalScale = static_cast<float>(g.normalTexture.scale);
        mat.occlusionTexture = textureRef(ctx, g.occlusionTexture.index, g.occlusionTexture.texCoord,
                                          g.occlusionTexture.extensions, what + " occlusionTexture");
        mat.occlusionTexture.channel = 0;
        mat.occlusionStrength = static_cast<float>(g.occlusionTexture.strength);
        mat.emissiveTexture = textureRef(ctx, g.emissiveTexture.index, g.emissiveTexture.texCoord,
                                         g.emissiveTexture.extensions, what + " emissiveTexture");
        mat.emissiveTexture.srgb = true;
        ctx.scene->materials.push_back(std::move(mat));
    }
}

}  // namespace heliograph::gltf::detail
