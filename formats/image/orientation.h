// Applying a file's declared orientation so that row 0 is always the top row and column 0 the
// left. OpenImageIO reports the orientation (Radiance "+Y" / "-X" headers, EXIF) as the
// "Orientation" attribute but returns pixels in file order, so the flip is ours to do.
#pragma once

#include "formats/image/float_image.h"

namespace heliograph::image {

// Orientation codes as in TIFF/EXIF and OpenImageIO: 1 normal, 2 mirrored left-right, 3 rotated
// 180 degrees, 4 mirrored top-bottom. 5..8 transpose the image (width and height swap); lat-long
// files never do that in practice, so they are refused rather than handled.
bool isSupportedOrientation(int orientation);

// Rearranges `image` (read in file order) so it is displayed as orientation 1. Orientation 1
// and any unsupported code leave it untouched.
void reorientToNormal(FloatImage& image, int orientation);

}  // namespace heliograph::image
