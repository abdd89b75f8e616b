// Independent references for colour conversions, computed in fp64 from first principles: RGB <->
// XYZ matrices from chromaticities (SMPTE RP 177), Bradford chromatic adaptation, the sRGB curve
// of IEC 61966-2-1. Nothing here calls OpenColorIO.
#pragma once

#include <glm/glm.hpp>

#include <cmath>

namespace heliograph::test {

// RGB -> XYZ for primaries r, g, b and white w (xy chromaticities).
inline glm::dmat3 rgbToXyz(glm::dvec2 r, glm::dvec2 g, glm::dvec2 b, glm::dvec2 w) {
    auto xyz = [](glm::dvec2 c) { return glm::dvec3(c.x / c.y, 1.0, (1.0 - c.x - c.y) / c.y); };
    glm::dmat3 m(xyz(r), xyz(g), xyz(b));  // columns
    glm::dvec3 s = glm::inverse(m) * xyz(w);
    return glm::dmat3(m[0] * s.x, m[1] * s.y, m[2] * s.z);
}

// Bradford adaptation of XYZ from white `from` to white `to`.
inline glm::dmat3 bradford(glm::dvec2 from, glm::dvec2 to) {
    const glm::dmat3 b = glm::transpose(glm::dmat3(0.8951, 0.2664, -0.1614, -0.7502, 1.7135, 0.0367, 0.0389,
                                                   -0.0685, 1.0296));
    auto xyz = [](glm::dvec2 c) { return glm::dvec3(c.x / c.y, 1.0, (1.0 - c.x - c.y) / c.y); };
    glm::dvec3 a = b * xyz(from), z = b * xyz(to);
    glm::dmat3 scale(1.0);
    for (int i = 0; i < 3; ++i) scale[i][i] = z[i] / a[i];
    return glm::inverse(b) * scale * b;
}

inline const glm::dvec2 kD65{0.3127, 0.3290}, kAcesWhite{0.32168, 0.33767};

inline glm::dmat3 rec709ToXyz() { return rgbToXyz({0.64, 0.33}, {0.30, 0.60}, {0.15, 0.06}, kD65); }
inline glm::dmat3 ap1ToXyz() { return rgbToXyz({0.713, 0.293}, {0.165, 0.830}, {0.128, 0.044}, kAcesWhite); }
inline glm::dmat3 ap0ToXyz() { return rgbToXyz({0.7347, 0.2653}, {0.0, 1.0}, {0.0001, -0.0770}, kAcesWhite); }

// ACEScg (AP1, ACES white) -> linear Rec.709 (D65), Bradford-adapted.
inline glm::dmat3 ap1ToRec709() { return glm::inverse(rec709ToXyz()) * bradford(kAcesWhite, kD65) * ap1ToXyz(); }
inline glm::dmat3 ap0ToRec709() { return glm::inverse(rec709ToXyz()) * bradford(kAcesWhite, kD65) * ap0ToXyz(); }

inline double srgbDecode(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }

}  // namespace heliograph::test
