// What the bake tests share: small settings that bake in well under a second on lavapipe, and a
// fixture that bakes a lat-long with its own LUT.
#pragma once

#include "stages/bake/reference.h"
#include "tests/support/gpu_fixture.h"

namespace heliograph::test {

// A 64^2 cube, 16^2 irradiance, 256 GGX samples and a tiny LUT (the LUT is tested on its own).
inline bake::BakeSettings smallBakeSettings() {
    bake::BakeSettings s;
    s.cubeSize = 64;
    s.irradianceSize = 16;
    s.irradianceSamples = 512;
    s.prefilterSamples = 256;
    s.lutSize = 16;
    s.lutSamples = 8;
    return s;
}

class BakeTest : public GpuTest {
protected:
    bake::BakeResult bakeImage(const bake::reference::LatLong& l, const bake::BakeSettings& s = smallBakeSettings()) {
        auto lut = baker().bakeBrdfLut(s, nullptr);
        return baker().bakeLatLong(l.rgba.data(), l.width, l.height, s, lut, "test");
    }
};

}  // namespace heliograph::test
