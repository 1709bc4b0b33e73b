#include "sandbox/diagnose/drop_diagnosis.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>

#include "contact_models/restitution_law.h"
#include "sandbox/core/errors.h"
#include "sandbox/diagnose/diagnosis_driver.h"
#include "sandbox/diagnose/diagnosis_report.h"
#include "sandbox/diagnose/drop_simulator.h"
#include "sandbox/diagnose/plausibility.h"
#include "sandbox/scene/scene.h"
#include "sandbox/stats/statistics.h"

namespace rasp {

namespace {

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

/// Fit of one model to one drop with the release height profiled out (chi2, sse [m²] over z, and x
/// if tracked).
struct DropFit : SeriesFit {
    double z0 = 0;               ///< profiled release height [m]
    DropTrajectory traj;
};

/// A candidate: the driver's description, the model for a search point u and the reported values.
struct DropCandidate {
    Candidate info;
    std::vector<std::string> names;                                         ///< of values(u)
    /// Upper end of each value's range: a value there is at its bound (Thornton's e_0 = u_0 / e_Th is
    /// capped at 1, where χ² is flat along u_0 and the curvature gives no σ).
    std::vector<double> upper;
    std::function<DropModel(const std::vector<double>&)> model;
    std::function<std::vector<double>(const std::vector<double>&)> values;  ///< u → reported values
    /// Further reported values from values(u) and σ(u) (none by default).
    std::function<std::vector<ReportedValue>(const std::vector<double>&, const std::vector<double>&)> extras;
};

class DropProblem final : public DiagnosisProblem {
public:
    explicit DropProblem(const Measurement& m);

    size_t seriesCount() const override { return drops_.size(); }
    std::string seriesId(size_t i) const override { return drops_[i].data->id; }
    double residualCount(size_t i) const override { return double(drops_[i].data->t.size()) * (m_.hasX ? 2 : 1); }
    double nuisanceCount(size_t /*i*/) const override { return m_.hasX ? 2 : 1; }  // release height (and x)
    Split split() const override;
    std::vector<Candidate> candidates(const Split& split) override;
    SeriesFits fit(const ModelPoint& model, const std::vector<size_t>& which) override;
    std::vector<ReportedValue> parameters(int c, const std::vector<double>& u,
                                          const std::vector<double>& sigmaU) const override;
    int threads() const override { return sim_.threads(); }
    KindReport report(const DiagnosisResults& r) override;
    Plausibility plausibility(int c, const std::vector<ReportedValue>& values) const override {
        return standardPlausibility(defs_[size_t(c)].info.cause, values);
    }

private:
    void prepareBaseline();
    std::vector<DropFit> fitAll(const std::vector<size_t>& which) const;
    DropFit fitOne(const Drop& d, int thread) const;
    Json plotData(const DiagnosisResults& r) const;

    const Measurement& m_;
    const Scene scene_;
    DropSimulator sim_;
    double noiseEstimate_ = 0;
    double sigma_ = 0;
    double numericalRms_ = 0;
    std::vector<Drop> drops_;
    std::vector<DropCandidate> defs_;
};

DropProblem::DropProblem(const Measurement& m) : m_(m), scene_(loadScene(m.scenePath)), sim_(scene_) {
    noiseEstimate_ = estimateNoiseFromSecondDifferences(m);
    sigma_ = m.noise ? *m.noise : noiseEstimate_;
    if (!(sigma_ > 0))
        throw InputError(m.file + ": noise_m is not given and cannot be estimated from the data (no three equally "
                         "spaced samples); add noise_m");
    const double g = std::abs(sim_.gravityZ());
    const double r = sim_.radius();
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
    prepareBaseline();
}

/// The noise weights of the baseline fits and the simulator's numerical uncertainty: the baseline again
/// with contacts at half the step; the error at the working step is ≈ 2× the change (first-order
/// convergence), added to the noise variance sample by sample.
void DropProblem::prepareBaseline() {
    sim_.setModel({});
    for (Drop& d : drops_) d.invVar.assign(d.data->t.size(), 1.0 / (sigma_ * sigma_));
    std::vector<size_t> all(drops_.size());
    std::iota(all.begin(), all.end(), size_t(0));
    const auto fits = fitAll(all);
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

Split DropProblem::split() const {
    std::vector<double> z0;
    for (const Drop& d : drops_) z0.push_back(d.z0Start);
    return splitByRank(z0, "drops ranked by release height; even ranks train, odd ranks are held out");
}

/// Fits of the current model (set with setModel) to the given drops, release heights profiled.
std::vector<DropFit> DropProblem::fitAll(const std::vector<size_t>& which) const {
    std::vector<DropFit> out(which.size());
    parallelFor(int(which.size()), sim_.threads(),
                [&](int i, int th) { out[size_t(i)] = fitOne(drops_[which[size_t(i)]], th); });
    return out;
}

DropFit DropProblem::fitOne(const Drop& d, int thread) const {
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

SeriesFits DropProblem::fit(const ModelPoint& model, const std::vector<size_t>& which) {
    sim_.setModel(model.candidate == ModelPoint::kBaseline ? DropModel{} : defs_[size_t(model.candidate)].model(model.u));
    SeriesFits out;
    for (DropFit& f : fitAll(which)) out.push_back(std::make_shared<DropFit>(std::move(f)));
    return out;
}

std::vector<Candidate> DropProblem::candidates(const Split& split) {
    const FluidDef air = scene_.fluid ? *scene_.fluid : FluidDef{kAirDensity, kAirViscosity, 1.0};
    auto axis = [](double lo, double hi, double step) { return SearchAxis{lo, hi, 1e-5 * (hi - lo), step}; };
    defs_.clear();
    defs_.push_back({{"restitution_offset", {"interactions[].restitution"}, {axis(0.05, 1.0, 0.003)}},
                     {"restitution"},
                     {1.0},
                     [](const std::vector<double>& u) { DropModel d; d.restitution = u[0]; return d; },
                     [](const std::vector<double>& u) { return std::vector<double>{u[0]}; },
                     nullptr});
    // Thornton's law is fitted in decorrelated coordinates: above v_y, e ≈ 1.185 e_0 (v_y/v)^{1/4}, so the
    // data at impact speeds ≫ v_y fix only the product e_0 v_y^{1/4} and (e_0, v_y) lie in a long curved
    // valley. u = (e at the training drops' mean first-impact speed v_ref, ln v_y) is nearly axis-aligned:
    // e_0 = u_0 / e_Th(v_ref; v_y), capped at 1.
    double vRef = 0;
    for (size_t i : split.train)
        vRef += std::sqrt(2 * std::abs(sim_.gravityZ()) * std::max(drops_[i].z0Start - sim_.radius(), 1e-6));
    vRef /= double(std::max<size_t>(split.train.size(), 1));
    auto thorntonE0 = [vRef](const std::vector<double>& u) {
        return std::min(1.0, u[0] / thorntonRestitution(vRef, std::exp(u[1])));
    };
    defs_.push_back({{"velocity_dependent_restitution",
                      {"interactions[].restitution", "interactions[].restitution_model: {law: thornton, yield_velocity}"},
                      {axis(0.05, 1.0, 0.003), axis(std::log(1e-4), std::log(3.0), 0.03)}},
                     {"restitution", "yield_velocity"},
                     {1.0, 3.0},
                     [thorntonE0](const std::vector<double>& u) {
                         DropModel d;
                         d.restitution = thorntonE0(u);
                         d.yieldVelocity = std::exp(u[1]);
                         return d;
                     },
                     [thorntonE0](const std::vector<double>& u) { return std::vector<double>{thorntonE0(u), std::exp(u[1])}; },
                     [vRef](const std::vector<double>& val, const std::vector<double>& sigU) {
                         // The combination the data fix best (see the search coordinates above): e at
                         // v_ref (u_0 itself when e_0 is below its cap of 1; the realised value in any case).
                         const double eRef = val[0] * thorntonRestitution(vRef, val[1]);
                         const bool capped = val[0] >= 1.0;
                         return std::vector<ReportedValue>{
                             {"restitution_at_reference_speed", eRef, true, capped ? std::nan("") : sigU[0], capped},
                             {"reference_speed", vRef, false, 0.0}};
                     }});
    defs_.push_back({{"air_drag", {"fluid: {density, viscosity, drag_coefficient_scale}"},
                      {axis(std::log(0.02), std::log(50.0), 0.02)}},
                     {"drag_coefficient_scale"},
                     {50.0},
                     [air](const std::vector<double>& u) {
                         DropModel d;
                         FluidDef f = air;
                         f.dragCoefficientScale = air.dragCoefficientScale * std::exp(u[0]);
                         d.fluid = f;
                         return d;
                     },
                     [](const std::vector<double>& u) { return std::vector<double>{std::exp(u[0])}; },
                     [air](const std::vector<double>&, const std::vector<double>&) {
                         return std::vector<ReportedValue>{{"fluid_density", air.density, false, 0.0},
                                                           {"fluid_viscosity", air.viscosity, false, 0.0}};
                     }});
    std::vector<Candidate> out;
    for (const DropCandidate& d : defs_) out.push_back(d.info);
    return out;
}

std::vector<ReportedValue> DropProblem::parameters(int c, const std::vector<double>& u,
                                                   const std::vector<double>& sigmaU) const {
    const DropCandidate& d = defs_[size_t(c)];
    const std::vector<double> val = d.values(u);
    // σ of each reported value from the σ of every search coordinate through the Jacobian of u → value
    // (forward differences; correlations between the coordinates are neglected: the search coordinates
    // are chosen to be nearly independent).
    std::vector<double> sig(val.size(), 0.0);
    for (size_t j = 0; j < u.size(); ++j) {
        std::vector<double> up = u;
        up[j] += 1e-6;
        const std::vector<double> vj = d.values(up);
        for (size_t i = 0; i < val.size(); ++i) sig[i] += std::pow((vj[i] - val[i]) / 1e-6 * sigmaU[j], 2);
    }
    std::vector<ReportedValue> out;
    for (size_t i = 0; i < val.size(); ++i)
        out.push_back({d.names[i], val[i], true, std::sqrt(sig[i]), val[i] >= d.upper[i]});
    if (d.extras)
        for (ReportedValue& v : d.extras(val, sigmaU)) out.push_back(std::move(v));
    return out;
}

KindReport DropProblem::report(const DiagnosisResults& r) {
    KindReport k;
    k.head = diagnosisHeader(m_, r.verdict, sigma_, noiseEstimate_, "second differences");
    k.head["simulator_numerical_rms_m"] = numericalRms_;
    k.plotData = plotData(r);
    return k;
}

/// Every drop under the baseline and the extended model (fitted on training), and the restitution
/// laws e(v) of the baseline and of the restitution candidates, for the e-vs-speed plot.
Json DropProblem::plotData(const DiagnosisResults& r) const {
    Json pd = Json::object();
    Json drops = Json::array();
    for (size_t i = 0; i < drops_.size(); ++i) {
        const MeasuredSeries& s = *drops_[i].data;
        const auto& base = static_cast<const DropFit&>(*r.baseline[i]);
        const auto& ext = static_cast<const DropFit&>(*r.extendedAll[i]);
        Json d = Json::object();
        d["id"] = s.id;
        d["heldout"] = std::find(r.split.heldout.begin(), r.split.heldout.end(), i) != r.split.heldout.end();
        d["t"] = numberArray(s.t);
        d["z"] = numberArray(s.z);
        d["z_baseline"] = numberArray(base.traj.z);
        d["z_extended"] = numberArray(ext.traj.z);
        d["impact_speeds_baseline"] = numberArray(base.traj.impactSpeeds);
        drops.push_back(d);
    }
    pd["drops"] = drops;
    pd["radius"] = sim_.radius();
    pd["gravity"] = std::abs(sim_.gravityZ());
    std::vector<double> vs;
    for (int k = 0; k <= 60; ++k) vs.push_back(0.05 + 1.95 * k / 60.0);
    pd["law_speeds"] = numberArray(vs);
    auto law = [](const std::string& cause, const std::vector<double>& e) {
        Json l = Json::object();
        l["cause"] = cause;
        l["e"] = numberArray(e);
        return l;
    };
    Json laws = Json::array();
    laws.push_back(law("baseline", std::vector<double>(vs.size(), sim_.baselineRestitution())));
    for (size_t c = 0; c < defs_.size(); ++c) {
        const DropModel dm = defs_[c].model(r.fitted[c].best.u);
        if (!dm.restitution) continue;  // air_drag: the baseline's law
        std::vector<double> es;
        for (double v : vs) es.push_back(*dm.restitution * (dm.yieldVelocity ? thorntonRestitution(v, *dm.yieldVelocity) : 1.0));
        laws.push_back(law(defs_[c].info.cause, es));
    }
    pd["laws"] = laws;
    return pd;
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

const DiagnosisKind& dropTestKind() {
    static const DiagnosisKind kind{
        "drop_test",
        "drops",
        "second differences",
        // A bench-top drop: < 5 m, < 10 s.
        DataFormat{{{"drop", "t", "x", "z"}, {"drop", "t", "z"}}, 5.0, 10.0, false},
        [](const Measurement& m) { return std::make_unique<DropProblem>(m); },
        nullptr,
        {{"data vs models", "diagnosis_tracks.png"},
         {"residuals", "diagnosis_residuals.png"},
         {"restitution vs impact speed", "diagnosis_restitution.png"}},
        {{"restitution_offset", "velocity_dependent_restitution",
          "drops from several release heights spanning the impact speeds around the fitted yield velocity: Thornton's "
          "e falls as v^-1/4 above v_y, a constant offset does not"},
         {"restitution_offset", "air_drag",
          "the fall before the first impact from a taller release (or at a higher camera rate): drag slows the flight "
          "before any contact, restitution acts only at impacts"},
         {"velocity_dependent_restitution", "air_drag",
          "the fall before the first impact from a taller release: drag slows the flight before any contact, a "
          "restitution law acts only at impacts"}}};
    return kind;
}

}  // namespace rasp
