// The sensitivity estimators (sandbox/stats/sensitivity.cpp) on analytic test functions whose indices are known
// in closed form; no DEM. References:
//  - linear model f = c + Σ a_i x_i: OAT relative range |a_i| (max − min of x_i's levels and base) / f(base);
//    Morris elementary effects equal a_i exactly (so μ = a_i, μ* = |a_i|, σ = 0); for independent uniform
//    inputs the Sobol indices are S_i = S_Ti = a_i² / Σ a_j² (additive model, no interactions).
//  - Ishigami function f = sin x1 + a sin² x2 + b x3⁴ sin x1, x_i ~ U(−π, π) (Ishigami & Homma 1990); its
//    partial variances are given in closed form by Sobol' & Levitan (1999) and in Saltelli et al. (2008,
//    "Global Sensitivity Analysis: The Primer", section 4.9), and evaluated below from those formulas.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "sandbox/stats/sensitivity.h"

namespace {

namespace sa = rasp::sensitivity;
constexpr double kPi = 3.14159265358979323846;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

TEST_CASE("OAT relative range of a linear model equals |a_i| times the level span over f(base)") {
    // f = 2 + 3 x0 − 0.5 x1 + 0 x2 at base x = (1, 1, 1): f(base) = 4.5.
    const std::vector<double> a = {3.0, -0.5, 0.0};
    auto f = [&](std::vector<double> x) { return 2.0 + a[0] * x[0] + a[1] * x[1] + a[2] * x[2]; };
    const std::vector<double> base = {1, 1, 1};
    const std::vector<std::vector<double>> levels = {{0.5, 1.5}, {0.0, 3.0}, {0.2, 0.4}};
    std::vector<std::vector<double>> matrix;
    for (int i = 0; i < 3; ++i) {
        std::vector<double> ys;
        for (double l : levels[size_t(i)]) {
            std::vector<double> x = base;
            x[size_t(i)] = l;
            ys.push_back(f(x));
        }
        matrix.push_back({sa::oatRelativeRange(f(base), ys)});
    }
    // |a_i| (max(levels ∪ base) − min(levels ∪ base)) / 4.5, exact up to rounding (1e-14).
    CHECK(matrix[0][0] == doctest::Approx(3.0 * 1.0 / 4.5).epsilon(1e-14));
    CHECK(matrix[1][0] == doctest::Approx(0.5 * 3.0 / 4.5).epsilon(1e-14));
    CHECK(matrix[2][0] == 0.0);
    const auto n = sa::normaliseByMax(matrix);
    CHECK(n[0][0] == 1.0);
    CHECK(n[1][0] == doctest::Approx(0.5 * 3.0 / 3.0).epsilon(1e-14));
    // A failed level is skipped; all failed or a zero base gives NaN.
    CHECK(sa::oatRelativeRange(4.0, {kNaN, 5.0}) == doctest::Approx(0.25));
    CHECK(std::isnan(sa::oatRelativeRange(4.0, {kNaN})));
    CHECK(std::isnan(sa::oatRelativeRange(0.0, {1.0})));
}

TEST_CASE("Morris trajectories move one factor by exactly delta per step on the p-level grid") {
    const int k = 5, p = 4, r = 6;
    const sa::MorrisDesign d = sa::morrisDesign(k, p, r, 30, 7);
    REQUIRE(d.points.size() == size_t(r * (k + 1)));
    CHECK(d.delta == doctest::Approx(4.0 / 6.0));  // Δ = p / (2 (p − 1)), Morris 1991
    for (int t = 0; t < r; ++t) {
        std::vector<int> moved(k, 0);
        for (int j = 0; j <= k; ++j) {
            const auto& x = d.points[size_t(t * (k + 1) + j)];
            for (double v : x) {
                const double l = v * (p - 1);
                CHECK(std::abs(l - std::round(l)) < 1e-12);  // on the grid
                CHECK(v >= 0.0);
                CHECK(v <= 1.0);
            }
            if (j == 0) continue;
            const auto& prev = d.points[size_t(t * (k + 1) + j - 1)];
            int differing = 0;
            for (int i = 0; i < k; ++i)
                if (x[size_t(i)] != prev[size_t(i)]) {
                    ++differing;
                    CHECK(i == d.changed[size_t(t * (k + 1) + j)]);
                    CHECK(std::abs(std::abs(x[size_t(i)] - prev[size_t(i)]) - d.delta) < 1e-12);
                }
            CHECK(differing == 1);
            ++moved[size_t(d.changed[size_t(t * (k + 1) + j)])];
        }
        for (int i = 0; i < k; ++i) CHECK(moved[size_t(i)] == 1);  // every factor once per trajectory
    }
    // Campolongo 2007: the selected set is more spread than the first r candidates without selection
    // (the same random stream: morrisDesign with candidates = r returns exactly those).
    const sa::MorrisDesign first = sa::morrisDesign(k, p, r, r, 7);
    std::vector<int> all(static_cast<size_t>(r));
    std::iota(all.begin(), all.end(), 0);
    CHECK(sa::morrisSpread(d, all) > sa::morrisSpread(first, all));
    // Deterministic: the same seed gives the same design.
    CHECK(sa::morrisDesign(k, p, r, 30, 7).points == d.points);
}

TEST_CASE("Morris indices of a linear model are its coefficients with zero sigma") {
    const std::vector<double> a = {2.0, -1.5, 0.0, 0.25};
    const sa::MorrisDesign d = sa::morrisDesign(4, 4, 8, 24, 11);
    std::vector<double> y;
    for (const auto& x : d.points) y.push_back(1.0 + a[0] * x[0] + a[1] * x[1] + a[2] * x[2] + a[3] * x[3]);
    const sa::MorrisIndices m = sa::morrisIndices(d, y);
    for (int i = 0; i < 4; ++i) {
        // EE_i = a_i exactly; rounding of the differences only (1e-12).
        CHECK(m.mu[size_t(i)] == doctest::Approx(a[size_t(i)]).epsilon(1e-12));
        CHECK(m.muStar[size_t(i)] == doctest::Approx(std::abs(a[size_t(i)])).epsilon(1e-12));
        CHECK(m.sigma[size_t(i)] < 1e-12);
        CHECK(m.effects[size_t(i)] == 8);
    }
    // A failed point removes the two effects it takes part in (the step into it and out of it).
    y[2] = kNaN;  // trajectory 0, point 2
    const sa::MorrisIndices g = sa::morrisIndices(d, y);
    int total = 0;
    for (int e : g.effects) total += e;
    CHECK(total == 4 * 8 - 2);
}

TEST_CASE("Morris sees the interaction of f = u1 u2 + 3 u3 in sigma") {
    // EE_1 = u2 and EE_2 = u1 at the point of the step; on the 4-level grid u is uniform on
    // {0, 1/3, 2/3, 1} at every point of a random trajectory, so E[EE_1] = 0.5 and sd = sqrt(5/27) = 0.430.
    // With 400 trajectories the standard error of μ is 0.43 / 20 = 0.022; tolerance 0.07 (3 standard errors).
    const sa::MorrisDesign d = sa::morrisDesign(3, 4, 400, 400, 3);
    std::vector<double> y;
    for (const auto& x : d.points) y.push_back(x[0] * x[1] + 3.0 * x[2]);
    const sa::MorrisIndices m = sa::morrisIndices(d, y);
    CHECK(m.muStar[0] == doctest::Approx(0.5).epsilon(0.14));
    CHECK(m.muStar[1] == doctest::Approx(0.5).epsilon(0.14));
    CHECK(m.sigma[0] == doctest::Approx(std::sqrt(5.0 / 27.0)).epsilon(0.15));
    CHECK(m.muStar[2] == doctest::Approx(3.0).epsilon(1e-12));
    CHECK(m.sigma[2] < 1e-12);
}

TEST_CASE("Sobol indices of the Ishigami function match the analytic values") {
    const double a = 7.0, b = 0.1;
    const double pi4 = std::pow(kPi, 4), pi8 = std::pow(kPi, 8);
    // Partial variances (Saltelli et al. 2008, section 4.9; Sobol' & Levitan 1999).
    const double V1 = 0.5 * std::pow(1.0 + b * pi4 / 5.0, 2);
    const double V2 = a * a / 8.0;
    const double V13 = b * b * pi8 * (1.0 / 18.0 - 1.0 / 50.0);
    const double V = V1 + V2 + V13;
    const int n = 1 << 14;
    const sa::SobolDesign d = sa::sobolDesign(3, n, 2026);
    REQUIRE(d.points.size() == size_t(n) * 5);
    std::vector<double> y;
    for (const auto& u : d.points) {
        const double x1 = -kPi + 2 * kPi * u[0], x2 = -kPi + 2 * kPi * u[1], x3 = -kPi + 2 * kPi * u[2];
        y.push_back(std::sin(x1) + a * std::sin(x2) * std::sin(x2) + b * std::pow(x3, 4) * std::sin(x1));
    }
    const sa::SobolIndices s = sa::sobolIndices(d, y);
    CHECK(s.samplesUsed == n);
    // Pseudo-random N = 16384: the standard errors of these estimators are about 0.01 for Ishigami
    // (Saltelli 2010, fig. 2 shows errors of order 1e-2 at this N); tolerance 0.03 absolute.
    const double tol = 0.03;
    CHECK(s.variance == doctest::Approx(V).epsilon(0.03));
    CHECK(std::abs(s.first[0] - V1 / V) < tol);   // 0.3139
    CHECK(std::abs(s.first[1] - V2 / V) < tol);   // 0.4424
    CHECK(std::abs(s.first[2] - 0.0) < tol);      // 0
    CHECK(std::abs(s.total[0] - (V1 + V13) / V) < tol);  // 0.5576
    CHECK(std::abs(s.total[1] - V2 / V) < tol);          // 0.4424
    CHECK(std::abs(s.total[2] - V13 / V) < tol);         // 0.2437
}

TEST_CASE("Sobol indices of an additive linear model are a_i squared over the sum of squares") {
    const std::vector<double> a = {1.0, 2.0, 0.5};
    const double sum2 = 1.0 + 4.0 + 0.25;
    const sa::SobolDesign d = sa::sobolDesign(3, 1 << 13, 5);
    std::vector<double> y;
    for (const auto& u : d.points) y.push_back(a[0] * u[0] + a[1] * u[1] + a[2] * u[2]);
    y[7] = kNaN;  // one failed row is skipped
    const sa::SobolIndices s = sa::sobolIndices(d, y);
    CHECK(s.samplesUsed == (1 << 13) - 1);
    for (int i = 0; i < 3; ++i) {
        const double exact = a[size_t(i)] * a[size_t(i)] / sum2;
        // Jansen's total-effect estimator has a small variance for additive models; N = 8192: 0.02.
        CHECK(std::abs(s.first[size_t(i)] - exact) < 0.02);
        CHECK(std::abs(s.total[size_t(i)] - exact) < 0.02);
    }
}
