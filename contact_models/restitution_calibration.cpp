#include "contact_models/restitution_calibration.h"

#include <algorithm>
#include <cmath>

namespace rasp {

double clampedHertzRestitution(double zeta) {
    // State (x, u = x'). The dimensionless contact lasts ≈ 3.2 for u(0) = 1. With RK4 at h = 1e-3 the
    // fitted β differs from the one at h = 2e-4 by 1.5e-5 relative (e = 0.2) and less for larger e,
    // although x^{1/4} is not smooth at x = 0 (the dashpot is weak there).
    const double h = 1e-3;
    auto acc = [zeta](double x, double u) {
        if (x <= 0) return 0.0;
        return -std::max(0.0, std::pow(x, 1.5) + zeta * std::pow(x, 0.25) * u);
    };
    double x = 0, u = 1;
    for (int k = 0; k < 10000000; ++k) {
        const double k1x = u, k1u = acc(x, u);
        const double k2x = u + 0.5 * h * k1u, k2u = acc(x + 0.5 * h * k1x, u + 0.5 * h * k1u);
        const double k3x = u + 0.5 * h * k2u, k3u = acc(x + 0.5 * h * k2x, u + 0.5 * h * k2u);
        const double k4x = u + h * k3u, k4u = acc(x + h * k3x, u + h * k3u);
        const double xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
        const double un = u + h / 6 * (k1u + 2 * k2u + 2 * k3u + k4u);
        if (xn <= 0 && k > 0) return -un;  // free flight after F_n reached 0: speed is constant
        x = xn;
        u = un;
        if (u <= 0 && acc(x, u) == 0.0) return -u;  // force is zero and separating: flies off
    }
    return -u;
}

double dampingBetaForRestitution(double e) {
    if (e >= 1.0) return 0.0;
    // e(ζ) decreases monotonically from 1 at ζ = 0.
    double lo = 0, hi = 1;
    while (clampedHertzRestitution(hi) > e) hi *= 2;
    for (int it = 0; it < 60 && hi - lo > 1e-10 * hi; ++it) {
        const double mid = 0.5 * (lo + hi);
        (clampedHertzRestitution(mid) > e ? lo : hi) = mid;
    }
    return -0.5 * (lo + hi) / std::sqrt(5.0);
}

}  // namespace rasp
