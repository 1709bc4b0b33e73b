#pragma once
// Model selection for `sandbox diagnose` (docs/diagnose.md): fitting, information criteria, the noise
// consistency test and the verdict rule, independent of the kind of experiment.
//
// The rule, and why:
//  * Gaussian tracker noise σ makes −2 ln L = χ² + const, so BIC = χ²_min + k ln n (Schwarz 1978,
//    Ann. Stat. 6, 461). Nuisance parameters (release height per drop, …) are the same for every
//    candidate and cancel in ΔBIC.
//  * `none`: the baseline's χ² over all data is below the 0.999 quantile of χ²(dof) — the data agree
//    with the baseline within the stated noise (a false alarm rate of 1e-3 per diagnosis).
//  * A cause wins when (1) its training BIC is lower than the baseline's by more than kBicMargin = 10
//    ("very strong" evidence on the Kass & Raftery 1995 scale, J. Am. Stat. Assoc. 90, 773), (2) no
//    other candidate with as few or fewer parameters comes within kBicMargin of it (otherwise the data
//    cannot tell them apart: a candidate with more parameters that is within the margin loses to the
//    simpler one, Occam), and (3) its χ² on the held-out series is consistent with the noise (0.999
//    quantile) and lower than the baseline's there, or (3') it removes at least
//    kExcessRemovedThreshold = 0.9 of the baseline's held-out excess misfit (χ² − dof): then it is
//    named with a `residual_misfit`. Why (3'): with many samples an exact χ² test fails for every
//    model that is only nearly right (a 1 % model error over 90 000 samples is many σ), yet the
//    cause that accounts for 90 % of the discrepancy is what the user must act on first; what
//    remains is reported beside the name, not hidden. 0.9 leaves the unexplained part at most a
//    tenth of what the name explains, an order of magnitude, so a second effect of comparable size
//    (which would leave ≥ 25–50 % of the excess) is never named as the whole story.
//  * `ambiguous`: two or more candidates with the fewest parameters within kBicMargin of the best
//    both explain the held-out data by (3) or (3'): the data cannot separate them. They are reported
//    together (the driver adds their plausibility and the measurement that would separate them).
//  * `unexplained`: the residual is above the noise and no candidate materially reduces it (no BIC
//    gain above the margin, or no candidate passes (3)/(3')) — never a forced name.
//  * The 0.999 quantile of χ²(ν) is exact: the inverse of the regularised lower incomplete gamma
//    function P(ν/2, x/2) = p (Abramowitz & Stegun 26.4.19), from Boost.Math.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace rasp {

constexpr double kBicMargin = 10.0;
constexpr double kConsistencyQuantile = 0.999;
/// Share of the baseline's held-out excess misfit a candidate must remove to be named despite a
/// residual misfit (the rule above says why 0.9).
constexpr double kExcessRemovedThreshold = 0.9;

/// The p-quantile of χ²(dof): x with P(dof/2, x/2) = p (Boost.Math, to double precision); any p in
/// (0, 1), else InputError. A dof below 1 is taken as 1 (a diagnosis with fewer data than nuisance
/// parameters still gets a finite threshold, as before).
double chi2Quantile(double dof, double p);

/// Result of a bounded minimisation.
struct Minimum {
    std::vector<double> u;   ///< argument (in the search coordinates)
    double f = 0;            ///< value there
    int evaluations = 0;
};

/// 1-D: a grid of `grid` points on [lo, hi], then golden-section search in the bracket around the best
/// grid point down to |bracket| < tol. Deterministic.
Minimum minimize1D(const std::function<double(double)>& f, double lo, double hi, int grid, double tol);

/// N-D: a grid of `grid` points per axis on the box, then Nelder–Mead (Nelder & Mead 1965) from the best
/// grid point with an initial simplex of a grid spacing, clamped to the box, until the simplex values
/// differ by less than ftol or maxEval evaluations.
Minimum minimizeBox(const std::function<double(const std::vector<double>&)>& f, const std::vector<double>& lo,
                    const std::vector<double>& hi, int grid, double ftol, int maxEval);

/// 1σ uncertainties of the arguments of a χ² minimum, and whether they exist.
struct CurvatureSigmas {
    std::vector<double> sigma;      ///< 1σ per argument (units of the argument); NaN if not positiveDefinite
    bool positiveDefinite = false;  ///< the Hessian of χ² at the minimum is positive definite
    std::string problem;            ///< empty, or why there is no σ (the Hessian's eigenvalues)
};

/// 1σ from the curvature of χ² at the minimum, any number of arguments: near the minimum
/// χ²(u) ≈ χ²_min + ½ δᵀ H δ, so the Δχ² = 1 contour gives the covariance C = 2 H⁻¹ (the Fisher
/// information of −2 ln L = χ² is H/2) and σ_i = sqrt(2 (H⁻¹)_ii), correlations included. H by central
/// differences with step h_i per axis (f at m.u ± h_i e_i ± h_j e_j; m.f must be f(m.u)). Each σ is
/// inflated by sqrt(χ²/dof) when that exceeds 1 (Birge ratio: the residual is larger than the noise
/// explains). A Hessian that is not positive definite (a flat or saddle direction: a parameter at a
/// bound, or one the data do not determine) has no σ: every sigma is NaN and `problem` says so.
CurvatureSigmas curvatureSigmas(const std::function<double(const std::vector<double>&)>& f, const Minimum& m,
                                const std::vector<double>& h, double chi2PerDof);

/// σ_i = sqrt(2 (H⁻¹)_ii) · inflate for a symmetric Hessian H of χ² (the step after the differences in
/// curvatureSigmas): Cholesky-type LDLᵀ with pivoting, positive definite if every pivot is positive.
CurvatureSigmas sigmasFromHessian(const std::vector<std::vector<double>>& H, double inflate);

/// One candidate cause after fitting and judging on held-out data.
struct CandidateScore {
    std::string cause;
    int parameters = 0;          ///< fitted model parameters (nuisances excluded)
    double chi2Train = 0;        ///< χ² on the training series at the fit
    double nTrain = 0;           ///< data points in the training series
    double chi2Test = 0;         ///< χ² on the held-out series
    double dofTest = 0;          ///< held-out data points minus held-out nuisance parameters
    double bic() const;          ///< χ²_train + k ln n_train
    /// Held-out misfit beyond what the noise explains, χ²_test − dof_test (≈ 0 for a right model).
    double heldoutExcess() const { return chi2Test - dofTest; }
};

/// The share of the baseline's held-out excess misfit that candidate c removes, 1 − excess_c/excess_b,
/// at most 1 (a candidate below its dof removes it all); 0 when the baseline has no held-out excess
/// (then only the exact χ² test can name a cause).
double shareOfExcessRemoved(const CandidateScore& baseline, const CandidateScore& c);

struct Verdict {
    std::string cause;           ///< "none", a candidate cause, "ambiguous" or "unexplained"
    int winner = -1;             ///< index into the candidates, −1 for none/ambiguous/unexplained
    int best = -1;               ///< lowest-BIC candidate (reported for unexplained)
    std::vector<int> tied;       ///< ambiguous: the candidates reported together, lowest BIC first
    bool residualMisfit = false; ///< the winner passed (3') but not the exact held-out χ² test (3)
    std::string reason;          ///< one sentence: which test decided
};

/// The rule above. `baseline` is the baseline scored like a candidate (parameters = 0);
/// chi2All/dofAll: the baseline over all data.
Verdict decideVerdict(const CandidateScore& baseline, const std::vector<CandidateScore>& candidates, double chi2All,
                      double dofAll);

/// Held-out gain: rmse of the baseline and of the extended model over the held-out series (pooled
/// squared residuals), the relative reduction 1 − rmse_ext/rmse_base, and its percentile-bootstrap 95 %
/// interval over series (whole drops/tracks are resampled, since samples within one are correlated).
struct Gain {
    double rmseBaseline = 0, rmseExtended = 0, reduction = 0;
    double ciLo = 0, ciHi = 0;
};
/// sse*/n: per held-out series, sum of squared residuals and number of residuals.
Gain heldOutGain(const std::vector<double>& sseBaseline, const std::vector<double>& sseExtended,
                 const std::vector<double>& n, int resamples, std::uint64_t seed);

}  // namespace rasp
