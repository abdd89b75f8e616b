#include "formats/usd/shading_signal.h"

namespace heliograph::usd {

bool applyAffine(InputSignal& s, glm::vec4 mul, glm::vec4 add) {
    if (s.width == 1) mul = glm::vec4(mul.x), add = glm::vec4(add.x);
    switch (s.kind) {
        case InputSignal::Kind::Unset:
            return false;
        case InputSignal::Kind::Constant:
            s.value = s.value * mul + add;
            return true;
        case InputSignal::Kind::Texture:
        case InputSignal::Kind::Primvar:
            s.scale *= mul;
            s.bias = s.bias * mul + add;
            return true;
        case InputSignal::Kind::Texcoord: {
            // uv' = T R S uv; m uv' + a keeps that form when m is uniform or R is the identity.
            glm::vec2 m(mul), a(add);
            if (s.uv.rotation != 0.0f && m.x != m.y) return false;
            s.uv.scale *= m;
            s.uv.offset = s.uv.offset * m + a;
            return true;
        }
    }
    return false;
}

}  // namespace heliograph::usd
