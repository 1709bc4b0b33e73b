#pragma once
// The decision layer shared by every kind (docs/diagnose.md, "Verdict"): what diagnosis.json says
// beside the verdict of model_selection.h — the residual misfit a named cause leaves, the candidates an
// `ambiguous` verdict reports together (fitted values, physical plausibility, the measurement that
// would separate them), and the 1σ interval of a fit that ends at a bound, where the curvature gives
// no σ.
#include <functional>
#include <vector>

#include "sandbox/core/json.h"
#include "sandbox/diagnose/diagnosis_kind.h"

namespace rasp {

using Chi2Function = std::function<double(const std::vector<double>&)>;

/// For a fitted candidate whose curvature gave no σ for some fitted value (a fit at a bound, or a
/// Hessian that is not positive definite): scans χ² from the minimum along each search axis, both ways
/// inside the box, to where it has risen by Δ = max(1, χ²/dof) (the Δχ² = 1 contour with the same
/// Birge inflation as σ), and sets each reported value's interval to the envelope of its values at
/// those points and at the minimum. A value at an end of its range gets a one-sided interval; an axis
/// whose χ² never rises by Δ inside the box leaves the interval open to the box's end, and the note
/// says so. Re-evaluates the kind's parameters() at the scan points; costs ≤ 2 × 16 evaluations per axis.
void fillIntervals(const DiagnosisProblem& p, int c, const Candidate& cand, const Chi2Function& chi2, FittedCandidate& F);

/// diagnosis.json "residual_misfit" of a named cause: held-out χ²/dof, the share of the baseline's
/// held-out excess misfit it removes, the threshold and why, and whether it is within the noise.
Json residualMisfitJson(const CandidateScore& baseline, const CandidateScore& winner);

/// diagnosis.json "ambiguous": the tied candidates with their fitted values, ΔBIC to the best of them,
/// held-out share of the excess removed and plausibility, and `discriminating_measurement` from the
/// kind's separations.
Json ambiguousJson(const DiagnosisKind& kind, const DiagnosisProblem& p, const DiagnosisResults& r,
                   const CandidateScore& baseline);

/// One sentence for diagnosis.md after the verdict: the residual misfit or the ambiguity (empty otherwise).
std::string decisionSentence(const Json& diagnosis);

}  // namespace rasp
