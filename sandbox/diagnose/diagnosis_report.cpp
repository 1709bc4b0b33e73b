#include "sandbox/diagnose/diagnosis_report.h"

#include "sandbox/diagnose/diagnosis_decision.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace rasp {

namespace {

std::string fmt(double v, const char* f = "%.4g") {
    char b[64];
    std::snprintf(b, sizeof b, f, v);
    return b;
}

}  // namespace

std::string diagnosisMarkdown(const Json& d, const DiagnosisKind& kind) {
    std::ostringstream o;
    const Json& b = d["baseline"];
    const Json& g = d["gain"];
    o << "# Diagnosis: " << d["kind"].get<std::string>() << "\n\n";
    o << "Measurement `" << d["measurement"].get<std::string>() << "`, baseline scene `" << d["scene"].get<std::string>()
      << "`, data `" << d["data"].get<std::string>() << "`.\n\n";
    o << "**Verdict: `" << d["verdict"].get<std::string>() << "`** — " << d["verdict_reason"].get<std::string>() << ".\n\n";
    o << decisionSentence(d);
    // Residual unit: µm for tracked positions; degrees for incline angle data (kind incline).
    const std::string residualUnit = d.contains("residual_unit") ? d["residual_unit"].get<std::string>() : "m";
    const bool deg = residualUnit == "deg";
    // oblique_impact: columns of different units, residuals counted in units of each column's σ.
    const bool sig = residualUnit == "sigma";
    const double scale = deg || sig ? 1.0 : 1e6;
    const char* unit = deg ? "°" : sig ? "σ" : "µm";
    if (sig) {
        o << "Noise per column (stated):";
        for (const auto& [k, v] : d["noise"].items()) o << " " << k << " σ = " << fmt(v.get<double>(), "%.3g") << ";";
        o << " residuals and rmse are in units of each column's σ.\n\n";
    } else if (deg)
        o << "Angle noise σ = " << fmt(d["noise_deg"].get<double>(), "%.3f") << "° (" << d["noise_source"].get<std::string>()
          << "; the pooled spread of repeated trials is " << fmt(d["noise_estimated_deg"].get<double>(), "%.3f") << "°).\n\n";
    else
        o << "Tracker noise σ = " << fmt(d["noise_m"].get<double>() * 1e6, "%.2f") << " µm (" << d["noise_source"].get<std::string>()
          << "; the estimate from " << kind.noiseEstimate << " is "
          << fmt(d["noise_estimated_m"].get<double>() * 1e6, "%.2f") << " µm).\n\n";
    o << "Baseline: rmse " << fmt(b["rmse"].get<double>() * scale, "%.3g") << " " << unit << ", χ²/dof = "
      << fmt(b["chi2_per_dof"].get<double>(), "%.3f") << " over " << fmt(b["dof"].get<double>(), "%.0f")
      << " degrees of freedom (consistent with the noise if χ² ≤ " << fmt(b["chi2_quantile_0999"].get<double>(), "%.1f")
      << ", the 0.999 quantile).\n\n";
    if (kind.markdownNotes) o << kind.markdownNotes(d);
    const std::string& series = kind.seriesNoun;
    o << "Fitted on " << series << " " << d["split"]["train"].dump() << ", judged on held-out " << series << " "
      << d["split"]["heldout"].dump() << ".\n\n";
    o << "| cause | parameters (± 1σ) | training χ²/dof | ΔBIC vs baseline | held-out rmse [" << unit
      << "] | held-out χ²/dof |\n";
    o << "|---|---|---|---|---|---|\n";
    o << "| baseline | – | – | 0 | – | " << fmt(b["heldout_chi2_per_dof"].get<double>(), "%.3f") << " |\n";
    for (const Json& c : d["candidates"]) {
        std::string ps;
        for (const auto& [k, v] : c["parameters"].items()) {
            if (!ps.empty()) ps += ", ";
            ps += k + " = " + fmt(v.get<double>());
            const Json* iv = findMember(c, "interval_1sigma");
            const Json* range = iv ? findMember(*iv, k) : nullptr;
            if (const Json* s = findMember(c["uncertainty_1sigma"], k))
                ps += s->is_number() ? " ± " + fmt(s->get<double>(), "%.2g")
                      : range        ? std::string(s->is_string() ? " (at bound;" : " (no σ;") + " 1σ interval [" +
                                    fmt((*range)[0].get<double>()) + ", " + fmt((*range)[1].get<double>()) + "])"
                      : s->is_string() ? " (at bound)"
                                       : " (no σ)";
        }
        o << "| " << c["cause"].get<std::string>() << " | " << ps << " | " << fmt(c["train_chi2_per_dof"].get<double>(), "%.3f")
          << " | " << fmt(c["delta_bic_vs_baseline"].get<double>(), "%.1f") << " | "
          << fmt(c["heldout_rmse"].get<double>() * scale, "%.3g") << " | " << fmt(c["heldout_chi2_per_dof"].get<double>(), "%.3f")
          << " |\n";
    }
    for (const Json& c : d["candidates"])
        if (const Json* note = findMember(c, "uncertainty_note"))
            o << "\n`" << c["cause"].get<std::string>() << "`: " << note->get<std::string>() << ".\n";
    o << "\nHeld-out gain of `" << g["model"].get<std::string>() << "`: rmse " << fmt(g["heldout_rmse_baseline"].get<double>() * scale, "%.3g")
      << " " << unit << " → " << fmt(g["heldout_rmse_extended"].get<double>() * scale, "%.3g") << " " << unit << ", reduction "
      << fmt(100 * g["reduction"].get<double>(), "%.1f") << " % (95 % CI " << fmt(100 * g["ci95"][0].get<double>(), "%.1f")
      << " … " << fmt(100 * g["ci95"][1].get<double>(), "%.1f") << " %, " << g["bootstrap"].get<std::string>() << ").\n\n";
    o << "Rules and equations: docs/diagnose.md. Wall time " << fmt(d["wall_time_s"].get<double>(), "%.1f") << " s on "
      << d["threads"].get<int64_t>() << " threads.\n\n";
    for (size_t k = 0; k < kind.plots.size(); ++k)
        o << (k ? "\n" : "") << "![" << kind.plots[k].first << "](" << kind.plots[k].second << ")\n";
    return o.str();
}

Json diagnosisHeader(const Measurement& m, const Verdict& v, double sigma, double noiseEstimate,
                     const std::string& estimateName) {
    Json out = Json::object();
    out["kind"] = m.kind;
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
