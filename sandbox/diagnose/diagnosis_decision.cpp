#include "sandbox/diagnose/diagnosis_decision.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rasp {

namespace {

/// Bisections after the bracket is found: the crossing to 1/64 of the last doubling step, far below
/// the σ the interval stands for.
constexpr int kBisections = 6;
/// Doublings of the first step before the scan gives up and takes the box's end.
constexpr int kMaxDoublings = 10;

struct Crossing {
    std::vector<double> u;   ///< the point where χ² = χ²_min + Δ (or the box's end)
    bool reached = false;    ///< false: χ² stayed below χ²_min + Δ up to the box's end
    bool moved = false;      ///< false: the minimum sits at this end of the box already
};

/// Along axis j in direction dir (±1): doubling steps from the curvature step until χ² ≥ target or the
/// box's end, then bisection between the last point below and the first above.
Crossing scanAxis(const Chi2Function& chi2, const Minimum& m, const SearchAxis& a, size_t j, int dir, double target) {
    Crossing out;
    out.u = m.u;
    const double end = dir > 0 ? a.hi : a.lo;
    const double room = std::abs(end - m.u[j]);
    if (!(room > 0)) return out;
    out.moved = true;
    double step = a.curvatureStep > 0 ? std::min(a.curvatureStep, room) : 1e-3 * room;
    double inside = 0;  // distance from the minimum still below target
    double outside = -1;
    for (int k = 0; k <= kMaxDoublings; ++k) {
        const double d = std::min(step, room);
        std::vector<double> u = m.u;
        u[j] += dir * d;
        if (chi2(u) >= target) { outside = d; break; }
        inside = d;
        if (d >= room) break;
        step *= 2;
    }
    if (outside < 0) {
        out.u[j] = m.u[j] + dir * inside;
        return out;
    }
    for (int k = 0; k < kBisections; ++k) {
        const double mid = 0.5 * (inside + outside);
        std::vector<double> u = m.u;
        u[j] += dir * mid;
        (chi2(u) >= target ? outside : inside) = mid;
    }
    out.u[j] = m.u[j] + dir * 0.5 * (inside + outside);
    out.reached = true;
    return out;
}

std::string fmt(const char* f, double v) {
    char b[64];
    std::snprintf(b, sizeof b, f, v);
    return b;
}

Json plausibilityJson(const Plausibility& p) {
    Json j = Json::object();
    j["plausible"] = p.status == Plausibility::Status::Plausible     ? Json(true)
                     : p.status == Plausibility::Status::Implausible ? Json(false)
                                                                      : Json(nullptr);
    j["criterion"] = p.criterion;
    if (!p.values.empty()) j["values"] = p.values;
    return j;
}

/// The measurements of the kind's separation table that separate the tied causes, pair by pair.
Json discriminatingMeasurement(const DiagnosisKind& kind, const std::vector<std::string>& causes) {
    Json out = Json::array();
    for (size_t i = 0; i < causes.size(); ++i)
        for (size_t k = i + 1; k < causes.size(); ++k) {
            Json e = Json::object();
            e["separates"] = Json::array({causes[i], causes[k]});
            std::string text;
            for (const Separation& s : kind.separations)
                if ((s.a == causes[i] && s.b == causes[k]) || (s.a == causes[k] && s.b == causes[i])) text = s.measurement;
            e["measurement"] = text.empty() ? "kind " + kind.name + " knows no measurement that separates these two causes"
                                            : text;
            out.push_back(e);
        }
    return out;
}

}  // namespace

void fillIntervals(const DiagnosisProblem& p, int c, const Candidate& cand, const Chi2Function& chi2, FittedCandidate& F) {
    F.intervals.assign(F.parameters.size(), ValueInterval{});
    bool missing = false;
    for (const ReportedValue& v : F.parameters) missing |= v.fitted && !std::isfinite(v.sigma);
    if (!missing) return;
    const double delta = std::max(1.0, F.best.f / std::max(F.dofTrain, 1.0));
    const double target = F.best.f + delta;
    std::vector<double> lo, hi;
    for (const ReportedValue& v : F.parameters) {
        lo.push_back(v.value);
        hi.push_back(v.value);
    }
    std::vector<std::string> open, atEnd;
    for (size_t j = 0; j < cand.axes.size(); ++j)
        for (int dir : {-1, 1}) {
            const Crossing x = scanAxis(chi2, F.best, cand.axes[j], j, dir, target);
            if (!x.moved) {
                atEnd.push_back("axis " + std::to_string(j) + (dir < 0 ? " lower" : " upper"));
                continue;
            }
            if (!x.reached) open.push_back("axis " + std::to_string(j) + (dir < 0 ? " lower" : " upper"));
            const std::vector<ReportedValue> at = p.parameters(c, x.u, std::vector<double>(x.u.size(), 0.0));
            for (size_t i = 0; i < at.size() && i < lo.size(); ++i) {
                lo[i] = std::min(lo[i], at[i].value);
                hi[i] = std::max(hi[i], at[i].value);
            }
        }
    std::string note = "1σ interval: where chi2 rises by " + fmt("%.3g", delta) +
                       " along each search axis from the minimum (no curvature sigma)";
    if (!atEnd.empty()) {
        note += "; the minimum is at the box's end on";
        for (const std::string& s : atEnd) note += " " + s;
    }
    if (!open.empty()) {
        note += "; chi2 stays within the interval's rise up to the box's end on";
        for (const std::string& s : open) note += " " + s;
        note += ", so that side is bounded by the search box, not by the data";
    }
    for (size_t i = 0; i < F.parameters.size(); ++i) {
        const ReportedValue& v = F.parameters[i];
        if (!v.fitted || std::isfinite(v.sigma)) continue;
        const bool pinned = lo[i] == v.value && hi[i] == v.value;
        const bool oneSided = lo[i] == v.value || hi[i] == v.value;
        F.intervals[i] = {lo[i], hi[i],
                          pinned ? "the value stays at its bound across the scanned 1σ region (the data put it at "
                                   "the bound); " + note
                                 : (oneSided ? "one-sided " : "") + note};
    }
}

Json residualMisfitJson(const CandidateScore& base, const CandidateScore& w) {
    Json j = Json::object();
    const double q = chi2Quantile(std::max(1.0, w.dofTest), kConsistencyQuantile);
    j["heldout_chi2"] = w.chi2Test;
    j["heldout_dof"] = w.dofTest;
    j["heldout_chi2_per_dof"] = w.chi2Test / w.dofTest;
    j["heldout_chi2_quantile_0999"] = q;
    j["within_noise"] = w.chi2Test <= q;
    j["baseline_heldout_chi2_per_dof"] = base.chi2Test / base.dofTest;
    j["share_of_excess_removed"] = shareOfExcessRemoved(base, w);
    j["threshold"] = kExcessRemovedThreshold;
    j["threshold_reason"] =
        "with many samples an exact chi2 test fails for every model that is only nearly right; a cause that removes "
        "at least 90 % of the baseline's held-out excess misfit (chi2 - dof) leaves at most a tenth of what it "
        "explains, and that remainder is reported here rather than hidden";
    return j;
}

Json ambiguousJson(const DiagnosisKind& kind, const DiagnosisProblem& p, const DiagnosisResults& r,
                   const CandidateScore& base) {
    Json j = Json::object();
    Json cands = Json::array();
    std::vector<std::string> causes;
    const double bestBic = r.fitted[size_t(r.verdict.tied.front())].score.bic();
    for (int c : r.verdict.tied) {
        const FittedCandidate& F = r.fitted[size_t(c)];
        Json e = Json::object();
        e["cause"] = r.candidates[size_t(c)].cause;
        causes.push_back(r.candidates[size_t(c)].cause);
        Json ps = Json::object();
        for (const ReportedValue& v : F.parameters) ps[v.name] = v.value;
        e["parameters"] = ps;
        e["delta_bic_vs_best"] = F.score.bic() - bestBic;
        e["heldout_chi2_per_dof"] = F.score.chi2Test / F.score.dofTest;
        e["share_of_excess_removed"] = shareOfExcessRemoved(base, F.score);
        e["plausibility"] = plausibilityJson(p.plausibility(c, F.parameters));
        cands.push_back(e);
    }
    j["candidates"] = cands;
    j["discriminating_measurement"] = discriminatingMeasurement(kind, causes);
    return j;
}

std::string decisionSentence(const Json& d) {
    std::string s;
    if (const Json* rm = findMember(d, "residual_misfit"); rm && !(*rm)["within_noise"].get<bool>()) {
        s += "Residual misfit: `" + d["verdict"].get<std::string>() + "` removes " +
             fmt("%.1f", 100 * (*rm)["share_of_excess_removed"].get<double>()) +
             " % of the baseline's held-out excess misfit (a name needs " +
             fmt("%.0f", 100 * (*rm)["threshold"].get<double>()) + " %) but leaves held-out χ²/dof = " +
             fmt("%.3f", (*rm)["heldout_chi2_per_dof"].get<double>()) + " (baseline " +
             fmt("%.3g", (*rm)["baseline_heldout_chi2_per_dof"].get<double>()) +
             "): a smaller effect remains that this cause does not describe.\n\n";
    }
    if (const Json* am = findMember(d, "ambiguous")) {
        s += "Ambiguous: the data cannot separate";
        bool first = true;
        for (const Json& c : (*am)["candidates"]) {
            std::string ps;
            for (const auto& [k, v] : c["parameters"].items()) ps += (ps.empty() ? "" : ", ") + k + " = " + fmt("%.4g", v.get<double>());
            const Json& pl = c["plausibility"]["plausible"];
            s += std::string(first ? " " : "; ") + "`" + c["cause"].get<std::string>() + "` (" + ps + "; " +
                 (pl.is_null() ? "plausibility not judged" : pl.get<bool>() ? "physically plausible" : "physically implausible") +
                 ": " + c["plausibility"]["criterion"].get<std::string>() + ")";
            first = false;
        }
        s += ". To separate them:";
        for (const Json& m : (*am)["discriminating_measurement"]) s += " " + m["measurement"].get<std::string>() + ".";
        s += "\n\n";
    }
    return s;
}

}  // namespace rasp
