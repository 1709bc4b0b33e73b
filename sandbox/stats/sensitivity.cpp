#include "sandbox/stats/sensitivity.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "sandbox/stats/statistics.h"

namespace rasp::sensitivity {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Uniform in [0, 1) with 53 random bits.
double uniform01(Xoshiro256StarStar& rng) { return double(rng.next() >> 11) * 0x1.0p-53; }
}  // namespace

double oatRelativeRange(double base, const std::vector<double>& atLevels) {
    if (!std::isfinite(base) || base == 0.0) return kNaN;
    double lo = base, hi = base;
    bool any = false;
    for (double f : atLevels) {
        if (!std::isfinite(f)) continue;
        lo = std::min(lo, f);
        hi = std::max(hi, f);
        any = true;
    }
    return any ? (hi - lo) / std::abs(base) : kNaN;
}

std::vector<std::vector<double>> normaliseByMax(const std::vector<std::vector<double>>& m) {
    double top = 0;
    for (const auto& row : m)
        for (double v : row)
            if (std::isfinite(v)) top = std::max(top, std::abs(v));
    std::vector<std::vector<double>> out = m;
    if (top == 0) return out;
    for (auto& row : out)
        for (double& v : row)
            if (std::isfinite(v)) v /= top;
    return out;
}

// ----- Morris ------------------------------------------------------------------------------------------

namespace {
/// One random trajectory (Morris 1991; Saltelli et al. 2008, "Global Sensitivity Analysis: The Primer",
/// section 3.3): a random grid point x*, whose coordinates are then moved one at a time in a random order.
/// With p even and Δ = p / (2 (p − 1)), a coordinate on level l < p/2 can only move up by Δ and one on
/// l ≥ p/2 only down, so every step stays on the grid and every level is equally likely.
void randomTrajectory(int k, int p, Xoshiro256StarStar& rng, std::vector<std::vector<double>>& pts,
                      std::vector<int>& changed) {
    const int half = p / 2;
    std::vector<int> level(k);
    for (int i = 0; i < k; ++i) level[i] = int(rng.below(uint64_t(p)));
    std::vector<int> order(k);
    std::iota(order.begin(), order.end(), 0);
    for (int i = k - 1; i > 0; --i) std::swap(order[i], order[rng.below(uint64_t(i + 1))]);  // Fisher–Yates
    auto unit = [&](const std::vector<int>& l) {
        std::vector<double> x(k);
        for (int i = 0; i < k; ++i) x[i] = double(l[i]) / double(p - 1);
        return x;
    };
    pts.push_back(unit(level));
    changed.push_back(-1);
    for (int i : order) {
        level[i] += level[i] < half ? half : -half;  // Δ in level units is p/2
        pts.push_back(unit(level));
        changed.push_back(i);
    }
}

double trajectoryDistance(const std::vector<std::vector<double>>& pts, int k, int m, int l) {
    double d = 0;
    for (int a = 0; a <= k; ++a)
        for (int b = 0; b <= k; ++b) {
            const auto& x = pts[size_t(m * (k + 1) + a)];
            const auto& y = pts[size_t(l * (k + 1) + b)];
            double s = 0;
            for (int i = 0; i < k; ++i) s += (x[i] - y[i]) * (x[i] - y[i]);
            d += std::sqrt(s);
        }
    return d;
}
}  // namespace

double morrisSpread(const MorrisDesign& d, const std::vector<int>& which) {
    double s = 0;
    for (size_t a = 0; a < which.size(); ++a)
        for (size_t b = a + 1; b < which.size(); ++b) {
            const double dm = trajectoryDistance(d.points, d.factors, which[a], which[b]);
            s += dm * dm;
        }
    return std::sqrt(s);
}

MorrisDesign morrisDesign(int factors, int levels, int trajectories, int candidates, std::uint64_t seed) {
    if (factors < 1) throw std::invalid_argument("morrisDesign: needs at least one factor");
    if (levels < 2 || levels % 2 != 0) throw std::invalid_argument("morrisDesign: levels must be even and >= 2");
    if (trajectories < 1 || candidates < trajectories)
        throw std::invalid_argument("morrisDesign: needs 1 <= trajectories <= candidates");
    const int k = factors;
    Xoshiro256StarStar rng(seed);
    MorrisDesign all;
    all.factors = k;
    all.levels = levels;
    all.delta = double(levels) / (2.0 * double(levels - 1));
    for (int c = 0; c < candidates; ++c) randomTrajectory(k, levels, rng, all.points, all.changed);

    // Greedy removal (Ruano et al. 2012): drop, one at a time, the candidate whose removal leaves the
    // largest spread, until r remain. Pairwise distances are computed once.
    std::vector<std::vector<double>> d2(static_cast<size_t>(candidates), std::vector<double>(size_t(candidates), 0.0));
    for (int a = 0; a < candidates; ++a)
        for (int b = a + 1; b < candidates; ++b) {
            const double dm = trajectoryDistance(all.points, k, a, b);
            d2[size_t(a)][size_t(b)] = d2[size_t(b)][size_t(a)] = dm * dm;
        }
    std::vector<int> keep(static_cast<size_t>(candidates));
    std::iota(keep.begin(), keep.end(), 0);
    while (int(keep.size()) > trajectories) {
        // Removing m lowers Σ d² by the sum of m's row over the kept set: remove the smallest row sum
        // (ties: the earliest, for determinism).
        size_t best = 0;
        double bestSum = std::numeric_limits<double>::infinity();
        for (size_t a = 0; a < keep.size(); ++a) {
            double s = 0;
            for (int b : keep) s += d2[size_t(keep[a])][size_t(b)];
            if (s < bestSum) { bestSum = s; best = a; }
        }
        keep.erase(keep.begin() + long(best));
    }

    MorrisDesign out;
    out.factors = k;
    out.levels = levels;
    out.trajectories = trajectories;
    out.delta = all.delta;
    for (int t : keep)
        for (int j = 0; j <= k; ++j) {
            out.points.push_back(all.points[size_t(t * (k + 1) + j)]);
            out.changed.push_back(all.changed[size_t(t * (k + 1) + j)]);
        }
    return out;
}

MorrisIndices morrisIndices(const MorrisDesign& d, const std::vector<double>& y) {
    const int k = d.factors;
    if (y.size() != d.points.size()) throw std::invalid_argument("morrisIndices: one output per design point");
    std::vector<std::vector<double>> ee(static_cast<size_t>(k));
    for (size_t j = 1; j < d.points.size(); ++j) {
        const int i = d.changed[j];
        if (i < 0) continue;
        if (!std::isfinite(y[j]) || !std::isfinite(y[j - 1])) continue;
        const double step = d.points[j][size_t(i)] - d.points[j - 1][size_t(i)];  // ±Δ
        ee[size_t(i)].push_back((y[j] - y[j - 1]) / step);
    }
    MorrisIndices r;
    for (int i = 0; i < k; ++i) {
        const auto& e = ee[size_t(i)];
        r.effects.push_back(int(e.size()));
        if (e.empty()) {
            r.mu.push_back(kNaN);
            r.muStar.push_back(kNaN);
            r.sigma.push_back(kNaN);
            continue;
        }
        double s = 0, sa = 0;
        for (double v : e) { s += v; sa += std::abs(v); }
        const double mu = s / double(e.size());
        r.mu.push_back(mu);
        r.muStar.push_back(sa / double(e.size()));
        if (e.size() < 2) {
            r.sigma.push_back(kNaN);
        } else {
            double q = 0;
            for (double v : e) q += (v - mu) * (v - mu);
            r.sigma.push_back(std::sqrt(q / double(e.size() - 1)));
        }
    }
    return r;
}

// ----- Sobol -------------------------------------------------------------------------------------------

SobolDesign sobolDesign(int factors, int samples, std::uint64_t seed) {
    if (factors < 1 || samples < 2) throw std::invalid_argument("sobolDesign: needs k >= 1 and N >= 2");
    const int k = factors, n = samples;
    Xoshiro256StarStar rng(seed);
    std::vector<std::vector<double>> a(static_cast<size_t>(n), std::vector<double>(static_cast<size_t>(k)));
    std::vector<std::vector<double>> b = a;
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < k; ++i) a[size_t(j)][size_t(i)] = uniform01(rng);
        for (int i = 0; i < k; ++i) b[size_t(j)][size_t(i)] = uniform01(rng);
    }
    SobolDesign d;
    d.factors = k;
    d.samples = n;
    for (const auto& row : a) d.points.push_back(row);
    for (const auto& row : b) d.points.push_back(row);
    for (int i = 0; i < k; ++i)
        for (int j = 0; j < n; ++j) {
            std::vector<double> row = a[size_t(j)];
            row[size_t(i)] = b[size_t(j)][size_t(i)];
            d.points.push_back(row);
        }
    return d;
}

SobolIndices sobolIndices(const SobolDesign& d, const std::vector<double>& y) {
    const int k = d.factors, n = d.samples;
    if (y.size() != size_t(n) * size_t(k + 2)) throw std::invalid_argument("sobolIndices: one output per point");
    auto fA = [&](int j) { return y[size_t(j)]; };
    auto fB = [&](int j) { return y[size_t(n + j)]; };
    auto fAB = [&](int i, int j) { return y[size_t(n) * size_t(2 + i) + size_t(j)]; };
    std::vector<int> rows;
    for (int j = 0; j < n; ++j) {
        bool ok = std::isfinite(fA(j)) && std::isfinite(fB(j));
        for (int i = 0; i < k && ok; ++i) ok = std::isfinite(fAB(i, j));
        if (ok) rows.push_back(j);
    }
    SobolIndices r;
    r.samplesUsed = int(rows.size());
    r.first.assign(size_t(k), kNaN);
    r.total.assign(size_t(k), kNaN);
    if (rows.size() < 2) return r;
    // V[Y] from the 2 N' outputs of A and B (Saltelli 2010, section 3).
    double mean = 0;
    for (int j : rows) mean += fA(j) + fB(j);
    mean /= double(2 * rows.size());
    double var = 0;
    for (int j : rows) var += (fA(j) - mean) * (fA(j) - mean) + (fB(j) - mean) * (fB(j) - mean);
    var /= double(2 * rows.size() - 1);
    r.variance = var;
    if (!(var > 0)) return r;
    const double nn = double(rows.size());
    for (int i = 0; i < k; ++i) {
        double s1 = 0, st = 0;
        for (int j : rows) {
            // Saltelli 2010 table 2 (b), with f_B centred on the sample mean: E[f_AB_i − f_A] = 0, so the
            // expectation is unchanged, but the variance no longer grows with the output's mean² (for a
            // mean far from zero the uncentred estimator is several times noisier).
            s1 += (fB(j) - mean) * (fAB(i, j) - fA(j));
            st += (fA(j) - fAB(i, j)) * (fA(j) - fAB(i, j));     // Jansen 1999, Saltelli 2010 table 2 (f)
        }
        r.first[size_t(i)] = s1 / nn / var;
        r.total[size_t(i)] = st / (2.0 * nn) / var;
    }
    return r;
}

}  // namespace rasp::sensitivity
