// What a shading input reads, in the terms the scene model's metallic-roughness material can
// hold: a constant, an affine function of one texture (texel * scale + bias, one channel for
// scalars), an affine function of a primvar, or (for texture coordinates) a uv set with a
// transform. Node networks that fold into one of these render exactly; others do not fold and
// the reader warns and falls back.
#pragma once

#include <glm/glm.hpp>
#include <string>

#include "formats/scene.h"

namespace heliograph::usd {

struct InputSignal {
    enum class Kind { Unset, Constant, Texture, Primvar, Texcoord };
    Kind kind = Kind::Unset;
    int width = 1;              // components of the value (float 1 ... color4 4)
    glm::vec4 value{0.0f};      // Constant
    scene::TextureRef texture;  // Texture: file, colour space, wrap, uv transform and set
    int channel = -1;           // Texture / Primvar of width 1: the component read; -1: rgb(a)
    glm::vec4 scale{1.0f};      // Texture / Primvar: value = source * scale + bias
    glm::vec4 bias{0.0f};
    std::string primvar;         // Primvar; Texcoord / Texture: the uv primvar ("" = the default)
    scene::TextureTransform uv;  // Texcoord
    bool normalMap = false;      // Texture decoded by a normal map node (scale 2, bias -1)
    float normalScale = 1.0f;

    bool isConstant() const { return kind == Kind::Constant; }
    static InputSignal constant(glm::vec4 v, int width) {
        InputSignal s;
        s.kind = Kind::Constant;
        s.value = v;
        s.width = width;
        return s;
    }
};

// x * mul + add, component-wise (a scalar signal's one component is broadcast). False when the
// signal cannot hold the result (a rotated uv transform scaled unevenly).
bool applyAffine(InputSignal& s, glm::vec4 mul, glm::vec4 add);

}  // namespace heliograph::usd
