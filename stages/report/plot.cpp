#include "stages/report/plot.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "formats/image/text_render.h"

namespace heliograph::report {
namespace {

constexpr const char* kFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

struct Axes {
    double x0, x1, y0, y1;  // log10 ranges
    int left = 90, right = 340, top = 50, bottom = 60, w, h;
    int px(double ms) const { return left + int((std::log10(ms) - x0) / (x1 - x0) * (w - left - right)); }
    int py(double e) const { return h - bottom - int((std::log10(e) - y0) / (y1 - y0) * (h - top - bottom)); }
};

using image::FloatImage;

// The pixels of [x0, x1] x [y0, y1] inside the image set to c (opaque).
void fillRect(FloatImage& b, int x0, int y0, int x1, int y1, const float* c) {
    for (int y = std::max(y0, 0); y <= std::min(y1, b.height - 1); ++y)
        for (int x = std::max(x0, 0); x <= std::min(x1, b.width - 1); ++x) {
            float* p = &b.at(x, y, 0);
            p[0] = c[0], p[1] = c[1], p[2] = c[2], p[3] = 1.0f;
        }
}

void line(FloatImage& b, int x0, int y0, int x1, int y1, const float* c, bool dashed = false) {
    int n = std::max({std::abs(x1 - x0), std::abs(y1 - y0), 1});
    for (int i = 0; i <= n; ++i) {
        if (dashed && (i / 6) % 2) continue;
        int x = x0 + (x1 - x0) * i / n, y = y0 + (y1 - y0) * i / n;
        fillRect(b, x, y, x + 1, y + 1, c);
    }
}

void text(FloatImage& b, int x, int y, const std::string& s, int size, const float* c) {
    static const bool haveFont = std::filesystem::exists(kFont);
    const float colour[4] = {c[0], c[1], c[2], 1.0f};
    if (haveFont) image::renderText(b, x, y, s, size, kFont, colour);
}

}  // namespace

std::vector<std::uint8_t> plotErrorAgainstTime(const std::vector<Series>& series, const std::string& title, int width,
                                               int height) {
    FloatImage b{width, height, 4, std::vector<float>(std::size_t(width) * height * 4, 1.0f)};
    double tmin = 1e300, tmax = 0, emin = 1e300, emax = 0;
    for (const auto& s : series)
        for (auto [t, e] : s.points) {
            t = std::max(t, 1e-3);
            e = std::max(e, 1e-6);
            tmin = std::min(tmin, t), tmax = std::max(tmax, t), emin = std::min(emin, e), emax = std::max(emax, e);
        }
    if (tmax <= 0) tmin = 1, tmax = 10, emin = 1e-3, emax = 1;
    Axes a{std::floor(std::log10(tmin)), std::ceil(std::log10(tmax) + 1e-9), std::floor(std::log10(emin)),
           std::ceil(std::log10(emax) + 1e-9)};
    if (a.x1 <= a.x0) a.x1 = a.x0 + 1;
    if (a.y1 <= a.y0) a.y1 = a.y0 + 1;
    a.w = width, a.h = height;
    const float grey[3] = {0.85f, 0.85f, 0.85f}, black[3] = {0.1f, 0.1f, 0.1f};
    for (double d = a.x0; d <= a.x1 + 1e-9; d += 1) {
        int x = a.px(std::pow(10.0, d));
        line(b, x, a.top, x, height - a.bottom, grey);
        char label[32];
        if (d >= 3)
            std::snprintf(label, sizeof label, "%g s", std::pow(10.0, d - 3));
        else
            std::snprintf(label, sizeof label, "%g ms", std::pow(10.0, d));
        text(b, x - 20, height - a.bottom + 22, label, 14, black);
    }
    for (double d = a.y0; d <= a.y1 + 1e-9; d += 1) {
        int y = a.py(std::pow(10.0, d));
        line(b, a.left, y, width - a.right, y, grey);
        char buf[32];
        std::snprintf(buf, sizeof buf, "%g%%", 100.0 * std::pow(10.0, d));
        text(b, 8, y + 5, buf, 14, black);
    }
    line(b, a.left, height - a.bottom, width - a.right, height - a.bottom, black);
    line(b, a.left, a.top, a.left, height - a.bottom, black);
    text(b, a.left, 30, title, 18, black);
    text(b, (width - a.right) / 2, height - 12, "run time (log)", 14, black);
    int legendY = a.top + 10;
    for (const auto& s : series) {
        const float c[3] = {s.color.r, s.color.g, s.color.b};
        auto pts = s.points;
        std::sort(pts.begin(), pts.end());
        for (std::size_t i = 0; i + 1 < pts.size(); ++i)
            line(b, a.px(std::max(pts[i].first, 1e-3)), a.py(std::max(pts[i].second, 1e-6)),
                 a.px(std::max(pts[i + 1].first, 1e-3)), a.py(std::max(pts[i + 1].second, 1e-6)), c, s.hollow);
        const float white[3] = {1.0f, 1.0f, 1.0f};
        for (std::size_t i = 0; i < s.points.size(); ++i) {
            int x = a.px(std::max(s.points[i].first, 1e-3)), y = a.py(std::max(s.points[i].second, 1e-6));
            fillRect(b, x - 3, y - 3, x + 3, y + 3, c);
            if (s.hollow) fillRect(b, x - 1, y - 1, x + 1, y + 1, white);
            if (int(i) == s.highlight) {  // the default: a ring around the point
                line(b, x - 8, y - 8, x + 8, y - 8, black), line(b, x - 8, y + 8, x + 8, y + 8, black);
                line(b, x - 8, y - 8, x - 8, y + 8, black), line(b, x + 8, y - 8, x + 8, y + 8, black);
            }
        }
        fillRect(b, width - a.right + 12, legendY - 8, width - a.right + 24, legendY + 2, c);
        if (s.hollow) fillRect(b, width - a.right + 15, legendY - 5, width - a.right + 21, legendY - 1, white);
        text(b, width - a.right + 30, legendY + 2, s.name, 13, black);
        legendY += 20;
    }
    text(b, width - a.right + 12, legendY + 10, "[ ] = default", 13, black);
    // As OpenImageIO converts float to 8 bits: clamped, rounded to nearest.
    std::vector<std::uint8_t> out(b.pixels.size());
    for (std::size_t i = 0; i < out.size(); ++i)
        out[i] = std::uint8_t(std::lround(std::clamp(b.pixels[i], 0.0f, 1.0f) * 255.0f));
    return out;
}

}  // namespace heliograph::report
