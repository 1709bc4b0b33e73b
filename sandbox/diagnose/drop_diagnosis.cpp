#include "sandbox/diagnose/drop_diagnosis.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numeric>
#include <thread>

#include "contact_models/restitution_law.h"
#include "sandbox/diagnose/diagnosis_report.h"
#include "sandbox/diagnose/drop_simulator.h"
#include "sandbox/core/errors.h"
#include "sandbox/stats/model_selection.h"
#include "sandbox/scene/scene.h"
#include "sandbox/stats/statistics.h"

namespace rasp {

namespace {

/// fn(i, slot) for i in [0, n) on `threads` std::threads, item i on slot i % threads (fixed, so results
/// are the same for any scheduling). std::thread rather than OpenMP: the step loop opens OpenMP regions
/// (serial for one particle), and nested inside an OpenMP team each one costs futex system calls that
/// made a drop 20× slower.
void parallelFor(int n, int threads, const std::function<void(int, int)>& fn) {
    threads = std::max(1, std::min(threads, n));
    if (threads == 1) {
        for (int i = 0; i < n; ++i) fn(i, 0);
        return;
    }
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
        pool.emplace_back([&, t] {
            for (int i = t; i < n; i += threads) fn(i, t);
        });
    for (auto& th : pool) th.join();
}

/// Still air at 20 °C, 1 atm (CRC Handbook): the fluid of the air_drag candidate when the scene has none.
constexpr double kAirDensity = 1.204;      // [kg/m³]
constexpr double kAirViscosity = 1.81e-5;  // [Pa·s]

/// One drop prepared for fitting.
struct Drop {
    const MeasuredSeries* data = nullptr;
    double x0 = 0;        ///< release x: the mean of the tracked x (the model keeps x constant) [m]
    double z0Start = 0;   ///< release height the profiling starts from [m]
    std::vector<double> invVar;  ///< 1/(σ² + σ_num,k²) per sample [1/m²]
};

/// Fit of one model to one drop with the release height profiled out.
struct DropFit {
    double chi2 = 0, sse = 0;   ///< χ² and sum of squared residuals [m²] (z, and x if tracked)
    double n = 0;               ///< residuals counted
    double z0 = 0;              ///< profiled release height [m]
    DropTrajectory traj;
};

class DropProblem {
public:
    DropProblem(const Measurement& m, DropSimulator& sim, double sigma) : m_(m), sim_(sim), sigma_(sigma) {
        const double g = std::abs(sim.gravityZ());
        const double r = sim.radius();
        for (const MeasuredSeries& s : m.series) {
            Drop d;
            d.data = &s;
            d.x0 = m.hasX ? sampleMean(s.x) : 0.0;
            // Release height from the early fall, where drag is negligible: z + ½ g t² over the first
            // 30 % of the free-fall time to the plate.
            const double tFall = std::sqrt(2 * std::max(s.z.front() - r, 1e-6) / std::max(g, 1e-9));
            double sum = 0;
            int cnt = 0;
            for (size_t k = 0; k < s.t.size(); ++k)
                if (s.t[k] <= 0.3 * tFall || cnt == 0) { sum += s.z[k] + 0.5 * g * s.t[k] * s.t[k]; ++cnt; }
            d.z0Start = sum / cnt;
            drops_.push_back(d);
        }
    }

    size_t size() const { return drops_.size(); }
    const Drop& drop(size_t i) const { return drops_[i]; }
    double sigma() const { return sigma_; }

    /// Baseline fits (release heights profiled) and the simulator's numerical uncertainty.
    void prepareBaseline() {
        sim_.setModel({});
        for (Drop& d : drops_) d.invVar.assign(d.data->t.size(), 1.0 / (sigma_ * sigma_));
        const auto fits = fitAll(allIndices());
        // Numerical uncertainty of the simulator: the baseline again with contacts at half the step;
        // the error at the working step is ≈ 2× the change (first-order convergence), added to the
        // noise variance sample by sample.
        const int refine = sim_.contactRefine();
        sim_.setContactRefine(2 * refine);
        numericalRms_ = 0;
        double cnt = 0;
        for (size_t i = 0; i < drops_.size(); ++i) {
            Drop& d = drops_[i];
            const auto fine = sim_.run(d.x0, fits[i].z0, d.data->t, 0);
            for (size_t k = 0; k < fine.z.size(); ++k) {
                const double e = 2.0 * (fits[i].traj.z[k] - fine.z[k]);
                d.invVar[k] = 1.0 / (sigma_ * sigma_ + e * e);
                numericalRms_ += e * e;
                cnt += 1;
            }
        }
        numericalRms_ = std::sqrt(numericalRms_ / std::max(cnt, 1.0));
        sim_.setContactRefine(refine);
    }
    double numericalRms() const { return numericalRms_; }

    std::vector<size_t> allIndices() const {
        std::vector<size_t> v(drops_.size());
        std::iota(v.begin(), v.end(), size_t(0));
        return v;
    }

    /// Fits of the current model (set with setModel) to the given drops, release heights profiled.
    std::vector<DropFit> fitAll(const std::vector<size_t>& which) const {
        std::vector<DropFit> out(which.size());
        const int n = int(which.size());
        parallelFor(n, sim_.threads(), [&](int i, int th) { out[size_t(i)] = fitOne(drops_[which[size_t(i)]], th); });
        return out;
    }

    /// Total χ² of a model over the given drops.
    double chi2(const DropModel& model, const std::vector<size_t>& which) {
        sim_.setModel(model);
        double c = 0;
        for (const DropFit& f : fitAll(which)) c += f.chi2;  // summed in drop order: deterministic
        return c;
    }

    DropSimulator& sim() { return sim_; }

private:
    DropFit fitOne(const Drop& d, int thread) const {
        // The release height is profiled on the fall before the first impact, where ∂z/∂z_0 = 1 exactly
        // for every candidate (gravity and drag do not depend on height): one linear update, the mean
        // residual there. Bounce samples would make the update depend on impact-time shifts.
        const MeasuredSeries& s = *d.data;
        DropFit f;
        f.z0 = d.z0Start;
        for (int it = 0; it < 2; ++it) {
            f.traj = sim_.run(d.x0, f.z0, s.t, thread);
            double sum = 0, cnt = 0;
            for (size_t k = 0; k < s.t.size() && s.t[k] < f.traj.firstImpactTime - 1e-3; ++k) {
                sum += s.z[k] - f.traj.z[k];
                cnt += 1;
            }
            const double step = cnt > 0 ? sum / cnt : 0.0;
            if (it == 1 || std::abs(step) < 0.02 * sigma_ / std::sqrt(std::max(cnt, 1.0))) break;
            f.z0 += std::clamp(step, -1e-3, 1e-3);
        }
        f.sse = 0;
        f.n = 0;
        f.chi2 = 0;
        for (size_t k = 0; k < s.t.size(); ++k) {
            const double rz = s.z[k] - f.traj.z[k];
            f.sse += rz * rz;
            f.n += 1;
            f.chi2 += rz * rz * d.invVar[k];
            if (m_.hasX) {
                const double rx = s.x[k] - f.traj.x[k];
                f.sse += rx * rx;
                f.n += 1;
                f.chi2 += rx * rx / (sigma_ * sigma_);
            }
        }
        return f;
    }

    const Measurement& m_;
    DropSimulator& sim_;
    double sigma_;
    double numericalRms_ = 0;
    std::vector<Drop> drops_;
};

/// A candidate: its search box (in search coordinates u) and the model for a point u.
struct CandidateDef {
    std::string cause;
    std::vector<std::string> names;          ///< reported parameter names
    std::vector<double> lo, hi, step;        ///< search box and curvature step in u
    std::function<DropModel(const std::vector<double>&)> model;
    std::function<std::vector<double>(const std::vector<double>&)> params;  ///< u → reported values
};

Json numberArray(const std::vector<double>& v) {
    Json a = Json::array();
    for (double x : v) a.push_back(x);
    return a;
}

}  // namespace

double estimateNoiseFromSecondDifferences(const Measurement& m) {
    std::vector<double> d2;
    for (const MeasuredSeries& s : m.series) {
        for (size_t k = 1; k + 1 < s.t.size(); ++k) {
            const double h1 = s.t[k] - s.t[k - 1], h2 = s.t[k + 1] - s.t[k];
            if (std::abs(h1 - h2) > 1e-9 * std::max(h1, h2)) continue;
            d2.push_back(s.z[k + 1] - 2 * s.z[k] + s.z[k - 1]);
        }
    }
    if (d2.size() < 3) return std::numeric_limits<double>::quiet_NaN();
    // Robust spread about the median: the smooth part (−g h², slowly varying with drag) is near
    // constant, the bounce triples are outliers.
    return robustSigma(d2) / std::sqrt(6.0);
}

Json diagnoseDropTest(const Measurement& m, const DiagnoseSettings& settings) {
    const auto wall0 = std::chrono::steady_clock::now();
    if (m.series.size() < 2)
        throw InputError(m.dataPath + ": diagnose needs at least 2 drops (found " + std::to_string(m.series.size()) +
                         "): candidates are fitted on some drops and judged on the others");
    const Scene scene = loadScene(m.scenePath);
    DropSimulator sim(scene);
    const double noiseEst = estimateNoiseFromSecondDifferences(m);
    const double sigma = m.noise ? *m.noise : noiseEst;
    if (!(sigma > 0))
        throw InputError(m.file + ": noise_m is not given and cannot be estimated from the data (no three equally "
                         "spaced samples); add noise_m");
    DropProblem prob(m, sim, sigma);
    prob.prepareBaseline();

    // Split: drops ranked by release height, alternately training (even ranks) and held out (odd).
    std::vector<size_t> order = prob.allIndices();
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return prob.drop(a).z0Start < prob.drop(b).z0Start; });
    std::vector<size_t> train, test;
    for (size_t r = 0; r < order.size(); ++r) (r % 2 == 0 ? train : test).push_back(order[r]);
    std::sort(train.begin(), train.end());
    std::sort(test.begin(), test.end());
    auto countPoints = [&](const std::vector<size_t>& w) {
        double n = 0;
        for (size_t i : w) n += double(prob.drop(i).data->t.size()) * (m.hasX ? 2 : 1);
        return n;
    };
    const double nuisPerDrop = m.hasX ? 2 : 1;  // release height (and x)
    const double nTrain = countPoints(train), nTest = countPoints(test), nAll = nTrain + nTest;

    // Baseline.
    const DropModel baseModel{};
    const auto baseAll = (prob.sim().setModel(baseModel), prob.fitAll(prob.allIndices()));
    double chi2All = 0;
    for (const auto& f : baseAll) chi2All += f.chi2;
    const double dofAll = nAll - nuisPerDrop * double(prob.size());
    CandidateScore baseScore;
    baseScore.cause = "baseline";
    baseScore.nTrain = nTrain;
    for (size_t i : train) baseScore.chi2Train += baseAll[i].chi2;
    for (size_t i : test) baseScore.chi2Test += baseAll[i].chi2;
    baseScore.dofTest = nTest - nuisPerDrop * double(test.size());

    // Candidates.
    FluidDef air = scene.fluid ? *scene.fluid : FluidDef{kAirDensity, kAirViscosity, 1.0};
    std::vector<CandidateDef> defs;
    defs.push_back({"restitution_offset", {"restitution"}, {0.05}, {1.0}, {0.003},
                    [](const std::vector<double>& u) { DropModel d; d.restitution = u[0]; return d; },
                    [](const std::vector<double>& u) { return std::vector<double>{u[0]}; }});
    // Thornton's law is fitted in decorrelated coordinates: above v_y, e ≈ 1.185 e_0 (v_y/v)^{1/4}, so the
    // data at impact speeds ≫ v_y fix only the product e_0 v_y^{1/4} and (e_0, v_y) lie in a long curved
    // valley. u = (e at the training drops' mean first-impact speed v_ref, ln v_y) is nearly axis-aligned:
    // e_0 = u_0 / e_Th(v_ref; v_y), capped at 1.
    double vRef = 0;
    for (size_t i : train) vRef += std::sqrt(2 * std::abs(sim.gravityZ()) * std::max(prob.drop(i).z0Start - sim.radius(), 1e-6));
    vRef /= double(std::max<size_t>(train.size(), 1));
    auto thorntonE0 = [vRef](const std::vector<double>& u) {
        return std::min(1.0, u[0] / thorntonRestitution(vRef, std::exp(u[1])));
    };
    defs.push_back({"velocity_dependent_restitution", {"restitution", "yield_velocity"},
                    {0.05, std::log(1e-4)}, {1.0, std::log(3.0)}, {0.003, 0.03},
                    [thorntonE0](const std::vector<double>& u) {
                        DropModel d;
                        d.restitution = thorntonE0(u);
                        d.yieldVelocity = std::exp(u[1]);
                        return d;
                    },
                    [thorntonE0](const std::vector<double>& u) { return std::vector<double>{thorntonE0(u), std::exp(u[1])}; }});
    defs.push_back({"air_drag", {"drag_coefficient_scale"}, {std::log(0.02)}, {std::log(50.0)}, {0.02},
                    [air](const std::vector<double>& u) {
                        DropModel d;
                        FluidDef f = air;
                        f.dragCoefficientScale = air.dragCoefficientScale * std::exp(u[0]);
                        d.fluid = f;
                        return d;
                    },
                    [](const std::vector<double>& u) { return std::vector<double>{std::exp(u[0])}; }});

    std::vector<CandidateScore> scores;
    Json cands = Json::array();
    std::vector<std::vector<DropFit>> testFits;
    std::vector<std::vector<double>> fittedU;
    for (const CandidateDef& c : defs) {
        const auto t0 = std::chrono::steady_clock::now();
        auto f = [&](const std::vector<double>& u) { return prob.chi2(c.model(u), train); };
        Minimum best;
        if (c.lo.size() == 1)
            best = minimize1D([&](double u) { return f({u}); }, c.lo[0], c.hi[0], 7, 1e-5 * (c.hi[0] - c.lo[0]));
        else
            best = minimizeBox(f, c.lo, c.hi, 3, 0.05, 40);
        const double dofTrain = nTrain - nuisPerDrop * double(train.size()) - double(c.lo.size());
        const std::vector<double> sigU = curvatureSigmas(f, best, c.step, best.f / dofTrain);
        // Report σ of the parameter: through the derivative of u → value (log axes: value · σ_u).
        const std::vector<double> val = c.params(best.u);
        // σ of each reported value from the σ of every search coordinate through the Jacobian of u → value
        // (correlations between the coordinates are neglected: the search coordinates are chosen to be
        // nearly independent).
        std::vector<double> sig(val.size(), 0.0);
        for (size_t j = 0; j < best.u.size(); ++j) {
            std::vector<double> up = best.u;
            up[j] += 1e-6;
            const std::vector<double> vj = c.params(up);
            for (size_t i = 0; i < val.size(); ++i) sig[i] += std::pow((vj[i] - val[i]) / 1e-6 * sigU[j], 2);
        }
        for (double& x : sig) x = std::sqrt(x);
        prob.sim().setModel(c.model(best.u));
        const auto fitsTest = prob.fitAll(test);
        CandidateScore sc;
        sc.cause = c.cause;
        sc.parameters = int(c.lo.size());
        sc.chi2Train = best.f;
        sc.nTrain = nTrain;
        for (const auto& ft : fitsTest) sc.chi2Test += ft.chi2;
        sc.dofTest = nTest - nuisPerDrop * double(test.size()) - double(c.lo.size());
        scores.push_back(sc);
        testFits.push_back(fitsTest);
        fittedU.push_back(best.u);
        double sseT = 0, nT = 0;
        for (const auto& ft : fitsTest) { sseT += ft.sse; nT += ft.n; }
        Json j = Json::object();
        j["cause"] = c.cause;
        Json p = Json::object(), ps = Json::object();
        for (size_t i = 0; i < val.size(); ++i) { p[c.names[i]] = val[i]; ps[c.names[i]] = sig[i]; }
        if (c.cause == "velocity_dependent_restitution") {
            // The combination the data fix best (see the search coordinates above): e at v_ref.
            // (u_0 itself when e_0 is below its cap of 1; the realised value in any case)
            const double eRef = val[0] * thorntonRestitution(vRef, val[1]);
            p["restitution_at_reference_speed"] = eRef;
            ps["restitution_at_reference_speed"] = val[0] < 1.0 ? sigU[0] : std::nan("");
            p["reference_speed"] = vRef;
        }
        if (c.cause == "air_drag") {
            p["fluid_density"] = air.density;
            p["fluid_viscosity"] = air.viscosity;
        }
        j["parameters"] = p;
        j["uncertainty_1sigma"] = ps;
        j["train_chi2"] = best.f;
        j["train_chi2_per_dof"] = best.f / dofTrain;
        j["bic"] = sc.bic();
        j["delta_bic_vs_baseline"] = baseScore.bic() - sc.bic();
        j["heldout_rmse"] = std::sqrt(sseT / nT);
        j["heldout_chi2_per_dof"] = sc.chi2Test / sc.dofTest;
        j["simulator_evaluations"] = best.evaluations;
        j["fit_wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        cands.push_back(j);
        if (!settings.quiet)
            std::fprintf(stderr, "  %-32s chi2/dof %.3f  dBIC %.1f  held-out chi2/dof %.3f  (%d evaluations)\n",
                         c.cause.c_str(), best.f / dofTrain, baseScore.bic() - sc.bic(), sc.chi2Test / sc.dofTest,
                         best.evaluations);
    }

    const Verdict v = decideVerdict(baseScore, scores, chi2All, dofAll);
    // Gain on held-out drops: the winner, or for `unexplained` the lowest-BIC candidate (for information);
    // `none` has no extended model.
    const int ext = v.winner >= 0 ? v.winner : (v.cause == "unexplained" ? v.best : -1);
    std::vector<double> sseB, sseE, nn;
    for (size_t k = 0; k < test.size(); ++k) {
        sseB.push_back(baseAll[test[k]].sse);
        sseE.push_back(ext >= 0 ? testFits[size_t(ext)][k].sse : baseAll[test[k]].sse);
        nn.push_back(baseAll[test[k]].n);
    }
    const Gain gain = heldOutGain(sseB, sseE, nn, settings.resamples, settings.seed);

    Json out = diagnosisHeader(m, v, sigma, noiseEst, "second differences");
    out["simulator_numerical_rms_m"] = prob.numericalRms();
    double sseAll = 0, nAllRes = 0;
    for (const auto& f : baseAll) { sseAll += f.sse; nAllRes += f.n; }
    out["baseline"] = baselineJson(baseScore, chi2All, dofAll, sseAll, nAllRes);
    out["candidates"] = cands;
    out["gain"] = gainJson(gain, ext >= 0 ? scores[size_t(ext)].cause : std::string("baseline"), settings.resamples,
                           "drops");
    std::vector<std::string> trainIds, testIds;
    for (size_t i : train) trainIds.push_back(prob.drop(i).data->id);
    for (size_t i : test) testIds.push_back(prob.drop(i).data->id);
    out["split"] = splitJson(trainIds, testIds, "drops ranked by release height; even ranks train, odd ranks are held out");

    // Data for the plots: every drop under the baseline and the extended model (fitted on training).
    Json pd = Json::object();
    std::vector<DropFit> extAll = baseAll;
    if (ext >= 0) {
        prob.sim().setModel(defs[size_t(ext)].model(fittedU[size_t(ext)]));
        extAll = prob.fitAll(prob.allIndices());
    }
    Json drops = Json::array();
    for (size_t i = 0; i < prob.size(); ++i) {
        const MeasuredSeries& s = *prob.drop(i).data;
        Json d = Json::object();
        d["id"] = s.id;
        d["heldout"] = std::find(test.begin(), test.end(), i) != test.end();
        d["t"] = numberArray(s.t);
        d["z"] = numberArray(s.z);
        d["z_baseline"] = numberArray(baseAll[i].traj.z);
        d["z_extended"] = numberArray(extAll[i].traj.z);
        d["impact_speeds_baseline"] = numberArray(baseAll[i].traj.impactSpeeds);
        drops.push_back(d);
    }
    pd["drops"] = drops;
    pd["radius"] = sim.radius();
    pd["gravity"] = std::abs(sim.gravityZ());
    // Restitution laws e(v) of the baseline and the restitution candidates, for the e-vs-speed plot.
    Json laws = Json::array();
    std::vector<double> vs;
    for (int k = 0; k <= 60; ++k) vs.push_back(0.05 + 1.95 * k / 60.0);
    pd["law_speeds"] = numberArray(vs);
    {
        Json l = Json::object();
        l["cause"] = "baseline";
        l["e"] = numberArray(std::vector<double>(vs.size(), sim.baselineRestitution()));
        laws.push_back(l);
    }
    for (size_t c = 0; c < defs.size(); ++c) {
        if (defs[c].cause == "air_drag") continue;
        const DropModel dm = defs[c].model(fittedU[c]);
        std::vector<double> es;
        for (double vv : vs)
            es.push_back(*dm.restitution * (dm.yieldVelocity ? thorntonRestitution(vv, *dm.yieldVelocity) : 1.0));
        Json l = Json::object();
        l["cause"] = defs[c].cause;
        l["e"] = numberArray(es);
        laws.push_back(l);
    }
    pd["laws"] = laws;
    out["plot_data"] = pd;
    out["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    out["threads"] = sim.threads();  // simulator workers (drop_simulator.cpp: one for now)
    return out;
}

}  // namespace rasp
