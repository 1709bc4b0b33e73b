#pragma once
// The parts of diagnosis.json that every kind of `sandbox diagnose` writes the same way (docs/diagnose.md,
// "Outputs"): the header (kind, files, verdict, noise), the baseline block, the held-out gain and the
// split; each kind adds its own members (particle, simulator, plot data) around them. And diagnosis.md,
// written from diagnosis.json with the kind's extras.
#include <string>
#include <vector>

#include "sandbox/core/json.h"
#include "sandbox/diagnose/diagnosis_kind.h"
#include "sandbox/diagnose/measurement.h"
#include "sandbox/stats/model_selection.h"

namespace rasp {

/// kind, measurement, scene, data, verdict, verdict_reason, noise_m, noise_source, noise_estimated_m.
/// estimateName: how the noise is estimated when not stated (e.g. "second differences").
Json diagnosisHeader(const Measurement& m, const Verdict& v, double sigma, double noiseEstimate,
                     const std::string& estimateName);

/// The baseline over all data (rmse from the pooled squared residuals sse/n, χ², dof, χ²/dof, its 0.999
/// quantile) and on the split (training BIC, held-out χ²/dof).
Json baselineJson(const CandidateScore& base, double chi2All, double dofAll, double sseAll, double nResiduals);

/// The held-out gain of `model` ("baseline" if no cause won); series: "drops", "tracks", … (for the
/// bootstrap description).
Json gainJson(const Gain& gain, const std::string& model, int resamples, const std::string& series);

/// Ids of the training and held-out series and the rule that split them.
Json splitJson(const std::vector<std::string>& train, const std::vector<std::string>& heldout, const std::string& rule);

/// diagnosis.md: the verdict, the noise, the evidence table, the gain and the kind's plots.
std::string diagnosisMarkdown(const Json& diagnosis, const DiagnosisKind& kind);

}  // namespace rasp
