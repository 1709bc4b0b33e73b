#include "sandbox/stats/model_selection.h"

#include <Eigen/Dense>
#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>

#include "sandbox/core/errors.h"
#include "sandbox/stats/statistics.h"

namespace rasp {

double chi2Quantile(double dof, double p) {
    if (!(p > 0 && p < 1)) throw InputError("chi2Quantile: p must lie in (0, 1), found " + std::to_string(p));
    // Boost inverts P(ν/2, x/2) = p by Halley iteration to full double precision (Boost.Math,
    // "Chi Squared Distribution"); the default policy throws on a domain error instead of returning NaN.
    return boost::math::quantile(boost::math::chi_squared_distribution<double>(std::max(dof, 1.0)), p);
}

Minimum minimize1D(const std::function<double(double)>& f, double lo, double hi, int grid, double tol) {
    Minimum m;
    grid = std::max(grid, 3);
    std::vector<double> xs(grid), fs(grid);
    int best = 0;
    for (int i = 0; i < grid; ++i) {
        xs[i] = lo + (hi - lo) * i / (grid - 1);
        fs[i] = f(xs[i]);
        ++m.evaluations;
        if (fs[i] < fs[best]) best = i;
    }
    double a = xs[std::max(0, best - 1)], b = xs[std::min(grid - 1, best + 1)];
    // Golden section (Kiefer 1953) in [a, b].
    const double invPhi = (std::sqrt(5.0) - 1) / 2;
    double c = b - invPhi * (b - a), d = a + invPhi * (b - a);
    double fc = f(c), fd = f(d);
    m.evaluations += 2;
    double bx = xs[best], bf = fs[best];
    while (b - a > tol) {
        if (fc < fd) { b = d; d = c; fd = fc; c = b - invPhi * (b - a); fc = f(c); }
        else { a = c; c = d; fc = fd; d = a + invPhi * (b - a); fd = f(d); }
        ++m.evaluations;
    }
    if (fc < bf) { bx = c; bf = fc; }
    if (fd < bf) { bx = d; bf = fd; }
    m.u = {bx};
    m.f = bf;
    return m;
}

Minimum minimizeBox(const std::function<double(const std::vector<double>&)>& f, const std::vector<double>& lo,
                    const std::vector<double>& hi, int grid, double ftol, int maxEval) {
    const size_t nd = lo.size();
    Minimum m;
    grid = std::max(grid, 2);
    auto clampBox = [&](std::vector<double> u) {
        for (size_t i = 0; i < nd; ++i) u[i] = std::clamp(u[i], lo[i], hi[i]);
        return u;
    };
    auto eval = [&](const std::vector<double>& u) { ++m.evaluations; return f(u); };
    // Grid (nd ≤ 3 in practice).
    size_t total = 1;
    for (size_t i = 0; i < nd; ++i) total *= size_t(grid);
    std::vector<double> bestU(nd);
    double bestF = std::numeric_limits<double>::infinity();
    for (size_t idx = 0; idx < total; ++idx) {
        std::vector<double> u(nd);
        size_t r = idx;
        for (size_t i = 0; i < nd; ++i) {
            u[i] = lo[i] + (hi[i] - lo[i]) * double(r % grid) / (grid - 1);
            r /= grid;
        }
        const double v = eval(u);
        if (v < bestF) { bestF = v; bestU = u; }
    }
    // Nelder–Mead with the standard coefficients (reflection 1, expansion 2, contraction ½, shrink ½).
    std::vector<std::vector<double>> s{bestU};
    std::vector<double> fs{bestF};
    for (size_t i = 0; i < nd; ++i) {
        std::vector<double> u = bestU;
        const double step = (hi[i] - lo[i]) / (grid - 1) * 0.5;
        u[i] = (u[i] + step <= hi[i]) ? u[i] + step : u[i] - step;
        s.push_back(u);
        fs.push_back(eval(u));
    }
    while (m.evaluations < maxEval) {
        std::vector<size_t> ord(nd + 1);
        std::iota(ord.begin(), ord.end(), 0);
        std::stable_sort(ord.begin(), ord.end(), [&](size_t a, size_t b) { return fs[a] < fs[b]; });
        std::vector<std::vector<double>> s2;
        std::vector<double> f2;
        for (size_t i : ord) { s2.push_back(s[i]); f2.push_back(fs[i]); }
        s = s2;
        fs = f2;
        if (fs[nd] - fs[0] < ftol) break;
        std::vector<double> cen(nd, 0.0);
        for (size_t j = 0; j < nd; ++j)
            for (size_t i = 0; i < nd; ++i) cen[i] += s[j][i] / double(nd);
        auto along = [&](double c) {
            std::vector<double> u(nd);
            for (size_t i = 0; i < nd; ++i) u[i] = cen[i] + c * (s[nd][i] - cen[i]);
            return clampBox(u);
        };
        const auto xr = along(-1.0);
        const double fr = eval(xr);
        if (fr < fs[0]) {
            const auto xe = along(-2.0);
            const double fe = eval(xe);
            if (fe < fr) { s[nd] = xe; fs[nd] = fe; } else { s[nd] = xr; fs[nd] = fr; }
        } else if (fr < fs[nd - 1]) {
            s[nd] = xr; fs[nd] = fr;
        } else {
            const auto xc = fr < fs[nd] ? along(-0.5) : along(0.5);
            const double fc = eval(xc);
            if (fc < std::min(fr, fs[nd])) { s[nd] = xc; fs[nd] = fc; }
            else {
                for (size_t j = 1; j <= nd; ++j) {
                    for (size_t i = 0; i < nd; ++i) s[j][i] = s[0][i] + 0.5 * (s[j][i] - s[0][i]);
                    fs[j] = eval(s[j]);
                }
            }
        }
    }
    size_t b = size_t(std::min_element(fs.begin(), fs.end()) - fs.begin());
    m.u = s[b];
    m.f = fs[b];
    return m;
}

CurvatureSigmas curvatureSigmas(const std::function<double(const std::vector<double>&)>& f, const Minimum& m,
                                const std::vector<double>& h, double chi2PerDof) {
    const size_t nd = m.u.size();
    // Central differences: H_ii = (f(u + h_i) − 2 f(u) + f(u − h_i)) / h_i², and the mixed
    // H_ij = (f(++) − f(+−) − f(−+) + f(−−)) / (4 h_i h_j); exact for a quadratic up to round-off.
    std::vector<std::vector<double>> H(nd, std::vector<double>(nd, 0.0));
    auto at = [&](size_t i, double di, size_t j, double dj) {
        std::vector<double> u = m.u;
        u[i] += di;
        u[j] += dj;
        return f(u);
    };
    for (size_t i = 0; i < nd; ++i) {
        H[i][i] = (at(i, h[i], i, 0) - 2 * m.f + at(i, -h[i], i, 0)) / (h[i] * h[i]);
        for (size_t j = 0; j < i; ++j) {
            H[i][j] = H[j][i] = (at(i, h[i], j, h[j]) - at(i, h[i], j, -h[j]) - at(i, -h[i], j, h[j]) +
                                 at(i, -h[i], j, -h[j])) / (4 * h[i] * h[j]);
        }
    }
    return sigmasFromHessian(H, std::sqrt(std::max(1.0, chi2PerDof)));
}

CurvatureSigmas sigmasFromHessian(const std::vector<std::vector<double>>& H, double inflate) {
    const Eigen::Index nd = Eigen::Index(H.size());
    Eigen::MatrixXd A(nd, nd);
    for (Eigen::Index i = 0; i < nd; ++i)
        for (Eigen::Index j = 0; j < nd; ++j) A(i, j) = H[size_t(i)][size_t(j)];
    CurvatureSigmas out;
    out.sigma.assign(size_t(nd), std::numeric_limits<double>::quiet_NaN());
    // LDLᵀ with symmetric pivoting: A is positive definite iff every pivot D_k > 0 (Sylvester's law of
    // inertia); a NaN entry (a failed evaluation) fails the test too.
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(A);
    bool pd = ldlt.info() == Eigen::Success;
    for (Eigen::Index k = 0; pd && k < nd; ++k) pd = ldlt.vectorD()(k) > 0;
    out.positiveDefinite = pd && nd > 0;
    if (!out.positiveDefinite) {
        // The eigenvalues say which way it fails (a negative one: a saddle; ≈ 0: a flat direction).
        std::string ev;
        if (A.allFinite()) {
            const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(A, Eigen::EigenvaluesOnly);
            for (Eigen::Index k = 0; k < nd; ++k) {
                char b[32];
                std::snprintf(b, sizeof b, "%s%.3g", k ? ", " : "", eig.eigenvalues()(k));
                ev += b;
            }
        } else {
            ev = "not finite";
        }
        out.problem = std::string("the Hessian of chi2 at the minimum is not positive definite (") +
                      (nd == 1 ? "curvature " : "eigenvalues ") + ev +
                      " in the search coordinates): no 1-sigma from the curvature";
        return out;
    }
    // C = 2 H⁻¹ from the factorisation (for one parameter exactly 2/H, as the former hand inversion).
    const Eigen::MatrixXd inv = ldlt.solve(Eigen::MatrixXd::Identity(nd, nd));
    for (Eigen::Index i = 0; i < nd; ++i) out.sigma[size_t(i)] = std::sqrt(2.0 * inv(i, i)) * inflate;
    return out;
}

double CandidateScore::bic() const { return chi2Train + parameters * std::log(std::max(nTrain, 1.0)); }

double shareOfExcessRemoved(const CandidateScore& base, const CandidateScore& c) {
    const double excessBase = base.heldoutExcess();
    if (!(excessBase > 0)) return 0.0;
    return std::min(1.0, 1.0 - c.heldoutExcess() / excessBase);
}

namespace {

/// Test (3)/(3') of the rule: the candidate explains the held-out data exactly, or removes most of the
/// baseline's excess there; either way it must predict them better than the baseline.
struct HeldOutTest {
    bool exact = false, mostRemoved = false, better = false;
    double quantile = 0, share = 0;
    bool explains() const { return better && (exact || mostRemoved); }
};

HeldOutTest heldOutTest(const CandidateScore& base, const CandidateScore& c) {
    HeldOutTest t;
    t.quantile = chi2Quantile(std::max(1.0, c.dofTest), kConsistencyQuantile);
    t.exact = c.chi2Test <= t.quantile;
    t.share = shareOfExcessRemoved(base, c);
    t.mostRemoved = t.share >= kExcessRemovedThreshold;
    t.better = c.chi2Test < base.chi2Test;
    return t;
}

}  // namespace

Verdict decideVerdict(const CandidateScore& base, const std::vector<CandidateScore>& cands, double chi2All,
                      double dofAll) {
    Verdict v;
    const double q = chi2Quantile(dofAll, kConsistencyQuantile);
    for (size_t i = 0; i < cands.size(); ++i)
        if (v.best < 0 || cands[i].bic() < cands[size_t(v.best)].bic()) v.best = int(i);
    char buf[600];
    if (chi2All <= q) {
        std::snprintf(buf, sizeof buf,
                      "baseline chi2 = %.1f over %.0f degrees of freedom is below the 0.999 quantile %.1f: the data "
                      "agree with the baseline within the noise",
                      chi2All, dofAll, q);
        v.cause = "none";
        v.reason = buf;
        return v;
    }
    v.cause = "unexplained";
    if (v.best < 0) { v.reason = "the baseline disagrees with the data and there are no candidates"; return v; }
    const double bestBic = cands[size_t(v.best)].bic();
    // Candidates the data cannot distinguish from the best; of them, those with the fewest parameters.
    int minK = 1 << 30;
    for (const CandidateScore& c : cands)
        if (c.bic() < bestBic + kBicMargin) minK = std::min(minK, c.parameters);
    std::vector<int> simplest;
    for (size_t i = 0; i < cands.size(); ++i)
        if (cands[i].bic() < bestBic + kBicMargin && cands[i].parameters == minK) simplest.push_back(int(i));
    std::stable_sort(simplest.begin(), simplest.end(), [&](int a, int b) { return cands[size_t(a)].bic() < cands[size_t(b)].bic(); });
    const CandidateScore& first = cands[size_t(simplest[0])];
    const double dBic = base.bic() - first.bic();
    if (dBic <= kBicMargin) {
        std::snprintf(buf, sizeof buf,
                      "no candidate materially reduces the misfit: the best, '%s', improves the training BIC by only "
                      "%.1f (margin %.0f)",
                      first.cause.c_str(), dBic, kBicMargin);
        v.reason = buf;
        return v;
    }
    std::vector<int> explaining;
    for (int i : simplest)
        if (base.bic() - cands[size_t(i)].bic() > kBicMargin && heldOutTest(base, cands[size_t(i)]).explains())
            explaining.push_back(i);
    if (explaining.size() > 1) {
        std::string names;
        for (int i : explaining) names += (names.empty() ? "'" : ", '") + cands[size_t(i)].cause + "'";
        std::snprintf(buf, sizeof buf,
                      "%s (%d parameter%s each) are within dBIC < %.0f of each other and each explains the held-out "
                      "data: the data cannot tell them apart",
                      names.c_str(), minK, minK == 1 ? "" : "s", kBicMargin);
        v.cause = "ambiguous";
        v.tied = explaining;
        v.reason = buf;
        return v;
    }
    if (explaining.empty()) {
        const HeldOutTest t = heldOutTest(base, first);
        if (!t.better)
            std::snprintf(buf, sizeof buf, "the best candidate '%s' does not predict the held-out data better than the baseline",
                          first.cause.c_str());
        else
            std::snprintf(buf, sizeof buf,
                          "the best candidate '%s' (dBIC %.1f on training data) leaves held-out chi2 = %.1f over %.0f "
                          "degrees of freedom, above the 0.999 quantile %.1f, and removes only %.0f %% of the baseline's "
                          "held-out excess misfit (a name needs %.0f %%): it does not explain the residual",
                          first.cause.c_str(), dBic, first.chi2Test, first.dofTest, t.quantile, 100 * t.share,
                          100 * kExcessRemovedThreshold);
        v.reason = buf;
        return v;
    }
    const int w = explaining[0];
    const CandidateScore& c = cands[size_t(w)];
    const HeldOutTest t = heldOutTest(base, c);
    const char* tie = simplest.size() > 1 ? " (the candidates tied with it on training data fail the held-out test)" : "";
    if (t.exact)
        std::snprintf(buf, sizeof buf,
                      "'%s' lowers the training BIC by %.1f (> %.0f), no simpler or equal candidate comes within the "
                      "margin%s, and its held-out chi2 = %.1f over %.0f degrees of freedom is within the noise (0.999 "
                      "quantile %.1f)",
                      c.cause.c_str(), base.bic() - c.bic(), kBicMargin, tie, c.chi2Test, c.dofTest, t.quantile);
    else
        std::snprintf(buf, sizeof buf,
                      "'%s' lowers the training BIC by %.1f (> %.0f), no simpler or equal candidate comes within the "
                      "margin%s, and it removes %.1f %% of the baseline's held-out excess misfit (>= %.0f %%); a residual "
                      "misfit remains: held-out chi2 = %.1f over %.0f degrees of freedom (chi2/dof %.2f) is above the "
                      "0.999 quantile %.1f",
                      c.cause.c_str(), base.bic() - c.bic(), kBicMargin, tie, 100 * t.share, 100 * kExcessRemovedThreshold,
                      c.chi2Test, c.dofTest, c.chi2Test / c.dofTest, t.quantile);
    v.cause = c.cause;
    v.winner = w;
    v.residualMisfit = !t.exact;
    v.reason = buf;
    return v;
}

Gain heldOutGain(const std::vector<double>& sseB, const std::vector<double>& sseE, const std::vector<double>& n,
                 int resamples, std::uint64_t seed) {
    Gain g;
    const size_t m = n.size();
    auto stat = [&](const std::vector<double>& idx, double& rb, double& re) {
        double sb = 0, se = 0, nn = 0;
        for (double d : idx) {
            const size_t i = size_t(d);
            sb += sseB[i]; se += sseE[i]; nn += n[i];
        }
        rb = std::sqrt(sb / nn);
        re = std::sqrt(se / nn);
        return rb > 0 ? 1.0 - re / rb : 0.0;
    };
    std::vector<double> all(m);
    std::iota(all.begin(), all.end(), 0.0);
    g.reduction = stat(all, g.rmseBaseline, g.rmseExtended);
    if (m < 2) { g.ciLo = g.ciHi = g.reduction; return g; }
    const Interval ci = bootstrapCI(
        all, [&](const std::vector<double>& idx) { double a, b; return stat(idx, a, b); }, resamples, 0.95, seed);
    g.ciLo = ci.lo;
    g.ciHi = ci.hi;
    return g;
}

}  // namespace rasp
