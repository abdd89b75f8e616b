// The split-sum LUT's fp64 reference. The GGX-sampled estimator is integrated over the half-vector
// parametrisation (phi, xi = the GGX CDF of cos theta_h), but with the domain where the reflected
// direction is above the horizon found in closed form, so the integrand has no kink inside the
// nodes: for a half vector at theta_h, NdotL = 2 (v.h) cos theta_h - NdotV > 0 holds exactly for
// |phi| < acos(c), c = (NdotV / (2 cos theta_h) - NdotV cos theta_h) / (sin theta_v sin theta_h).
// What is left (the switch between full, partial and empty phi ranges along xi) is a kink in one
// dimension only, which composite Gauss-Legendre panels resolve to ~1e-7.
#include "stages/bake/brdf_reference.h"

#include "stages/bake/sample_tables.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace heliograph::bake {
namespace {

constexpr double kPi = 3.14159265358979323846;

double visibilitySmithGgxCorrelated(double NoV, double NoL, double alpha) {
    const double a2 = alpha * alpha;
    return 0.5 / (NoL * std::sqrt(NoV * NoV * (1 - a2) + a2) + NoV * std::sqrt(NoL * NoL * (1 - a2) + a2));
}

// cos theta_h at xi (the GGX CDF) and the cosine c of phi_max's boundary (NdotL = 0 at
// |phi| = acos(c); c <= -1: every phi, c >= 1: none).
struct HalfVector {
    double cosH, sinH, c;
};

HalfVector halfVectorAt(double xi, double a2, double NoV, double sinV) {
    const double denom = 1 + (a2 - 1) * xi;
    HalfVector h{std::sqrt(std::max(0.0, (1 - xi) / denom)), std::sqrt(std::max(0.0, a2 * xi / denom)), 0.0};
    const double num = h.cosH > 0 ? NoV / (2 * h.cosH) - NoV * h.cosH : 1e300;
    if (sinV * h.sinH > 0) h.c = num / (sinV * h.sinH);
    else h.c = num < 0 ? -2.0 : 2.0;
    return h;
}

}  // namespace

glm::dvec2 lutReferenceFp64(double NoV, double roughness, std::uint32_t panels, std::uint32_t nodes) {
    const double alpha = roughness * roughness, a2 = alpha * alpha;
    const double sinV = std::sqrt(std::max(0.0, 1 - NoV * NoV));
    const auto gl = gaussLegendre(nodes);
    // Where phi_max switches between pi, acos(c) and 0 the phi integral has a square-root kink in
    // xi: those points split the xi range, and each piece is mapped through smoothstep, whose
    // vanishing end slopes turn the kinks into smooth integrands.
    std::vector<double> breaks{0.0};
    constexpr int kScan = 4096;
    double prev = halfVectorAt(0.0, a2, NoV, sinV).c;
    for (int k = 1; k <= kScan; ++k) {
        const double x1 = double(k) / kScan;
        const double c1 = halfVectorAt(x1, a2, NoV, sinV).c;
        for (double level : {-1.0, 1.0}) {
            if ((prev - level) * (c1 - level) >= 0) continue;
            double lo = double(k - 1) / kScan, hi = x1;
            for (int it = 0; it < 60; ++it) {
                const double mid = 0.5 * (lo + hi);
                ((halfVectorAt(lo, a2, NoV, sinV).c - level) * (halfVectorAt(mid, a2, NoV, sinV).c - level) <= 0
                     ? hi
                     : lo) = mid;
            }
            breaks.push_back(0.5 * (lo + hi));
        }
        prev = c1;
    }
    breaks.push_back(1.0);
    std::sort(breaks.begin(), breaks.end());
    glm::dvec2 sum(0.0);
    for (std::size_t b = 0; b + 1 < breaks.size(); ++b) {
        const double x0 = breaks[b], x1 = breaks[b + 1];
        for (std::uint32_t panel = 0; panel < panels; ++panel)
            for (auto [un, uw] : gl) {
                const double u = (panel + un) / panels;
                const double xi = x0 + (x1 - x0) * u * u * (3 - 2 * u);
                const double wXi = (x1 - x0) * 6 * u * (1 - u) * uw / panels;
                const HalfVector h = halfVectorAt(xi, a2, NoV, sinV);
                if (h.cosH <= 0 || h.c >= 1) continue;
                const double phiMax = h.c <= -1 ? kPi : std::acos(h.c);
                for (auto [pn, pw] : gl) {
                    const double phi = pn * phiMax, wPhi = pw * phiMax;
                    const double VoH = sinV * h.sinH * std::cos(phi) + NoV * h.cosH;
                    const double NoL = 2 * VoH * h.cosH - NoV;
                    if (NoL <= 0 || VoH <= 0) continue;
                    const double g = 4 * visibilitySmithGgxCorrelated(NoV, NoL, alpha) * NoL * VoH / h.cosH;
                    const double fc = std::pow(1 - VoH, 5);
                    // phi over [0, pi] stands for [-pi, pi] (symmetric), d(xi1) = d(phi) / 2 pi.
                    sum += (wXi * wPhi / kPi) * glm::dvec2((1 - fc) * g, fc * g);
                }
            }
    }
    return sum;
}

}  // namespace heliograph::bake
