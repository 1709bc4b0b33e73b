#pragma once
// Sensitivity estimators, free of any DEM: designs in the unit hypercube [0, 1]^k and the indices computed
// from the model outputs at the design points. The sweep (sandbox/sweep/sweep_command.cpp) maps unit
// coordinates to parameter values and runs one DEM case per design point.
//
// Three methods:
//  - One-at-a-time (OAT), as the study did (Riccobono et al., section 5.1, Table 2): every parameter is
//    moved from the base point to each of its levels with the others at base. The index of parameter i on
//    metric m is the relative range of m over the base and i's levels,
//        R_im = (max_l f_l − min_l f_l) / |f_base|,
//    and the Table-2-style matrix divides every R_im by the largest R of the whole matrix, so the most
//    influential (parameter, metric) pair is 1.00 and all others are comparable across metrics. (The
//    study does not state its normalisation; docs/sensitivity.md discusses this choice.) OAT ignores
//    interactions and depends on the base point.
//  - Morris elementary effects (Morris 1991, Technometrics 33(2)) with the trajectory design of
//    Campolongo, Cariboni & Saltelli (2007, Environ. Model. Softw. 22): r trajectories of k+1 points on a
//    p-level grid, each step moving one factor by Δ = p / (2 (p − 1)); the elementary effect
//    EE_i = (f(x + Δ e_i) − f(x)) / Δ (signed Δ). μ = mean EE, μ* = mean |EE| (Campolongo 2007: robust
//    to effects of opposite sign), σ = standard deviation of EE (n − 1): large σ marks non-linearity or
//    interactions. Trajectories are picked from `candidates` random ones to maximise their spread
//    (Campolongo 2007, eq. 3), by the greedy removal of Ruano et al. (2012, Environ. Model. Softw. 37)
//    instead of the exhaustive search, which is combinatorial.
//  - Variance-based Sobol indices (Sobol' 1993) from the Saltelli (2010, Comput. Phys. Commun. 181)
//    design: matrices A, B (N × k) and AB_i (A with column i from B), N (k + 2) runs; first order by
//    Saltelli 2010 table 2 (b), total by Jansen (1999, Comput. Phys. Commun. 117), i.e. Saltelli 2010
//    table 2 (f). Points are pseudo-random (xoshiro256**), not a quasi-random sequence: simpler, and the
//    estimators are unbiased either way, only slower to converge.
// A NaN output (a failed case) is skipped by every estimator: the index uses the remaining effects, and the
// count of effects used is returned so that a report can say so.
#include <cstdint>
#include <vector>

namespace rasp::sensitivity {

// ----- one-at-a-time -----------------------------------------------------------------------------------

/// (max − min) / |base| over the base value and the values at the levels; NaN if the base or every level
/// is NaN, or the base is 0. NaN levels are skipped.
double oatRelativeRange(double base, const std::vector<double>& atLevels);

/// Every finite entry divided by the largest finite |entry| of the matrix (NaN stays NaN). A matrix of
/// zeros stays zero.
std::vector<std::vector<double>> normaliseByMax(const std::vector<std::vector<double>>& m);

// ----- Morris ------------------------------------------------------------------------------------------

struct MorrisDesign {
    int factors = 0;       ///< k
    int levels = 0;        ///< p (even)
    int trajectories = 0;  ///< r
    double delta = 0;      ///< Δ = p / (2 (p − 1)) in unit coordinates
    /// r (k + 1) points, trajectory by trajectory, each of k unit coordinates on the grid {l / (p − 1)}.
    std::vector<std::vector<double>> points;
    /// For point j > 0 of a trajectory: the factor that changed from point j − 1 (−1 for a first point).
    std::vector<int> changed;
};

/// r trajectories selected from `candidates` ≥ r random ones (seeded, deterministic). p ≥ 2 and even.
MorrisDesign morrisDesign(int factors, int levels, int trajectories, int candidates, std::uint64_t seed);

/// Spread of a set of trajectories (Campolongo 2007 eq. 3): sqrt(Σ_{m<l} d_ml²), with d_ml the sum of the
/// Euclidean distances between every point of trajectory m and every point of trajectory l.
double morrisSpread(const MorrisDesign& d, const std::vector<int>& which);

struct MorrisIndices {
    std::vector<double> mu, muStar, sigma;  ///< per factor, in output units per unit coordinate
    std::vector<int> effects;              ///< elementary effects used per factor (NaN outputs skipped)
};

/// Indices from outputs y (one per design point). σ is NaN with fewer than two effects.
MorrisIndices morrisIndices(const MorrisDesign& d, const std::vector<double>& y);

// ----- Sobol -------------------------------------------------------------------------------------------

struct SobolDesign {
    int factors = 0;  ///< k
    int samples = 0;  ///< N
    /// N (k + 2) points: rows of A (N), then B (N), then AB_0 (N), ..., AB_{k−1} (N).
    std::vector<std::vector<double>> points;
};

SobolDesign sobolDesign(int factors, int samples, std::uint64_t seed);

struct SobolIndices {
    std::vector<double> first, total;  ///< S_i and S_Ti per factor
    double variance = 0;               ///< V[Y] over A and B
    int samplesUsed = 0;               ///< rows j with every needed output finite
};

/// Indices from outputs y (one per design point, in SobolDesign order). Rows j with a NaN in f(A)_j,
/// f(B)_j or any f(AB_i)_j are skipped for all factors (so all indices share one sample).
SobolIndices sobolIndices(const SobolDesign& d, const std::vector<double>& y);

}  // namespace rasp::sensitivity
