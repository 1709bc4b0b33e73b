#include "contact_models/restitution_calibration.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <mutex>
#include <vector>

namespace rasp {

double clampedHertzRestitution(double zeta) {
    // State (x, u = x'). The dimensionless contact lasts ≈ 3.2 for u(0) = 1. With RK4 at h = 1e-3 the
    // fitted β differs from the one at h = 2e-4 by 1.5e-5 relative (e = 0.2) and less for larger e,
    // although x^{1/4} is not smooth at x = 0 (the dashpot is weak there).
    const double h = 1e-3;
    auto acc = [zeta](double x, double u) {
        if (x <= 0) return 0.0;
        const double s = std::sqrt(x);  // x^{3/2} = x sqrt(x), x^{1/4} = sqrt(sqrt(x)): 4x cheaper than pow
        return -std::max(0.0, x * s + zeta * std::sqrt(s) * u);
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

double discreteClampedRestitution(double zeta, double h) {
    // The engine's step (simulation.cpp): v += h/2 a; x += h v; a = F(x, v); v += h/2 a, with the force
    // seeing the half-step velocity. The contact's first step has x = 0 (the detected overlap is its
    // origin), so its force is zero and the state after it is x = 0, u = 1.
    double x = 0, u = 1, a = 0;
    for (long k = 0; k < 100000000L; ++k) {
        const double vh = u + 0.5 * h * a;
        x += h * vh;
        if (x > 0) {
            const double s = std::sqrt(x);
            const double f = x * s + zeta * std::sqrt(s) * vh;  // x^{3/2} + ζ x^{1/4} u
            a = f > 0 ? -f : 0.0;
        } else {
            a = 0;
        }
        u = vh + 0.5 * h * a;
        // Separating with zero force: the spring only weakens relative to the dashpot from here on, so
        // the force stays zero (F ∝ x^{1/4} (x^{5/4} − ζ|u|)) and the speed is final.
        if (u < 0 && a == 0) return -u;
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

double hertzDimensionlessStep(double dt, double eStar, double rEff, double mEff, double w) {
    if (!(w > 0)) return 0.0;
    // τ = L / w = (m*/K)^{2/5} w^{-1/5}, K = 4/3 E* sqrt(R*)
    const double k = (4.0 / 3.0) * eStar * std::sqrt(rEff);
    return dt * std::pow(k / mEff, 0.4) * std::pow(w, 0.2);
}

namespace {

/// e_h(ζ_k, h_j) on rows ζ_k = ζ_max (k/K)² (quadratic: e(ζ) bends most near ζ = 0; linear interpolation
/// between rows then errs by < 1e-4 relative for e ≥ 0.1) and columns h_j = j Δh. Column 0 is the exact
/// (h → 0) contact. A column is computed on first use: the settling bed meets small h, the cutters
/// large h, and no run needs all of them. e_h oscillates in h with period ≈ h/N (one step more or less
/// before separation, amplitude ≈ 0.05 % at e = 0.65 and N = 20); Δh = 5e-4 resolves it with ≥ 10 columns
/// per period at N ≤ 25.
class DiscreteBetaTable {
public:
    static constexpr int kRows = 256;
    static constexpr double kDh = 5e-4;
    static constexpr int kCols = int(kMaxCalibratedStep / kDh + 0.5) + 1;

    DiscreteBetaTable() : zetaMax_(-std::sqrt(5.0) * dampingBetaForRestitution(0.02)), cols_(kCols) {}

    double beta(double e, double h) const {
        if (e >= 1.0) return 0.0;
        const double t = std::clamp(h / kDh, 0.0, double(kCols - 1));
        const int j = std::min(int(t), kCols - 2);
        const double w = t - j;
        const double z0 = zetaFor(column(j), e);
        const double z1 = w > 0 ? zetaFor(column(j + 1), e) : z0;
        return -((1 - w) * z0 + w * z1) / std::sqrt(5.0);
    }

private:
    struct Column {
        std::once_flag once;
        std::array<double, kRows + 1> e{};
        /// Rows 0..last decrease; beyond, e rises again: at large h and ζ the explicit step overshoots the
        /// dashpot (at h = 0.4, ≈ 8 steps per contact, ζ = 7.4 rebounds with 1.45). Only 0..last is used.
        int last = kRows;
    };

    double rowZeta(int k) const { return zetaMax_ * double(k) * double(k) / (double(kRows) * kRows); }

    const Column& column(int j) const {
        Column& c = cols_[j];
        std::call_once(c.once, [&] {
            for (int k = 0; k <= kRows; ++k)
                c.e[k] = j == 0 ? clampedHertzRestitution(rowZeta(k)) : discreteClampedRestitution(rowZeta(k), j * kDh);
            c.last = 1;
            while (c.last < kRows && c.e[c.last + 1] < c.e[c.last]) ++c.last;
        });
        return c;
    }

    /// ζ with e_h(ζ) = e in one column (e descending over rows 0..last; linear between rows). Below the
    /// column's smallest e: the ζ that gives it, the most a step this coarse can damp.
    double zetaFor(const Column& c, double e) const {
        const auto& col = c.e;
        if (e <= col[c.last]) return rowZeta(c.last);
        const auto it = std::lower_bound(col.begin(), col.begin() + c.last + 1, e, [](double a, double b) { return a > b; });
        const int k = std::max(1, int(it - col.begin()));
        // e above row 0 (the discrete elastic contact may rebound a little below 1): no damping.
        const double w = std::clamp((col[k - 1] - e) / (col[k - 1] - col[k]), 0.0, 1.0);
        return (1 - w) * rowZeta(k - 1) + w * rowZeta(k);
    }

    double zetaMax_;
    mutable std::vector<Column> cols_;
};

}  // namespace

double discreteDampingBeta(double e, double h) {
    static const DiscreteBetaTable table;  // thread-safe one-time construction (C++11 static init)
    return table.beta(e, h);
}

}  // namespace rasp
