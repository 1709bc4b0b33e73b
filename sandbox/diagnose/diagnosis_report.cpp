#include "sandbox/diagnose/diagnosis_report.h"

#include <cmath>

namespace rasp {

Json diagnosisHeader(const Measurement& m, const Verdict& v, double sigma, double noiseEstimate,
                     const std::string& estimateName) {
    Json out = Json::object();
    out["kind"] = measurementKindName(m.kind);
    out["measurement"] = m.file;
    out["scene"] = m.scenePath;
    out["data"] = m.dataPath;
    out["verdict"] = v.cause;
    out["verdict_reason"] = v.reason;
    out["noise_m"] = sigma;
    out["noise_source"] = m.noise ? std::string("stated (noise_m)") : "estimated from " + estimateName;
    out["noise_estimated_m"] = noiseEstimate;
    return out;
}

Json baselineJson(const CandidateScore& base, double chi2All, double dofAll, double sseAll, double nResiduals) {
    Json b = Json::object();
    b["rmse"] = std::sqrt(sseAll / nResiduals);
    b["chi2"] = chi2All;
    b["dof"] = dofAll;
    b["chi2_per_dof"] = chi2All / dofAll;
    b["chi2_quantile_0999"] = chi2Quantile(dofAll, kConsistencyQuantile);
    b["train_bic"] = base.bic();
    b["heldout_chi2_per_dof"] = base.chi2Test / base.dofTest;
    return b;
}

Json gainJson(const Gain& gain, const std::string& model, int resamples, const std::string& series) {
    Json g = Json::object();
    g["model"] = model;
    g["heldout_rmse_baseline"] = gain.rmseBaseline;
    g["heldout_rmse_extended"] = gain.rmseExtended;
    g["reduction"] = gain.reduction;
    g["ci95"] = Json::array({gain.ciLo, gain.ciHi});
    g["bootstrap"] = "percentile, " + std::to_string(resamples) + " resamples of the held-out " + series;
    return g;
}

Json splitJson(const std::vector<std::string>& train, const std::vector<std::string>& heldout, const std::string& rule) {
    Json split = Json::object();
    Json tr = Json::array(), te = Json::array();
    for (const std::string& id : train) tr.push_back(id);
    for (const std::string& id : heldout) te.push_back(id);
    split["train"] = tr;
    split["heldout"] = te;
    split["rule"] = rule;
    return split;
}

}  // namespace rasp
