// scene::Material as a UsdPreviewSurface network (scene_layer.h). Each texture is a UsdUVTexture
// whose scale and bias carry what glTF multiplies in (usdImaging's UsdUVTexture reads
// texel * scale + bias): the base colour factor (rgb and alpha), metallic and roughness
// factors on the channel glTF packs them in, a normal map's -1..1 decoding times its scale on
// x and y, and occlusion's strength as 1 + s * (texel - 1).
#include "formats/usd/scene_layer_materials.h"

#include "formats/usd/scene_layer_text.h"

#include <cmath>

namespace heliograph::usd {
using namespace layer_text;

namespace {
const char* wrapName(scene::Wrap w) {
    switch (w) {
        case scene::Wrap::Clamp: return "clamp";
        case scene::Wrap::Mirror: return "mirror";
        case scene::Wrap::Black: return "black";
        default: return "repeat";
    }
}

const char* channelOutput(int channel) {
    static const char* names[] = {"r", "g", "b", "a"};
    return channel >= 0 && channel <= 3 ? names[channel] : "rgb";
}

bool identity(const scene::TextureTransform& t) {
    return t.offset == glm::vec2(0.0f) && t.rotation == 0.0f && t.scale == glm::vec2(1.0f);
}

struct Network {
    const std::string& path;  // the Material prim
    const TextureFileFn& textureFile;
    std::string shaders;      // the texture, transform and reader prims
    std::string surface;      // the UsdPreviewSurface's inputs
    bool stReader = false;

    // A UsdUVTexture for `ref` named `name`; returns its path, or "" when the file is left out.
    std::string texture(const std::string& name, const scene::TextureRef& ref, glm::vec4 scale, glm::vec4 bias,
                        bool color) {
        const std::string file = textureFile(ref);
        if (file.empty()) return "";
        std::string st = path + "/StReader.outputs:result";
        stReader = true;
        if (!identity(ref.transform)) {
            const auto& t = ref.transform;
            shaders += fmt::format(
                "        def Shader \"{0}Transform\"\n        {{\n"
                "            uniform token info:id = \"UsdTransform2d\"\n"
                "            float2 inputs:in.connect = <{1}>\n"
                "            float inputs:rotation = {2}\n"
                "            float2 inputs:scale = {3}\n"
                "            float2 inputs:translation = {4}\n"
                "            float2 outputs:result\n        }}\n\n",
                name, st, num(float(t.rotation * 180.0 / M_PI)), tuple(t.scale), tuple(t.offset));
            st = path + "/" + name + "Transform.outputs:result";
        }
        shaders += fmt::format("        def Shader \"{}\"\n        {{\n", name);
        shaders += "            uniform token info:id = \"UsdUVTexture\"\n";
        shaders += fmt::format("            float4 inputs:bias = {}\n", tuple(bias));
        shaders += fmt::format("            asset inputs:file = @{}@\n", file);
        shaders += fmt::format("            float4 inputs:scale = {}\n", tuple(scale));
        shaders += fmt::format("            token inputs:sourceColorSpace = \"{}\"\n", color && ref.srgb ? "sRGB" : "raw");
        shaders += fmt::format("            float2 inputs:st.connect = <{}>\n", st);
        shaders += fmt::format("            token inputs:wrapS = \"{}\"\n", wrapName(ref.wrapS));
        shaders += fmt::format("            token inputs:wrapT = \"{}\"\n", wrapName(ref.wrapT));
        shaders += "            float outputs:a\n            float outputs:b\n            float outputs:g\n";
        shaders += "            float outputs:r\n            float3 outputs:rgb\n        }\n\n";
        return path + "/" + name;
    }

    void input(const std::string& type, const std::string& name, const std::string& value) {
        surface += fmt::format("            {} inputs:{} = {}\n", type, name, value);
    }
    void connect(const std::string& type, const std::string& name, const std::string& source) {
        surface += fmt::format("            {} inputs:{}.connect = <{}>\n", type, name, source);
    }
};
}  // namespace

std::string previewSurfaceMaterial(const scene::Material& m, const std::string& name, const std::string& path,
                                   bool vertexColors, const TextureFileFn& textureFile,
                                   std::vector<std::string>& warnings) {
    Network n{path, textureFile, {}, {}, false};
    const glm::vec4 zero(0.0f);
    const glm::vec4 base = m.baseColorFactor;
    std::string baseTexture;
    if (m.baseColorTexture.valid()) baseTexture = n.texture("BaseColor", m.baseColorTexture, base, zero, true);
    if (!baseTexture.empty()) {
        n.connect("color3f", "diffuseColor", baseTexture + ".outputs:rgb");
    } else if (vertexColors && glm::vec3(base) == glm::vec3(1.0f)) {
        // glTF's COLOR_0 times a white factor: the primvar itself, as a primvar reader says.
        n.shaders += fmt::format(
            "        def Shader \"DisplayColor\"\n        {{\n"
            "            uniform token info:id = \"UsdPrimvarReader_float3\"\n"
            "            float3 inputs:fallback = (1, 1, 1)\n"
            "            string inputs:varname = \"displayColor\"\n"
            "            float3 outputs:result\n        }}\n\n");
        n.connect("color3f", "diffuseColor", path + "/DisplayColor.outputs:result");
    } else {
        n.input("color3f", "diffuseColor", tuple(glm::vec3(base)));
    }
    if (vertexColors && (!baseTexture.empty() || glm::vec3(base) != glm::vec3(1.0f)))
        warnings.push_back(fmt::format("{}: vertex colours multiply its base colour {}, which UsdPreviewSurface "
                                       "cannot say; the layer leaves the vertex colours out",
                                       m.name, baseTexture.empty() ? "factor" : "texture"));
    if (m.alphaMode != scene::AlphaMode::Opaque) {
        // glTF's alpha: the factor times the base texture's alpha (its scale carries the factor).
        if (!baseTexture.empty())
            n.connect("float", "opacity", baseTexture + ".outputs:a");
        else
            n.input("float", "opacity", num(base.a));
        if (m.alphaMode == scene::AlphaMode::Mask) n.input("float", "opacityThreshold", num(m.alphaCutoff));
    }
    auto scalar = [&](const char* input, const char* node, const scene::TextureRef& t, float factor) {
        std::string tex;
        if (t.valid()) tex = n.texture(node, t, glm::vec4(factor, factor, factor, 1.0f), zero, false);
        if (!tex.empty())
            n.connect("float", input, tex + ".outputs:" + channelOutput(t.channel < 0 ? 0 : t.channel));
        else
            n.input("float", input, num(factor));
    };
    if (m.specularWorkflow) {
        n.input("int", "useSpecularWorkflow", "1");
        n.input("color3f", "specularColor", tuple(m.specularColor));
    } else {
        scalar("metallic", "Metallic", m.metallicTexture, m.metallicFactor);
    }
    scalar("roughness", "Roughness", m.roughnessTexture, m.roughnessFactor);
    const glm::vec3 emissive = m.emissiveFactor * m.emissiveStrength;
    std::string emissiveTexture;
    if (m.emissiveTexture.valid() && emissive != glm::vec3(0.0f))
        emissiveTexture = n.texture("Emissive", m.emissiveTexture, glm::vec4(emissive, 1.0f), zero, true);
    if (!emissiveTexture.empty())
        n.connect("color3f", "emissiveColor", emissiveTexture + ".outputs:rgb");
    else if (emissive != glm::vec3(0.0f))
        n.input("color3f", "emissiveColor", tuple(emissive));
    if (m.normalTexture.valid()) {
        // Texels 0..1 to -1..1, x and y times glTF's normal scale.
        const float k = m.normalScale;
        const std::string tex = n.texture("Normal", m.normalTexture, glm::vec4(2 * k, 2 * k, 2, 1),
                                          glm::vec4(-k, -k, -1, 0), false);
        if (!tex.empty()) n.connect("normal3f", "normal", tex + ".outputs:rgb");
    }
    if (m.occlusionTexture.valid()) {
        const float s = m.occlusionStrength;
        const std::string tex =
            n.texture("Occlusion", m.occlusionTexture, glm::vec4(s, s, s, 1), glm::vec4(1 - s, 1 - s, 1 - s, 0), false);
        const int c = m.occlusionTexture.channel < 0 ? 0 : m.occlusionTexture.channel;
        if (!tex.empty()) n.connect("float", "occlusion", tex + ".outputs:" + channelOutput(c));
    }
    n.input("float", "ior", num(m.ior));

    std::string out = fmt::format("    def Material \"{}\"\n    {{\n", name);
    out += fmt::format("        token outputs:surface.connect = <{}/Surface.outputs:surface>\n\n", path);
    out += "        def Shader \"Surface\"\n        {\n            uniform token info:id = \"UsdPreviewSurface\"\n";
    out += n.surface;
    out += "            token outputs:surface\n        }\n\n";
    if (n.stReader)
        out += "        def Shader \"StReader\"\n        {\n"
               "            uniform token info:id = \"UsdPrimvarReader_float2\"\n"
               "            string inputs:varname = \"st\"\n"
               "            float2 outputs:result\n        }\n\n";
    out += n.shaders;
    while (out.ends_with("\n\n")) out.pop_back();
    out += "    }\n";
    return out;
}

}  // namespace heliograph::usd
