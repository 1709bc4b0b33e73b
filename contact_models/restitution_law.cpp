#include "contact_models/restitution_law.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "contact_models/restitution_calibration.h"

namespace rasp {

double thorntonRestitution(double v, double vy) {
    if (!(v > vy)) return 1.0;
    const double r = vy / v;  // Thornton (1997) eq. 41 in terms of V_y/V_i
    const double a = std::sqrt(6.0 * std::sqrt(3.0) / 5.0);
    const double b = std::sqrt(1.0 - r * r / 6.0);
    const double c = std::pow(r / (r + 2.0 * std::sqrt(6.0 / 5.0 - r * r / 5.0)), 0.25);
    return a * b * c;
}

namespace {
/// e(ζ) of the clamped contact on a uniform grid of ζ in [0, ζ(e_min)]; e decreases monotonically.
struct BetaTable {
    static constexpr int kN = 400;
    static constexpr double kEMin = 0.02;
    std::vector<double> zeta, e;
    BetaTable() {
        const double zetaMax = -std::sqrt(5.0) * dampingBetaForRestitution(kEMin);
        zeta.resize(kN + 1);
        e.resize(kN + 1);
        for (int k = 0; k <= kN; ++k) {
            zeta[k] = zetaMax * double(k) / kN;
            e[k] = k == 0 ? 1.0 : clampedHertzRestitution(zeta[k]);
        }
    }
    double betaFor(double target) const {
        if (target >= 1.0) return 0.0;
        if (target <= e.back()) return -zeta.back() / std::sqrt(5.0);
        // first index with e[k] <= target (e descending)
        const auto it = std::lower_bound(e.begin(), e.end(), target, [](double a, double b) { return a > b; });
        const int k = int(it - e.begin());
        const double w = (e[k - 1] - target) / (e[k - 1] - e[k]);
        return -((1 - w) * zeta[k - 1] + w * zeta[k]) / std::sqrt(5.0);
    }
};
}  // namespace

double dampingBetaFromTable(double e) {
    static const BetaTable table;  // thread-safe one-time construction (C++11 static init)
    return table.betaFor(e);
}

}  // namespace rasp
