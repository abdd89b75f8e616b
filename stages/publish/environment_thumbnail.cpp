#include "stages/publish/environment_thumbnail.h"

#include <algorithm>
#include <cmath>

#include "formats/image/image_writers.h"
#include "stages/render/tonemap.h"

namespace heliograph::publish {

std::vector<std::uint8_t> environmentThumbnail(const image::FloatImage& src, int width) {
    const int w = std::max(2, std::min(width, src.width)), h = std::max(1, w / 2);
    const int ch = src.channels;
    std::vector<glm::vec3> box(std::size_t(w) * h, glm::vec3(0.0f));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const int x0 = x * src.width / w, x1 = std::max(x0 + 1, (x + 1) * src.width / w);
            const int y0 = y * src.height / h, y1 = std::max(y0 + 1, (y + 1) * src.height / h);
            glm::dvec3 sum(0.0);
            for (int sy = y0; sy < y1; ++sy)
                for (int sx = x0; sx < x1; ++sx)
                    for (int c = 0; c < 3; ++c) sum[c] += std::max(0.0f, src.at(sx, sy, std::min(c, ch - 1)));
            box[std::size_t(y) * w + x] = glm::vec3(sum / double((x1 - x0) * (y1 - y0)));
        }
    double logSum = 0;
    for (const auto& c : box) logSum += std::log(1e-6 + 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b);
    const float exposure = float(0.18 / std::exp(logSum / double(box.size())));
    std::vector<std::uint8_t> rgba(box.size() * 4);
    for (std::size_t i = 0; i < box.size(); ++i) {
        const glm::vec3 c = render::tonemapPbrNeutral(box[i] * exposure);
        for (int k = 0; k < 3; ++k) rgba[4 * i + k] = render::encodeSrgb8(c[k]);
        rgba[4 * i + 3] = 255;
    }
    return image::encodePng(rgba, w, h, 4);
}

}  // namespace heliograph::publish
