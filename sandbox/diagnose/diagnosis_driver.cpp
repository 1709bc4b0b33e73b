#include "sandbox/diagnose/diagnosis_driver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <numeric>
#include <thread>

#include "sandbox/core/errors.h"
#include "sandbox/diagnose/diagnosis_decision.h"
#include "sandbox/diagnose/diagnosis_report.h"

namespace rasp {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The minimisers' settings (docs/diagnose.md, "Method", step 5): one parameter, a 7-point grid then golden
// section; several, a 3-point grid per axis then Nelder–Mead until the simplex spans < 0.05 in χ² or
// 40 evaluations (χ² differences below 0.05 move no verdict: the BIC margin is 10).
constexpr int kGrid1D = 7;
constexpr int kGridBox = 3;
constexpr double kBoxFtol = 0.05;
constexpr int kBoxMaxEvaluations = 40;

/// Residual and degree-of-freedom counts of the split. Every count is an integer held in a double, so
/// the sums are exact whatever their order.
struct Counts {
    double nTrain = 0;    ///< training residuals (the n of BIC = χ² + k ln n)
    double dofTrain = 0;  ///< training residuals − their nuisance parameters (a candidate also subtracts its k)
    double dofTest = 0;   ///< held-out residuals − their nuisance parameters
    double dofAll = 0;    ///< all residuals − all nuisance parameters
};

Counts countResiduals(const DiagnosisProblem& p, const Split& s) {
    Counts c;
    for (size_t i : s.train) {
        c.nTrain += p.residualCount(i);
        c.dofTrain += p.residualCount(i) - p.nuisanceCount(i);
    }
    for (size_t i : s.heldout) c.dofTest += p.residualCount(i) - p.nuisanceCount(i);
    for (size_t i = 0; i < p.seriesCount(); ++i) c.dofAll += p.residualCount(i) - p.nuisanceCount(i);
    return c;
}

/// Σ χ² of fits, summed in series order (deterministic for any thread count).
double sumChi2(const SeriesFits& fits) {
    double c = 0;
    for (const auto& f : fits) c += f->chi2;
    return c;
}

std::vector<size_t> allSeries(const DiagnosisProblem& p) {
    std::vector<size_t> v(p.seriesCount());
    std::iota(v.begin(), v.end(), size_t(0));
    return v;
}

/// Each series is fitted or judged, never both: with fewer than two there is nothing to judge by.
void requireTwoSeries(const DiagnosisKind& kind, const Measurement& m) {
    const size_t n = !m.rows.empty() ? m.rows.size() : m.angles.empty() ? m.series.size() : m.angles.size();
    if (n < 2)
        throw InputError(m.dataPath + ": diagnose needs at least 2 " + kind.seriesNoun + " (found " + std::to_string(n) +
                         "): candidates are fitted on some " + kind.seriesNoun + " and judged on the others");
}

/// The baseline scored like a candidate without parameters.
CandidateScore baselineScore(const SeriesFits& base, const Split& s, const Counts& n) {
    CandidateScore b;
    b.cause = "baseline";
    b.nTrain = n.nTrain;
    for (size_t i : s.train) b.chi2Train += base[i]->chi2;
    for (size_t i : s.heldout) b.chi2Test += base[i]->chi2;
    b.dofTest = n.dofTest;
    return b;
}

Minimum minimise(const Chi2Function& chi2, const std::vector<SearchAxis>& axes) {
    if (axes.size() == 1)
        return minimize1D([&](double u) { return chi2({u}); }, axes[0].lo, axes[0].hi, kGrid1D, axes[0].tolerance);
    std::vector<double> lo, hi;
    for (const SearchAxis& a : axes) {
        lo.push_back(a.lo);
        hi.push_back(a.hi);
    }
    return minimizeBox(chi2, lo, hi, kGridBox, kBoxFtol, kBoxMaxEvaluations);
}

/// Fits candidate c on the training series, its σ from the curvature there, and its held-out fits.
FittedCandidate fitCandidate(DiagnosisProblem& p, int c, const Candidate& cand, const Split& s, const Counts& n) {
    const auto t0 = Clock::now();
    const Chi2Function chi2 = [&](const std::vector<double>& u) { return sumChi2(p.fit({c, u}, s.train)); };
    const auto inBox = [&](std::vector<double> u) {
        for (size_t j = 0; j < u.size(); ++j) u[j] = std::clamp(u[j], cand.axes[j].lo, cand.axes[j].hi);
        return chi2(u);
    };
    FittedCandidate F;
    const double k = double(cand.axes.size());
    F.best = minimise(chi2, cand.axes);
    F.dofTrain = n.dofTrain - k;
    std::vector<double> steps;
    for (const SearchAxis& a : cand.axes) steps.push_back(a.curvatureStep);
    F.sigmaU = curvatureSigmas(cand.curvatureInsideBox ? Chi2Function(inBox) : chi2, F.best, steps,
                               F.best.f / std::max(F.dofTrain, 1.0));
    F.parameters = p.parameters(c, F.best.u, F.sigmaU.sigma);
    // At a bound the quadratic model of χ² is cut off (flat or one-sided): that is why σ may not exist.
    for (size_t j = 0; j < cand.axes.size(); ++j)
        F.atBound |= F.best.u[j] - steps[j] < cand.axes[j].lo || F.best.u[j] + steps[j] > cand.axes[j].hi;
    for (const ReportedValue& v : F.parameters) F.atBound |= v.atBound;
    fillIntervals(p, c, cand, chi2, F);
    F.heldout = p.fit({c, F.best.u}, s.heldout);
    F.score.cause = cand.cause;
    F.score.parameters = int(cand.axes.size());
    F.score.chi2Train = F.best.f;
    F.score.nTrain = n.nTrain;
    F.score.chi2Test = sumChi2(F.heldout);
    F.score.dofTest = n.dofTest - k;
    F.wallTime = secondsSince(t0);
    return F;
}

/// A 1σ that the curvature gives, else at a bound (the usual reason it gives none) or undefined (a
/// Hessian that is not positive definite in the interior: a direction the data do not determine).
Json sigmaJson(double sigma, bool atBound) {
    if (std::isfinite(sigma)) return sigma;
    return atBound ? Json("at_bound") : Json(nullptr);
}

std::string parameterText(const FittedCandidate& F) {
    std::string s;
    for (size_t i = 0; i < F.parameters.size(); ++i) {
        const ReportedValue& v = F.parameters[i];
        const ValueInterval& iv = F.intervals[i];
        if (!v.fitted) continue;
        char b[160];
        if (std::isfinite(v.sigma))
            std::snprintf(b, sizeof b, "%s%s = %.6g ± %.2g", s.empty() ? "" : ", ", v.name.c_str(), v.value, v.sigma);
        else if (std::isfinite(iv.lo))
            std::snprintf(b, sizeof b, "%s%s = %.6g (%s1σ interval [%.4g, %.4g])", s.empty() ? "" : ", ", v.name.c_str(),
                          v.value, F.atBound ? "at bound, " : "", iv.lo, iv.hi);
        else
            std::snprintf(b, sizeof b, "%s%s = %.6g (%s)", s.empty() ? "" : ", ", v.name.c_str(), v.value,
                          F.atBound ? "at bound" : "no sigma");
        s += b;
    }
    return s;
}

/// Why a candidate has no σ, for diagnosis.json and the progress lines; empty if it has.
std::string uncertaintyNote(const FittedCandidate& F) {
    if (F.sigmaU.positiveDefinite) return "";
    return F.sigmaU.problem + (F.atBound ? "; the fit is at a bound of its search box or of a parameter's range" : "");
}

void printProgress(const DiagnosisResults& r, const CandidateScore& base) {
    for (size_t c = 0; c < r.fitted.size(); ++c) {
        const FittedCandidate& F = r.fitted[c];
        std::fprintf(stderr, "  %-32s %s  chi2/dof %.3f  dBIC %.1f  held-out chi2/dof %.3f  (%d evaluations)\n",
                     r.candidates[c].cause.c_str(), parameterText(F).c_str(), F.best.f / std::max(F.dofTrain, 1.0),
                     base.bic() - F.score.bic(), F.score.chi2Test / F.score.dofTest, F.best.evaluations);
        if (const std::string note = uncertaintyNote(F); !note.empty())
            std::fprintf(stderr, "  %-32s %s\n", "", note.c_str());
    }
}

Json candidateJson(const Candidate& c, const FittedCandidate& F, const CandidateScore& base) {
    Json j = Json::object();
    j["cause"] = c.cause;
    Json p = Json::object(), ps = Json::object();
    for (const ReportedValue& v : F.parameters) {
        p[v.name] = v.value;
        if (v.fitted) ps[v.name] = sigmaJson(v.sigma, F.atBound);
    }
    j["parameters"] = p;
    j["uncertainty_1sigma"] = ps;
    Json iv = Json::object(), ivNote = Json::object();
    for (size_t i = 0; i < F.parameters.size(); ++i)
        if (F.parameters[i].fitted && std::isfinite(F.intervals[i].lo)) {
            iv[F.parameters[i].name] = Json::array({F.intervals[i].lo, F.intervals[i].hi});
            ivNote[F.parameters[i].name] = F.intervals[i].note;
        }
    if (!iv.empty()) {
        j["interval_1sigma"] = iv;
        j["interval_note"] = ivNote;
    }
    if (const std::string note = uncertaintyNote(F); !note.empty()) j["uncertainty_note"] = note;
    double sse = 0, n = 0;
    for (const auto& f : F.heldout) {
        sse += f->sse;
        n += f->n;
    }
    j["train_chi2"] = F.best.f;
    j["train_chi2_per_dof"] = F.best.f / std::max(F.dofTrain, 1.0);
    j["bic"] = F.score.bic();
    j["delta_bic_vs_baseline"] = base.bic() - F.score.bic();
    j["heldout_rmse"] = std::sqrt(sse / n);
    j["heldout_chi2_per_dof"] = F.score.chi2Test / F.score.dofTest;
    j["share_of_excess_removed"] = shareOfExcessRemoved(base, F.score);
    j["simulator_evaluations"] = F.best.evaluations;
    j["fit_wall_time_s"] = F.wallTime;
    return j;
}

/// The held-out gain of the extended model (for `none` the baseline against itself).
Gain gainOf(const DiagnosisResults& r, const DiagnoseSettings& s) {
    std::vector<double> sseB, sseE, nn;
    for (size_t k = 0; k < r.split.heldout.size(); ++k) {
        const SeriesFit& b = *r.baseline[r.split.heldout[k]];
        sseB.push_back(b.sse);
        sseE.push_back(r.extended >= 0 ? r.fitted[size_t(r.extended)].heldout[k]->sse : b.sse);
        nn.push_back(b.n);
    }
    return heldOutGain(sseB, sseE, nn, s.resamples, s.seed);
}

void merge(Json& into, const Json& members) {
    for (const auto& [k, v] : members.items()) into[k] = v;
}

/// diagnosis.json: the kind's members around the shared ones (order: KindReport).
Json assemble(const DiagnosisKind& kind, DiagnosisProblem& p, const DiagnosisResults& r, const CandidateScore& base,
              const Counts& n, const DiagnoseSettings& s) {
    const KindReport k = p.report(r);
    Json out = k.head;
    double sseAll = 0, nAll = 0;
    for (const auto& f : r.baseline) {
        sseAll += f->sse;
        nAll += f->n;
    }
    Json b = baselineJson(base, sumChi2(r.baseline), n.dofAll, sseAll, nAll);
    merge(b, k.baseline);
    out["baseline"] = b;
    Json cands = Json::array();
    for (size_t c = 0; c < r.fitted.size(); ++c) cands.push_back(candidateJson(r.candidates[c], r.fitted[c], base));
    out["candidates"] = cands;
    if (r.verdict.winner >= 0) out["residual_misfit"] = residualMisfitJson(base, r.fitted[size_t(r.verdict.winner)].score);
    if (!r.verdict.tied.empty()) out["ambiguous"] = ambiguousJson(kind, p, r, base);
    merge(out, k.afterCandidates);
    const std::string model = r.extended >= 0 ? r.candidates[size_t(r.extended)].cause : std::string("baseline");
    out["gain"] = gainJson(gainOf(r, s), model, s.resamples, kind.seriesNoun);
    std::vector<std::string> trainIds, testIds;
    for (size_t i : r.split.train) trainIds.push_back(p.seriesId(i));
    for (size_t i : r.split.heldout) testIds.push_back(p.seriesId(i));
    out["split"] = splitJson(trainIds, testIds, r.split.rule);
    merge(out, k.afterSplit);
    out["plot_data"] = k.plotData;
    return out;
}

}  // namespace

Json diagnose(const DiagnosisKind& kind, const Measurement& m, const DiagnoseSettings& s) {
    const auto wall0 = Clock::now();
    requireTwoSeries(kind, m);
    const std::unique_ptr<DiagnosisProblem> p = kind.open(m);
    DiagnosisResults r;
    r.split = p->split();
    const Counts n = countResiduals(*p, r.split);
    const std::vector<size_t> all = allSeries(*p);
    r.baseline = p->fit({}, all);
    const CandidateScore base = baselineScore(r.baseline, r.split, n);
    r.candidates = p->candidates(r.split);
    r.fitted.resize(r.candidates.size());
    // Candidates in parallel only where the kind allows it (each fit is sequential and deterministic).
    parallelFor(int(r.candidates.size()), p->candidateThreads(), [&](int c, int) {
        r.fitted[size_t(c)] = fitCandidate(*p, c, r.candidates[size_t(c)], r.split, n);
    });
    if (!s.quiet) printProgress(r, base);
    std::vector<CandidateScore> scores;
    for (const FittedCandidate& F : r.fitted) scores.push_back(F.score);
    r.verdict = decideVerdict(base, scores, sumChi2(r.baseline), n.dofAll);
    // The extended model: the winner; for `ambiguous` the lowest-BIC of the tied candidates, for
    // `unexplained` the lowest-BIC candidate (for information); `none` has none.
    r.extended = r.verdict.winner >= 0       ? r.verdict.winner
                 : !r.verdict.tied.empty()   ? r.verdict.tied.front()
                 : r.verdict.cause == "unexplained" ? r.verdict.best
                                                    : -1;
    r.extendedAll = r.extended >= 0 ? p->fit({r.extended, r.fitted[size_t(r.extended)].best.u}, all) : r.baseline;
    Json out = assemble(kind, *p, r, base, n, s);
    out["wall_time_s"] = secondsSince(wall0);
    out["threads"] = p->threads();
    return out;
}

Split splitByRank(const std::vector<double>& key, const std::string& rule) {
    std::vector<size_t> order(key.size());
    std::iota(order.begin(), order.end(), size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return key[a] < key[b]; });
    Split s;
    for (size_t r = 0; r < order.size(); ++r) (r % 2 == 0 ? s.train : s.heldout).push_back(order[r]);
    std::sort(s.train.begin(), s.train.end());
    std::sort(s.heldout.begin(), s.heldout.end());
    s.rule = rule;
    return s;
}

void parallelFor(int n, int threads, const std::function<void(int, int)>& fn) {
    threads = std::max(1, std::min(threads, n));
    if (threads == 1) {
        for (int i = 0; i < n; ++i) fn(i, 0);
        return;
    }
    // An exception must not leave a std::thread (that would terminate the program): the first one of
    // each slot is kept and the lowest slot's is rethrown after the join.
    std::vector<std::exception_ptr> failed(static_cast<size_t>(threads));
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
        pool.emplace_back([&, t] {
            try {
                for (int i = t; i < n; i += threads) fn(i, t);
            } catch (...) {
                failed[size_t(t)] = std::current_exception();
            }
        });
    for (auto& th : pool) th.join();
    for (const auto& e : failed)
        if (e) std::rethrow_exception(e);
}

Json numberArray(const std::vector<double>& v) {
    Json a = Json::array();
    for (double x : v) a.push_back(x);
    return a;
}

}  // namespace rasp
