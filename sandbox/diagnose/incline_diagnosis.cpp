#include "sandbox/diagnose/incline_diagnosis.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <thread>

#include "sandbox/diagnose/diagnosis_report.h"
#include "sandbox/core/errors.h"
#include "sandbox/diagnose/incline_simulator.h"
#include "sandbox/stats/model_selection.h"
#include "sandbox/scene/scene.h"
#include "sandbox/stats/statistics.h"

namespace rasp {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// fn(i) for i in [0, n) on `threads` std::threads, item i on thread i % threads (results do not depend
/// on scheduling). std::thread, not OpenMP: see drop_diagnosis.cpp.
void parallelFor(int n, int threads, const std::function<void(int)>& fn) {
    threads = std::max(1, std::min(threads, n));
    if (threads == 1) {
        for (int i = 0; i < n; ++i) fn(i);
        return;
    }
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
        pool.emplace_back([&, t] {
            for (int i = t; i < n; i += threads) fn(i);
        });
    for (auto& th : pool) th.join();
}

Json numberArray(const std::vector<double>& v) {
    Json a = Json::array();
    for (double x : v) a.push_back(x);
    return a;
}

/// A candidate: search box and curvature step in its parameter u, and the model for u.
struct CandidateDef {
    std::string cause;
    std::string name;        ///< reported parameter name
    double lo, hi, step;
    std::function<InclineModel(double)> model;
};

/// Per-trial residual summary of one model.
struct TrialFit {
    double chi2 = 0, sse = 0, n = 0;
    double shift = 0;             ///< slide data: fitted time offset [s]
    std::vector<double> model;    ///< model value at each sample (angle [deg] or s [m])
};

/// A slide curve s(t) on a uniform grid, linear in between, constant outside.
struct Curve {
    std::vector<double> t, s;
    double at(double tq) const {
        if (t.empty()) return 0;
        if (tq <= t.front()) return s.front();
        if (tq >= t.back()) return s.back();
        const double u = (tq - t.front()) / (t[1] - t[0]);
        const size_t k = std::min(size_t(u), t.size() - 2);
        const double f = u - double(k);
        return s[k] + f * (s[k + 1] - s[k]);
    }
};

/// The problem: data, noise, conditions, and χ² of a model per trial.
class InclineProblem {
public:
    InclineProblem(const Measurement& m, const InclineSimulator& base) : m_(m), base_(base) {
        slide_ = m.angles.empty();
        threads_ = std::max(1, omp_get_max_threads());
        if (!slide_) {
            // Conditions: distinct body masses (0 = the scene's).
            for (size_t i = 0; i < m.angles.size(); ++i) {
                const double mass = m.angleMass.empty() ? 0.0 : m.angleMass[i];
                auto it = std::find(masses_.begin(), masses_.end(), mass);
                if (it == masses_.end()) { masses_.push_back(mass); cond_.push_back(int(masses_.size()) - 1); }
                else cond_.push_back(int(it - masses_.begin()));
            }
        } else {
            masses_ = {0.0};
            cond_.assign(m.series.size(), 0);
            // Data onset per trial (first crossing of the slip distance) and the slide span needed.
            for (const MeasuredSeries& s : m.series) {
                double on = s.t.back();
                for (size_t k = 1; k < s.t.size(); ++k)
                    if (s.z[k] >= base.slipDistance()) {
                        const double a = (base.slipDistance() - s.z[k - 1]) / std::max(s.z[k] - s.z[k - 1], 1e-30);
                        on = s.t[k - 1] + std::clamp(a, 0.0, 1.0) * (s.t[k] - s.t[k - 1]);
                        break;
                    }
                dataOnset_.push_back(on);
                afterOnset_ = std::max(afterOnset_, s.t.back() - on + 0.2);
            }
        }
    }

    bool slide() const { return slide_; }
    size_t trials() const { return cond_.size(); }
    const std::vector<double>& masses() const { return masses_; }
    int condition(size_t i) const { return cond_[i]; }
    double observed(size_t i) const { return m_.angles[i].second; }  // angles only
    double samples(size_t i) const { return slide_ ? double(m_.series[i].t.size()) : 1.0; }
    double nuisances(size_t /*i*/) const { return slide_ ? 1.0 : 0.0; }  // slide: the time offset

    /// Noise: σ per trial [deg] or per sample [m] (σ² + σ_num²).
    void setNoise(double sigma) { sigma_ = sigma; }
    double sigma() const { return sigma_; }
    void setNumerical(std::vector<std::vector<double>> var) { numVar_ = std::move(var); }

    /// Simulated runs of a model, one per condition.
    std::vector<InclineRun> runs(const InclineModel& model, double step) const {
        InclineSimulator sim = base_;
        sim.setModel(model);
        sim.setStep(step);
        std::vector<InclineRun> out(masses_.size());
        parallelFor(int(masses_.size()), threads_,
                    [&](int c) { out[size_t(c)] = sim.run(masses_[size_t(c)], slide_ ? afterOnset_ : 0.0); });
        return out;
    }

    /// Residual summary of the given trials under a model's runs.
    std::vector<TrialFit> fit(const std::vector<InclineRun>& runs, const std::vector<size_t>& which) const {
        std::vector<TrialFit> out(which.size());
        for (size_t w = 0; w < which.size(); ++w) {
            const size_t i = which[w];
            const InclineRun& r = runs[size_t(cond_[i])];
            TrialFit f;
            if (!slide_) {
                const double model = r.complete ? r.onsetAngleDeg : 90.0;  // no onset: far off
                const double res = observed(i) - model;
                const double var = sigma_ * sigma_ + (numVar_.empty() ? 0.0 : numVar_[size_t(cond_[i])][0]);
                f.model = {model};
                f.sse = res * res;
                f.n = 1;
                f.chi2 = res * res / var;
            } else {
                const MeasuredSeries& s = m_.series[i];
                Curve c{r.t, r.s};
                auto chi2At = [&](double tau) {
                    double x = 0;
                    for (size_t k = 0; k < s.t.size(); ++k) {
                        const double res = s.z[k] - c.at(s.t[k] - tau);
                        x += res * res * invVar(i, k);
                    }
                    return x;
                };
                const double tau0 = dataOnset_[i] - (r.complete ? r.onsetTime : 0.0);
                const Minimum best = minimize1D(chi2At, tau0 - 0.1, tau0 + 0.1, 11, 1e-6);
                f.shift = best.u[0];
                f.chi2 = best.f;
                for (size_t k = 0; k < s.t.size(); ++k) {
                    const double mv = c.at(s.t[k] - f.shift);
                    f.model.push_back(mv);
                    f.sse += (s.z[k] - mv) * (s.z[k] - mv);
                    f.n += 1;
                }
            }
            out[w] = f;
        }
        return out;
    }

    double chi2(const InclineModel& model, double step, const std::vector<size_t>& which) const {
        double c = 0;
        for (const TrialFit& f : fit(runs(model, step), which)) c += f.chi2;
        return c;
    }

    double invVar(size_t i, size_t k) const {
        const double nv = numVar_.empty() ? 0.0 : numVar_[i][k];
        return 1.0 / (sigma_ * sigma_ + nv);
    }

private:
    const Measurement& m_;
    const InclineSimulator& base_;
    bool slide_ = false;
    int threads_ = 1;
    std::vector<double> masses_;
    std::vector<int> cond_;
    std::vector<double> dataOnset_;
    double afterOnset_ = 0;
    double sigma_ = 0;
    std::vector<std::vector<double>> numVar_;  // angles: per condition; slide: per trial and sample
};

/// Angle noise from repeated trials: the pooled within-condition standard deviation [deg]; NaN if no
/// condition has two trials.
double pooledAngleSpread(const InclineProblem& p, const Measurement& m) {
    std::map<int, std::vector<double>> byCond;
    for (size_t i = 0; i < m.angles.size(); ++i) byCond[p.condition(i)].push_back(m.angles[i].second);
    double ss = 0, dof = 0;
    for (const auto& [c, v] : byCond) {
        if (v.size() < 2) continue;
        const double mean = sampleMean(v);
        for (double x : v) ss += (x - mean) * (x - mean);
        dof += double(v.size()) - 1;
    }
    return dof > 0 ? std::sqrt(ss / dof) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

Json diagnoseIncline(const Measurement& m, const DiagnoseSettings& settings) {
    const auto wall0 = std::chrono::steady_clock::now();
    const Scene scene = loadScene(m.scenePath);
    const InclineSimulator sim(scene);
    InclineProblem prob(m, sim);
    const bool slide = prob.slide();
    const size_t nTrials = prob.trials();
    if (nTrials < 2)
        throw InputError(m.dataPath + ": diagnose needs at least 2 trials (found " + std::to_string(nTrials) +
                         "): candidates are fitted on some trials and judged on the others");

    // Noise.
    double noiseEst = std::numeric_limits<double>::quiet_NaN();
    double sigma = 0;
    std::string noiseSource;
    if (!slide) {
        noiseEst = pooledAngleSpread(prob, m);
        if (m.noise)
            throw InputError(m.file + ": noise_m is the tracker noise of slide data (trial,t,s); for angles give noise_deg");
        sigma = m.noiseDeg ? *m.noiseDeg : noiseEst;
        noiseSource = m.noiseDeg ? "stated (noise_deg)" : "pooled spread of repeated trials";
        if (!(sigma > 0))
            throw InputError(m.file + ": noise_deg is not given and cannot be estimated (no two trials with the same "
                             "sled mass); add noise_deg");
    } else {
        if (m.noiseDeg) throw InputError(m.file + ": noise_deg applies to angle data (trial,angle_deg); for t,s give noise_m");
        noiseEst = estimateNoiseFromSecondDifferences(m);
        sigma = m.noise ? *m.noise : noiseEst;
        noiseSource = m.noise ? "stated (noise_m)" : "estimated from second differences";
        if (!(sigma > 0))
            throw InputError(m.file + ": noise_m is not given and cannot be estimated from the data (no three equally "
                             "spaced samples); add noise_m");
    }
    prob.setNoise(sigma);

    std::vector<size_t> all(nTrials);
    for (size_t i = 0; i < nTrials; ++i) all[i] = i;
    // Numerical uncertainty of the simulator: the baseline again at half the step; the error at the
    // working step is ≈ 2× the change (first order), added to the noise variance.
    const double h = sim.step();
    const auto baseRuns = prob.runs({}, h);
    const auto fineRuns = prob.runs({}, 0.5 * h);
    double numRms = 0, numCnt = 0;
    {
        const auto fb = prob.fit(baseRuns, all);
        std::vector<std::vector<double>> var;
        if (!slide) {
            for (size_t c = 0; c < baseRuns.size(); ++c) {
                const double e = 2.0 * (baseRuns[c].onsetAngleDeg - fineRuns[c].onsetAngleDeg);
                var.push_back({e * e});
                numRms += e * e;
                numCnt += 1;
            }
        } else {
            Curve fine{fineRuns[0].t, fineRuns[0].s};
            for (size_t i = 0; i < nTrials; ++i) {
                std::vector<double> v;
                for (size_t k = 0; k < m.series[i].t.size(); ++k) {
                    const double e = 2.0 * (fb[i].model[k] - fine.at(m.series[i].t[k] - fb[i].shift));
                    v.push_back(e * e);
                    numRms += e * e;
                    numCnt += 1;
                }
                var.push_back(v);
            }
        }
        prob.setNumerical(var);
        numRms = std::sqrt(numRms / std::max(numCnt, 1.0));
    }

    // Split: angles alternate within each sled-mass condition (file order); slide trials alternate.
    std::vector<size_t> train, test;
    {
        std::map<int, int> seen;
        for (size_t i = 0; i < nTrials; ++i) ((seen[prob.condition(i)]++ % 2 == 0) ? train : test).push_back(i);
    }
    auto count = [&](const std::vector<size_t>& w, bool minusNuisance) {
        double n = 0;
        for (size_t i : w) n += prob.samples(i) - (minusNuisance ? prob.nuisances(i) : 0.0);
        return n;
    };
    const double nTrain = count(train, false);

    // Baseline.
    const auto baseAll = prob.fit(baseRuns, all);
    double chi2All = 0;
    for (const auto& f : baseAll) chi2All += f.chi2;
    const double dofAll = count(all, true);
    CandidateScore baseScore;
    baseScore.cause = "baseline";
    baseScore.nTrain = nTrain;
    for (size_t i : train) baseScore.chi2Train += baseAll[i].chi2;
    for (size_t i : test) baseScore.chi2Test += baseAll[i].chi2;
    baseScore.dofTest = count(test, true);

    // Candidates (each a scene key of the body–plate pair).
    const PairDef& bp = sim.baselinePair();
    const double mu0 = bp.friction;
    const double muK0 = bp.kineticFriction ? *bp.kineticFriction : bp.friction;
    // Cohesion scale: k_c at which the cohesive pull at the rest overlap equals the body's weight per
    // contact (Hertz: δ_0 = (3 W_c / (4 E* sqrt(R)))^{2/3}, F_c = k_c π R δ_0).
    double kMax = 0;
    {
        const ClumpDef& body = scene.clumps[0];
        const MaterialDef* ma = nullptr;
        const MaterialDef* mb = nullptr;
        for (const MaterialDef& mat : scene.materials) {
            if (mat.name == body.material) ma = &mat;
            if (mat.name == scene.tools[0].material) mb = &mat;
        }
        const double eStar = 1.0 / ((1 - ma->poissonRatio * ma->poissonRatio) / ma->youngsModulus +
                                    (1 - mb->poissonRatio * mb->poissonRatio) / mb->youngsModulus);
        const double r = body.spheres[0].radius;
        const double wc = sim.sceneMass() * scene.gravity.norm() / double(body.spheres.size());
        const double d0 = std::pow(3 * wc / (4 * eStar * std::sqrt(r)), 2.0 / 3.0);
        kMax = wc / (kPi * r * d0);
    }
    std::vector<CandidateDef> defs;
    defs.push_back({"friction_offset", "friction", 0.5 * mu0, 1.5 * mu0, 2e-4,
                    [](double u) { InclineModel x; x.friction = u; return x; }});
    defs.push_back({"kinetic_friction", "kinetic_friction", 0.5 * mu0, mu0, 2e-4,
                    [](double u) { InclineModel x; x.kineticFriction = u; return x; }});
    defs.push_back({"cohesion", "cohesion_energy_density", 0.0, kMax, 1e-3 * kMax,
                    [](double u) { InclineModel x; x.cohesionEnergyDensity = u; return x; }});
    if (sim.canRoll())
        defs.push_back({"rolling_resistance", "rolling_friction", 0.0, 2.5 * bp.rollingFriction + 0.02, 2e-4,
                        [](double u) { InclineModel x; x.rollingFriction = u; return x; }});

    struct Fitted {
        Minimum best;
        double sigma = 0;
        CandidateScore score;
        std::vector<TrialFit> testFits;
        double wall = 0;
    };
    std::vector<Fitted> fitted(defs.size());
    // One candidate at a time; the trials/conditions of one evaluation run in parallel inside. With a
    // single condition the candidates themselves run in parallel (each fit is sequential and
    // deterministic, so the results do not depend on the thread count).
    auto fitCandidate = [&](size_t ci) {
        const CandidateDef& c = defs[ci];
        const auto t0 = std::chrono::steady_clock::now();
        auto f = [&](double u) { return prob.chi2(c.model(u), h, train); };
        Fitted& F = fitted[ci];
        F.best = minimize1D(f, c.lo, c.hi, 7, 1e-4 * (c.hi - c.lo));
        const double dofTrain = count(train, true) - 1.0;
        const double step = std::min(c.step, 0.25 * (c.hi - c.lo));
        auto fv = [&](const std::vector<double>& u) { return f(std::clamp(u[0], c.lo, c.hi)); };
        F.sigma = curvatureSigmas(fv, F.best, {step}, F.best.f / std::max(dofTrain, 1.0))[0];
        F.testFits = prob.fit(prob.runs(c.model(F.best.u[0]), h), test);
        CandidateScore& sc = F.score;
        sc.cause = c.cause;
        sc.parameters = 1;
        sc.chi2Train = F.best.f;
        sc.nTrain = nTrain;
        for (const auto& ft : F.testFits) sc.chi2Test += ft.chi2;
        sc.dofTest = count(test, true) - 1.0;
        F.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    const int threads = std::max(1, omp_get_max_threads());
    if (prob.masses().size() == 1 && threads > 1) {
        // Inner runs are one condition: parallelise over candidates instead.
        parallelFor(int(defs.size()), threads, [&](int ci) { fitCandidate(size_t(ci)); });
    } else {
        for (size_t ci = 0; ci < defs.size(); ++ci) fitCandidate(ci);
    }

    std::vector<CandidateScore> scores;
    Json cands = Json::array();
    for (size_t ci = 0; ci < defs.size(); ++ci) {
        const CandidateDef& c = defs[ci];
        const Fitted& F = fitted[ci];
        scores.push_back(F.score);
        const double dofTrain = count(train, true) - 1.0;
        double sseT = 0, nT = 0;
        for (const auto& ft : F.testFits) { sseT += ft.sse; nT += ft.n; }
        Json j = Json::object();
        j["cause"] = c.cause;
        Json p = Json::object(), ps = Json::object();
        p[c.name] = F.best.u[0];
        ps[c.name] = F.sigma;
        if (c.cause == "kinetic_friction") p["friction"] = mu0;  // μ_s held at the baseline
        j["parameters"] = p;
        j["uncertainty_1sigma"] = ps;
        j["train_chi2"] = F.best.f;
        j["train_chi2_per_dof"] = F.best.f / std::max(dofTrain, 1.0);
        j["bic"] = F.score.bic();
        j["delta_bic_vs_baseline"] = baseScore.bic() - F.score.bic();
        j["heldout_rmse"] = std::sqrt(sseT / nT);
        j["heldout_chi2_per_dof"] = F.score.chi2Test / F.score.dofTest;
        j["simulator_evaluations"] = F.best.evaluations;
        j["fit_wall_time_s"] = F.wall;
        cands.push_back(j);
        if (!settings.quiet)
            std::fprintf(stderr, "  %-20s %s = %.6g ± %.2g  chi2/dof %.3f  dBIC %.1f  held-out chi2/dof %.3f\n",
                         c.cause.c_str(), c.name.c_str(), F.best.u[0], F.sigma, F.best.f / std::max(dofTrain, 1.0),
                         baseScore.bic() - F.score.bic(), F.score.chi2Test / F.score.dofTest);
    }

    const Verdict v = decideVerdict(baseScore, scores, chi2All, dofAll);
    const int ext = v.winner >= 0 ? v.winner : (v.cause == "unexplained" ? v.best : -1);
    std::vector<double> sseB, sseE, nn;
    for (size_t k = 0; k < test.size(); ++k) {
        sseB.push_back(baseAll[test[k]].sse);
        sseE.push_back(ext >= 0 ? fitted[size_t(ext)].testFits[k].sse : baseAll[test[k]].sse);
        nn.push_back(baseAll[test[k]].n);
    }
    const Gain gain = heldOutGain(sseB, sseE, nn, settings.resamples, settings.seed);

    Json out = Json::object();
    out["kind"] = "incline";
    out["data_layout"] = slide ? "trial,t,s" : (m.angleMass.empty() ? "trial,angle_deg" : "trial,angle_deg,sled_mass_kg");
    out["measurement"] = m.file;
    out["scene"] = m.scenePath;
    out["data"] = m.dataPath;
    out["verdict"] = v.cause;
    out["verdict_reason"] = v.reason;
    out["residual_unit"] = slide ? "m" : "deg";
    if (slide) {
        out["noise_m"] = sigma;
        out["noise_estimated_m"] = noiseEst;
        out["simulator_numerical_rms_m"] = numRms;
    } else {
        out["noise_deg"] = sigma;
        out["noise_estimated_deg"] = noiseEst;
        out["simulator_numerical_rms_deg"] = numRms;
    }
    out["noise_source"] = noiseSource;
    double sseAll = 0, nAllRes = 0;
    for (const auto& f : baseAll) { sseAll += f.sse; nAllRes += f.n; }
    Json b = baselineJson(baseScore, chi2All, dofAll, sseAll, nAllRes);
    b["friction"] = mu0;
    b["kinetic_friction"] = muK0;
    b["rolling_friction"] = bp.rollingFriction;
    b["cohesion_energy_density"] = bp.cohesionEnergyDensity;
    out["baseline"] = b;
    out["candidates"] = cands;
    if (!sim.canRoll())
        out["not_applicable"] = Json::array({std::string("rolling_resistance: the body is a clump of ") +
                                             std::to_string(scene.clumps[0].spheres.size()) +
                                             " spheres and cannot roll; use a one-sphere body"});
    out["gain"] = gainJson(gain, ext >= 0 ? scores[size_t(ext)].cause : std::string("baseline"), settings.resamples,
                           "trials");
    Json split = Json::object();
    Json tr = Json::array(), te = Json::array();
    auto idOf = [&](size_t i) { return slide ? m.series[i].id : m.angles[i].first; };
    for (size_t i : train) tr.push_back(idOf(i));
    for (size_t i : test) te.push_back(idOf(i));
    split["train"] = tr;
    split["heldout"] = te;
    split["rule"] = slide ? "trials in file order; even positions train, odd are held out"
                          : "trials in file order within each sled mass; even positions train, odd are held out";
    out["split"] = split;
    Json sm = Json::object();
    sm["step_s"] = h;
    sm["scene_dt_s"] = scene.time.dt;
    sm["start_angle_deg"] = sim.startAngleDeg();
    sm["tilt_rate_deg_per_s"] = sim.rateDegPerS();
    sm["slip_distance_m"] = sim.slipDistance();
    sm["body_mass_kg"] = sim.sceneMass();
    sm["body_can_roll"] = sim.canRoll();
    Json ba = Json::array();
    for (size_t c = 0; c < baseRuns.size(); ++c) ba.push_back(baseRuns[c].onsetAngleDeg);
    sm["baseline_onset_angle_deg"] = ba;
    out["simulator"] = sm;

    // Plot data: every trial under the baseline and the extended model (fitted on training trials).
    Json pd = Json::object();
    std::vector<TrialFit> extAll = baseAll;
    if (ext >= 0) extAll = prob.fit(prob.runs(defs[size_t(ext)].model(fitted[size_t(ext)].best.u[0]), h), all);
    Json trials = Json::array();
    for (size_t i = 0; i < nTrials; ++i) {
        Json d = Json::object();
        d["id"] = idOf(i);
        d["heldout"] = std::find(test.begin(), test.end(), i) != test.end();
        if (slide) {
            d["t"] = numberArray(m.series[i].t);
            d["s"] = numberArray(m.series[i].z);
            d["time_offset_baseline"] = baseAll[i].shift;
            d["time_offset_extended"] = extAll[i].shift;
        } else {
            d["angle_deg"] = m.angles[i].second;
            const double mass = prob.masses()[size_t(prob.condition(i))];
            d["mass_kg"] = mass > 0 ? mass : sim.sceneMass();
        }
        d["baseline"] = numberArray(baseAll[i].model);
        d["extended"] = numberArray(extAll[i].model);
        trials.push_back(d);
    }
    pd["trials"] = trials;
    pd["slide"] = slide;
    pd["gravity"] = scene.gravity.norm();
    out["plot_data"] = pd;
    out["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    out["threads"] = threads;
    return out;
}

}  // namespace rasp
