// `sandbox diagnose` kind incline: incipient-motion angles (trial,angle_deg[,sled_mass_kg]) or the slide
// s(t) of a body on the tilting plate (trial,t,s) against the baseline inclined-plane scene run
// in-process (incline_simulator.h), with the candidate causes friction_offset, kinetic_friction,
// cohesion, rolling_resistance (single-sphere bodies only), judged by the shared method of
// diagnosis_driver.h. Method, what each data layout can identify, and equations: docs/diagnose.md.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>

#include "sandbox/core/errors.h"
#include "sandbox/diagnose/diagnosis_driver.h"
#include "sandbox/diagnose/diagnosis_report.h"
#include "sandbox/diagnose/drop_diagnosis.h"  // estimateNoiseFromSecondDifferences
#include "sandbox/diagnose/incline_simulator.h"
#include "sandbox/diagnose/plausibility.h"
#include "sandbox/scene/scene.h"
#include "sandbox/stats/statistics.h"

namespace rasp {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// Residual summary of one model on one trial.
struct TrialFit : SeriesFit {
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

/// A candidate: the driver's description, its reported name and the model for its one parameter u.
struct InclineCandidate {
    Candidate info;
    std::string name;        ///< reported parameter (the pair key it sets)
    std::function<InclineModel(double)> model;
    bool holdsStaticFriction = false;  ///< μ_s stays at the baseline: reported beside the fitted value
};

class InclineProblem final : public DiagnosisProblem {
public:
    explicit InclineProblem(const Measurement& m);

    size_t seriesCount() const override { return cond_.size(); }
    std::string seriesId(size_t i) const override { return slide_ ? m_.series[i].id : m_.angles[i].first; }
    double residualCount(size_t i) const override { return slide_ ? double(m_.series[i].t.size()) : 1.0; }
    double nuisanceCount(size_t /*i*/) const override { return slide_ ? 1.0 : 0.0; }  // slide: the time offset
    Split split() const override;
    std::vector<Candidate> candidates(const Split& split) override;
    SeriesFits fit(const ModelPoint& model, const std::vector<size_t>& which) override;
    std::vector<ReportedValue> parameters(int c, const std::vector<double>& u,
                                          const std::vector<double>& sigmaU) const override;
    /// With one body mass an evaluation is one run: the candidates run in parallel instead (each
    /// fit is sequential and deterministic, so the results do not depend on the thread count).
    int candidateThreads() const override { return masses_.size() == 1 ? threads_ : 1; }
    int threads() const override { return threads_; }
    KindReport report(const DiagnosisResults& r) override;
    Plausibility plausibility(int c, const std::vector<ReportedValue>& values) const override;

private:
    void findConditions();
    void settleNoise();
    void estimateNumericalError();
    double cohesionScale() const;
    double contactModulus() const;
    std::vector<InclineRun> runs(const InclineModel& model, double step) const;
    std::vector<TrialFit> fitTrials(const std::vector<InclineRun>& runs, const std::vector<size_t>& which) const;
    TrialFit fitSlide(size_t i, const InclineRun& r) const;
    double invVar(size_t i, size_t k) const {
        const double nv = numVar_.empty() ? 0.0 : numVar_[i][k];
        return 1.0 / (sigma_ * sigma_ + nv);
    }
    Json head(const Verdict& v) const;
    Json simulatorJson() const;
    Json plotData(const DiagnosisResults& r) const;

    const Measurement& m_;
    const Scene scene_;
    const InclineSimulator sim_;
    bool slide_ = false;
    int threads_ = 1;
    std::vector<double> masses_;        ///< distinct body masses [kg] (0 = the scene's)
    std::vector<int> cond_;             ///< mass condition of each trial
    std::vector<double> dataOnset_;     ///< slide: first crossing of the slip distance per trial [s]
    double afterOnset_ = 0;             ///< slide: span to simulate after the onset [s]
    double sigma_ = 0, noiseEstimate_ = 0;  ///< [deg] for angles, [m] for slides
    std::string noiseSource_;
    std::vector<std::vector<double>> numVar_;  ///< angles: per condition; slide: per trial and sample
    double numericalRms_ = 0;
    double step_ = 0;                   ///< the simulator's step [s]
    std::vector<InclineRun> baseRuns_;  ///< the baseline, one run per condition
    std::vector<InclineCandidate> defs_;
};

InclineProblem::InclineProblem(const Measurement& m)
    : m_(m), scene_(loadScene(m.scenePath)), sim_(scene_), slide_(m.angles.empty()),
      threads_(std::max(1, omp_get_max_threads())), step_(sim_.step()) {
    findConditions();
    settleNoise();
    estimateNumericalError();
}

/// Onset angles well below the tilt's start are impossible (the plate was never that low; a body that
/// slides at the start gives about the start angle, with the trial noise either side): below half the
/// start angle the data are in radians (8.7° is 0.15 rad), or from another protocol.
void checkAnglesAboveStart(const Measurement& m, double startDeg) {
    for (size_t i = 0; i < m.angles.size(); ++i) {
        const double a = m.angles[i].second;
        if (a >= 0.5 * startDeg) continue;
        char b[200];
        std::snprintf(b, sizeof b, "%.6g", a);
        const double asDeg = a * 180.0 / kPi;
        std::string hint;
        if (a < 0.5 * kPi && asDeg >= 0.5 * startDeg) {
            char h[160];
            std::snprintf(h, sizeof h, " (radians? %.6g rad = %.4g deg; the column is in degrees)", a, asDeg);
            hint = h;
        }
        char s[64];
        std::snprintf(s, sizeof s, "%.6g", startDeg);
        throw InputError(m.dataPath + ":" + std::to_string(m.angleLine[i]) + " (trial " + m.angles[i].first +
                         "), column angle_deg: expected an onset angle near or above the baseline's tilt start " + s +
                         " deg (at least half of it; scene " + m.scenePath + "), found " + b + hint);
    }
}

void InclineProblem::findConditions() {
    if (!slide_) {
        checkAnglesAboveStart(m_, sim_.startAngleDeg());
        // Conditions: distinct body masses (0 = the scene's).
        for (size_t i = 0; i < m_.angles.size(); ++i) {
            const double mass = m_.angleMass.empty() ? 0.0 : m_.angleMass[i];
            auto it = std::find(masses_.begin(), masses_.end(), mass);
            if (it == masses_.end()) { masses_.push_back(mass); cond_.push_back(int(masses_.size()) - 1); }
            else cond_.push_back(int(it - masses_.begin()));
        }
        return;
    }
    masses_ = {0.0};
    cond_.assign(m_.series.size(), 0);
    // Data onset per trial (first crossing of the slip distance) and the slide span needed.
    for (const MeasuredSeries& s : m_.series) {
        double on = s.t.back();
        for (size_t k = 1; k < s.t.size(); ++k)
            if (s.z[k] >= sim_.slipDistance()) {
                const double a = (sim_.slipDistance() - s.z[k - 1]) / std::max(s.z[k] - s.z[k - 1], 1e-30);
                on = s.t[k - 1] + std::clamp(a, 0.0, 1.0) * (s.t[k] - s.t[k - 1]);
                break;
            }
        dataOnset_.push_back(on);
        afterOnset_ = std::max(afterOnset_, s.t.back() - on + 0.2);
    }
}

/// Angle noise from repeated trials: the pooled within-condition standard deviation [deg]; NaN if no
/// condition has two trials.
double pooledAngleSpread(const std::vector<int>& cond, const Measurement& m) {
    std::map<int, std::vector<double>> byCond;
    for (size_t i = 0; i < m.angles.size(); ++i) byCond[cond[i]].push_back(m.angles[i].second);
    double ss = 0, dof = 0;
    for (const auto& [c, v] : byCond) {
        if (v.size() < 2) continue;
        const double mean = sampleMean(v);
        for (double x : v) ss += (x - mean) * (x - mean);
        dof += double(v.size()) - 1;
    }
    return dof > 0 ? std::sqrt(ss / dof) : std::numeric_limits<double>::quiet_NaN();
}

void InclineProblem::settleNoise() {
    if (!slide_) {
        noiseEstimate_ = pooledAngleSpread(cond_, m_);
        if (m_.noise)
            throw InputError(m_.file + ": noise_m is the tracker noise of slide data (trial,t,s); for angles give noise_deg");
        sigma_ = m_.noiseDeg ? *m_.noiseDeg : noiseEstimate_;
        noiseSource_ = m_.noiseDeg ? "stated (noise_deg)" : "pooled spread of repeated trials";
        if (!(sigma_ > 0))
            throw InputError(m_.file + ": noise_deg is not given and cannot be estimated (no two trials with the same "
                             "sled mass); add noise_deg");
        return;
    }
    if (m_.noiseDeg) throw InputError(m_.file + ": noise_deg applies to angle data (trial,angle_deg); for t,s give noise_m");
    noiseEstimate_ = estimateNoiseFromSecondDifferences(m_);
    sigma_ = m_.noise ? *m_.noise : noiseEstimate_;
    noiseSource_ = m_.noise ? "stated (noise_m)" : "estimated from second differences";
    if (!(sigma_ > 0))
        throw InputError(m_.file + ": noise_m is not given and cannot be estimated from the data (no three equally "
                         "spaced samples); add noise_m");
}

/// Numerical uncertainty of the simulator: the baseline again at half the step; the error at the
/// working step is ≈ 2× the change (first order), added to the noise variance.
void InclineProblem::estimateNumericalError() {
    std::vector<size_t> all(cond_.size());
    for (size_t i = 0; i < all.size(); ++i) all[i] = i;
    baseRuns_ = runs({}, step_);
    const auto fineRuns = runs({}, 0.5 * step_);
    const auto fb = fitTrials(baseRuns_, all);
    double cnt = 0;
    if (!slide_) {
        for (size_t c = 0; c < baseRuns_.size(); ++c) {
            const double e = 2.0 * (baseRuns_[c].onsetAngleDeg - fineRuns[c].onsetAngleDeg);
            numVar_.push_back({e * e});
            numericalRms_ += e * e;
            cnt += 1;
        }
    } else {
        Curve fine{fineRuns[0].t, fineRuns[0].s};
        for (size_t i = 0; i < all.size(); ++i) {
            std::vector<double> v;
            for (size_t k = 0; k < m_.series[i].t.size(); ++k) {
                const double e = 2.0 * (fb[i].model[k] - fine.at(m_.series[i].t[k] - fb[i].shift));
                v.push_back(e * e);
                numericalRms_ += e * e;
                cnt += 1;
            }
            numVar_.push_back(v);
        }
    }
    numericalRms_ = std::sqrt(numericalRms_ / std::max(cnt, 1.0));
}

/// Simulated runs of a model, one per condition.
std::vector<InclineRun> InclineProblem::runs(const InclineModel& model, double step) const {
    InclineSimulator sim = sim_;
    sim.setModel(model);
    sim.setStep(step);
    std::vector<InclineRun> out(masses_.size());
    parallelFor(int(masses_.size()), threads_,
                [&](int c, int) { out[size_t(c)] = sim.run(masses_[size_t(c)], slide_ ? afterOnset_ : 0.0); });
    return out;
}

/// Residual summary of the given trials under a model's runs.
std::vector<TrialFit> InclineProblem::fitTrials(const std::vector<InclineRun>& runs,
                                                const std::vector<size_t>& which) const {
    std::vector<TrialFit> out(which.size());
    for (size_t w = 0; w < which.size(); ++w) {
        const size_t i = which[w];
        const InclineRun& r = runs[size_t(cond_[i])];
        if (slide_) {
            out[w] = fitSlide(i, r);
            continue;
        }
        TrialFit& f = out[w];
        const double model = r.complete ? r.onsetAngleDeg : 90.0;  // no onset: far off
        const double res = m_.angles[i].second - model;
        const double var = sigma_ * sigma_ + (numVar_.empty() ? 0.0 : numVar_[size_t(cond_[i])][0]);
        f.model = {model};
        f.sse = res * res;
        f.n = 1;
        f.chi2 = res * res / var;
    }
    return out;
}

/// A slide trial with its clock offset τ profiled (golden section, ±0.1 s around the offset of the
/// slip-distance crossings).
TrialFit InclineProblem::fitSlide(size_t i, const InclineRun& r) const {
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
    TrialFit f;
    f.shift = best.u[0];
    f.chi2 = best.f;
    for (size_t k = 0; k < s.t.size(); ++k) {
        const double mv = c.at(s.t[k] - f.shift);
        f.model.push_back(mv);
        f.sse += (s.z[k] - mv) * (s.z[k] - mv);
        f.n += 1;
    }
    return f;
}

SeriesFits InclineProblem::fit(const ModelPoint& model, const std::vector<size_t>& which) {
    const std::vector<TrialFit> fits =
        model.candidate == ModelPoint::kBaseline
            ? fitTrials(baseRuns_, which)
            : fitTrials(runs(defs_[size_t(model.candidate)].model(model.u[0]), step_), which);
    SeriesFits out;
    for (const TrialFit& f : fits) out.push_back(std::make_shared<TrialFit>(f));
    return out;
}

Split InclineProblem::split() const {
    // Angles alternate within each sled-mass condition (file order); slide trials alternate.
    Split s;
    std::map<int, int> seen;
    for (size_t i = 0; i < cond_.size(); ++i) ((seen[cond_[i]]++ % 2 == 0) ? s.train : s.heldout).push_back(i);
    s.rule = slide_ ? "trials in file order; even positions train, odd are held out"
                    : "trials in file order within each sled mass; even positions train, odd are held out";
    return s;
}

/// Cohesion scale: k_c at which the cohesive pull at the rest overlap equals the body's weight per
/// contact (Hertz: δ_0 = (3 W_c / (4 E* sqrt(R)))^{2/3}, F_c = k_c π R δ_0).
double InclineProblem::cohesionScale() const {
    const ClumpDef& body = scene_.clumps[0];
    const double eStar = contactModulus();
    const double r = body.spheres[0].radius;
    const double wc = sim_.sceneMass() * scene_.gravity.norm() / double(body.spheres.size());
    const double d0 = std::pow(3 * wc / (4 * eStar * std::sqrt(r)), 2.0 / 3.0);
    return wc / (kPi * r * d0);
}

/// E* of the body–plate pair (Hertz: 1/E* = (1 − ν_a²)/E_a + (1 − ν_b²)/E_b).
double InclineProblem::contactModulus() const {
    const MaterialDef* ma = nullptr;
    const MaterialDef* mb = nullptr;
    for (const MaterialDef& mat : scene_.materials) {
        if (mat.name == scene_.clumps[0].material) ma = &mat;
        if (mat.name == scene_.tools[0].material) mb = &mat;
    }
    return 1.0 / ((1 - ma->poissonRatio * ma->poissonRatio) / ma->youngsModulus +
                  (1 - mb->poissonRatio * mb->poissonRatio) / mb->youngsModulus);
}

/// Cohesion's Bond number at the scene's body mass: the pull k_c π R δ at the rest overlap of the
/// Hertz balance with the pull, 4/3 E* √R δ^{3/2} = W_c + k_c π R δ (docs/diagnose.md, "Cohesion";
/// solved by fixed-point iteration, which converges while the pull's slope is below the Hertz
/// spring's), over the weight per contact W_c; the others by their standard test.
Plausibility InclineProblem::plausibility(int c, const std::vector<ReportedValue>& values) const {
    const InclineCandidate& d = defs_[size_t(c)];
    if (d.info.cause != "cohesion") return standardPlausibility(d.info.cause, values);
    const double kc = values.front().value;
    const double r = scene_.clumps[0].spheres[0].radius;
    const double wc = sim_.sceneMass() * scene_.gravity.norm() / double(scene_.clumps[0].spheres.size());
    const double eStar = contactModulus();
    double delta = std::pow(3 * wc / (4 * eStar * std::sqrt(r)), 2.0 / 3.0);
    for (int k = 0; k < 200; ++k) delta = std::pow(3 * (wc + kc * kPi * r * delta) / (4 * eStar * std::sqrt(r)), 2.0 / 3.0);
    return cohesionPlausibility(kc * kPi * r * delta, wc, r);
}

std::vector<Candidate> InclineProblem::candidates(const Split& /*split*/) {
    const PairDef& bp = sim_.baselinePair();
    const double mu0 = bp.friction;
    const double kMax = cohesionScale();
    // Golden section to 1e-4 of the box; the curvature step at most a quarter of the box.
    auto axis = [](double lo, double hi, double step) {
        return SearchAxis{lo, hi, 1e-4 * (hi - lo), std::min(step, 0.25 * (hi - lo))};
    };
    auto add = [&](const char* cause, const char* key, const std::string& name, SearchAxis a,
                   std::function<InclineModel(double)> model) {
        defs_.push_back({Candidate{cause, {key}, {a}, true}, name, std::move(model)});
    };
    defs_.clear();
    add("friction_offset", "interactions[].friction", "friction", axis(0.5 * mu0, 1.5 * mu0, 2e-4),
        [](double u) { InclineModel x; x.friction = u; return x; });
    add("kinetic_friction", "interactions[].kinetic_friction: {coefficient, weakening_distance}", "kinetic_friction",
        axis(0.5 * mu0, mu0, 2e-4), [](double u) { InclineModel x; x.kineticFriction = u; return x; });
    defs_.back().holdsStaticFriction = true;
    add("cohesion", "interactions[].cohesion_energy_density", "cohesion_energy_density", axis(0.0, kMax, 1e-3 * kMax),
        [](double u) { InclineModel x; x.cohesionEnergyDensity = u; return x; });
    if (sim_.canRoll())
        add("rolling_resistance", "interactions[].rolling_friction", "rolling_friction",
            axis(0.0, 2.5 * bp.rollingFriction + 0.02, 2e-4), [](double u) { InclineModel x; x.rollingFriction = u; return x; });
    std::vector<Candidate> out;
    for (const InclineCandidate& d : defs_) out.push_back(d.info);
    return out;
}

std::vector<ReportedValue> InclineProblem::parameters(int c, const std::vector<double>& u,
                                                      const std::vector<double>& sigmaU) const {
    const InclineCandidate& d = defs_[size_t(c)];
    std::vector<ReportedValue> out{{d.name, u[0], true, sigmaU[0]}};
    if (d.holdsStaticFriction) out.push_back({"friction", sim_.baselinePair().friction, false, 0.0});
    return out;
}

KindReport InclineProblem::report(const DiagnosisResults& r) {
    KindReport k;
    k.head = head(r.verdict);
    const PairDef& bp = sim_.baselinePair();
    k.baseline["friction"] = bp.friction;
    k.baseline["kinetic_friction"] = bp.kineticFriction ? *bp.kineticFriction : bp.friction;
    k.baseline["rolling_friction"] = bp.rollingFriction;
    k.baseline["cohesion_energy_density"] = bp.cohesionEnergyDensity;
    if (!sim_.canRoll())
        k.afterCandidates["not_applicable"] = Json::array({std::string("rolling_resistance: the body is a clump of ") +
                                                           std::to_string(scene_.clumps[0].spheres.size()) +
                                                           " spheres and cannot roll; use a one-sphere body"});
    k.afterSplit["simulator"] = simulatorJson();
    k.plotData = plotData(r);
    return k;
}

Json InclineProblem::head(const Verdict& v) const {
    Json out = Json::object();
    out["kind"] = "incline";
    out["data_layout"] = slide_ ? "trial,t,s" : (m_.angleMass.empty() ? "trial,angle_deg" : "trial,angle_deg,sled_mass_kg");
    out["measurement"] = m_.file;
    out["scene"] = m_.scenePath;
    out["data"] = m_.dataPath;
    out["verdict"] = v.cause;
    out["verdict_reason"] = v.reason;
    out["residual_unit"] = slide_ ? "m" : "deg";
    const std::string unit = slide_ ? "m" : "deg";
    out["noise_" + unit] = sigma_;
    out["noise_estimated_" + unit] = noiseEstimate_;
    out["simulator_numerical_rms_" + unit] = numericalRms_;
    out["noise_source"] = noiseSource_;
    return out;
}

Json InclineProblem::simulatorJson() const {
    Json sm = Json::object();
    sm["step_s"] = step_;
    sm["scene_dt_s"] = scene_.time.dt;
    sm["start_angle_deg"] = sim_.startAngleDeg();
    sm["tilt_rate_deg_per_s"] = sim_.rateDegPerS();
    sm["slip_distance_m"] = sim_.slipDistance();
    sm["body_mass_kg"] = sim_.sceneMass();
    sm["body_can_roll"] = sim_.canRoll();
    Json ba = Json::array();
    for (const InclineRun& run : baseRuns_) ba.push_back(run.onsetAngleDeg);
    sm["baseline_onset_angle_deg"] = ba;
    return sm;
}

/// Every trial under the baseline and the extended model (fitted on training trials).
Json InclineProblem::plotData(const DiagnosisResults& r) const {
    Json trials = Json::array();
    for (size_t i = 0; i < cond_.size(); ++i) {
        const auto& base = static_cast<const TrialFit&>(*r.baseline[i]);
        const auto& ext = static_cast<const TrialFit&>(*r.extendedAll[i]);
        Json d = Json::object();
        d["id"] = seriesId(i);
        d["heldout"] = std::find(r.split.heldout.begin(), r.split.heldout.end(), i) != r.split.heldout.end();
        if (slide_) {
            d["t"] = numberArray(m_.series[i].t);
            d["s"] = numberArray(m_.series[i].z);
            d["time_offset_baseline"] = base.shift;
            d["time_offset_extended"] = ext.shift;
        } else {
            d["angle_deg"] = m_.angles[i].second;
            const double mass = masses_[size_t(cond_[i])];
            d["mass_kg"] = mass > 0 ? mass : sim_.sceneMass();
        }
        d["baseline"] = numberArray(base.model);
        d["extended"] = numberArray(ext.model);
        trials.push_back(d);
    }
    Json pd = Json::object();
    pd["trials"] = trials;
    pd["slide"] = slide_;
    pd["gravity"] = scene_.gravity.norm();
    return pd;
}

}  // namespace

const DiagnosisKind& inclineKind() {
    static const DiagnosisKind kind{
        "incline",
        "trials",
        "second differences",
        // Sliding on a lab plate: < 1 m; a tilt of up to 10 minutes.
        DataFormat{{{"trial", "angle_deg"}, {"trial", "angle_deg", "sled_mass_kg"}, {"trial", "t", "s"}}, 1.0, 600.0, true},
        [](const Measurement& m) { return std::make_unique<InclineProblem>(m); },
        nullptr,
        {{"data vs models", "diagnosis_incline.png"}, {"residuals", "diagnosis_residuals.png"}},
        {{"friction_offset", "cohesion",
          "onset angles at a second body mass (a sled loaded to about 2x or 0.5x its mass): cohesion raises tan(theta) "
          "by F_c/N, which falls as N^(-1/3), a friction offset raises it alike for every mass"},
         {"rolling_resistance", "cohesion",
          "onset angles at a second body mass (a denser sphere of the same size): cohesion's rise falls with the load, "
          "rolling resistance's tan(theta) = mu_r does not"},
         {"friction_offset", "rolling_resistance",
          "onset angles of a body that cannot roll (a three-sphere sled of the same materials): a friction offset "
          "moves its angle, rolling resistance does not"},
         {"friction_offset", "kinetic_friction",
          "the slide s(t) after the onset (trial,t,s at >= 250 fps): kinetic friction sets the acceleration "
          "g cos(theta) (mu_s - mu_k) at the onset, the static friction only the onset angle"},
         {"kinetic_friction", "cohesion",
          "onset angles at a second body mass, and the slide s(t): cohesion moves the onset with the load, kinetic "
          "friction the acceleration after it"}}};
    return kind;
}

}  // namespace rasp
