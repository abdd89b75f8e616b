// The built-in OpenColorIO config, made in code (Debian ships no ACES config), used when neither
// --ocio nor $OCIO names one. Internal to the colour module.
//
//   reference / scene_linear / rendering:  lin_rec709  (Linear Rec.709 (sRGB), lin_srgb)
//   srgb_texture   sRGB-encoded Rec.709 (sRGB - Texture, sRGB)
//   g22_rec709, g18_rec709   pure 2.2 / 1.8 gamma Rec.709 (MaterialX's names)
//   acescg         linear AP1 (ACEScg, lin_ap1), OCIO's built-in AP1 -> Rec.709 (Bradford)
//   aces2065-1     linear AP0 (ACES2065-1, lin_ap0)
//   raw            data, never converted (Raw, Utility - Raw)
//   srgb_display   the sRGB display encoding of lin_rec709
//   display sRGB, view Raw -> srgb_display
//
// The sRGB display's other views, Neutral (Khronos PBR Neutral, the default) and ACES fitted,
// are Heliograph's tone curves computed by the renderer's display pass before the same sRGB
// encoding (OCIO 2.1 has no transform for PBR Neutral; a 3D LUT would only approximate it), so
// the default frames are what they were before colour management.
#pragma once

#include <OpenColorIO/OpenColorIO.h>

namespace heliograph::colour::detail {

namespace OCIO = OCIO_NAMESPACE;

OCIO::ConstConfigRcPtr builtinConfig();

}  // namespace heliograph::colour::detail
