// `sandbox diagnose` kind oblique_impact: single spheres striking a plate at incidence θ (from the plate
// normal) and speed V, their rebound ratios, angles and spin (trial,incidence_deg,...) against the baseline
// scene run in-process (oblique_simulator.h), with the candidate causes friction_offset,
// restitution_offset, tangential_stiffness and rolling_resistance, judged by the shared method of
// diagnosis_driver.h. What each quantity identifies and the published case: docs/diagnose.md.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>

#include "sandbox/core/errors.h"
#include "sandbox/diagnose/diagnosis_driver.h"
#include "sandbox/diagnose/oblique_simulator.h"
#include "sandbox/diagnose/plausibility.h"
#include "sandbox/scene/scene.h"

namespace rasp {

namespace {

/// The quantities a trial can report, in the CSV's names (DataFormat::optionalColumns order).
const std::vector<std::string>& quantityNames() {
    static const std::vector<std::string> q = {"vt_ratio", "vn_ratio", "rebound_angle_deg", "contact_rebound_angle_deg",
                                               "spin_rad_s"};
    return q;
}

double quantity(const ObliqueRebound& r, const std::string& name) {
    if (name == "vt_ratio") return r.vtRatio;
    if (name == "vn_ratio") return r.vnRatio;
    if (name == "rebound_angle_deg") return r.reboundAngleDeg;
    if (name == "contact_rebound_angle_deg") return r.contactReboundAngleDeg;
    return r.spin;
}

/// Residuals of one model on one trial, in units of each column's σ (the columns have different units).
struct TrialFit : SeriesFit {
    std::vector<double> model;   ///< model value per measured column (NaN where the trial has none)
};

struct ObliqueCandidate {
    Candidate info;
    std::string name;            ///< reported parameter (its pair key)
    std::function<ObliqueModel(double)> model;
};

class ObliqueProblem final : public DiagnosisProblem {
public:
    explicit ObliqueProblem(const Measurement& m);

    size_t seriesCount() const override { return m_.rows.size(); }
    std::string seriesId(size_t i) const override { return m_.rows[i].id; }
    double residualCount(size_t i) const override;
    double nuisanceCount(size_t /*i*/) const override { return 0.0; }
    Split split() const override;
    std::vector<Candidate> candidates(const Split& split) override;
    SeriesFits fit(const ModelPoint& model, const std::vector<size_t>& which) override;
    std::vector<ReportedValue> parameters(int c, const std::vector<double>& u,
                                          const std::vector<double>& sigmaU) const override;
    int threads() const override { return threads_; }
    KindReport report(const DiagnosisResults& r) override;
    Plausibility plausibility(int c, const std::vector<ReportedValue>& values) const override {
        return standardPlausibility(defs_[size_t(c)].info.cause, values);
    }

private:
    std::vector<ObliqueRebound> runAll(const ObliqueModel& model, const std::vector<size_t>& which, int refine) const;
    void checkData() const;
    Json plotData(const DiagnosisResults& r) const;

    const Measurement& m_;
    const Scene scene_;
    int threads_ = 1;
    const ObliqueSimulator sim_;
    std::vector<std::vector<double>> numVar_;  ///< per trial and column: (2 × the dt/2 change)² [unit²]
    double numericalRmsSigma_ = 0;             ///< rms of the numerical error in units of σ
    std::vector<ObliqueCandidate> defs_;
};

ObliqueProblem::ObliqueProblem(const Measurement& m)
    : m_(m), scene_(loadScene(m.scenePath)), threads_(std::max(1, omp_get_max_threads())), sim_(scene_, threads_) {
    checkData();
    // The simulator's numerical error: the baseline again at half the step; the rebound converges to
    // first order in dt (the dashpot's onset), so the error at dt is ≈ 2× the change (as drop_test).
    std::vector<size_t> all(m_.rows.size());
    for (size_t i = 0; i < all.size(); ++i) all[i] = i;
    const auto coarse = runAll({}, all, 1), fine = runAll({}, all, 2);
    numVar_.assign(all.size(), std::vector<double>(m_.rowColumns.size(), 0.0));
    double s2 = 0, cnt = 0;
    for (size_t i = 0; i < all.size(); ++i)
        for (size_t c = 0; c < m_.rowColumns.size(); ++c) {
            if (std::isnan(m_.rows[i].values[c])) continue;
            const std::string& q = m_.rowColumns[c];
            const double e = 2 * (quantity(coarse[i], q) - quantity(fine[i], q));
            numVar_[i][c] = e * e;
            s2 += e * e / (m_.columnNoise.at(q) * m_.columnNoise.at(q));
            cnt += 1;
        }
    numericalRmsSigma_ = std::sqrt(s2 / std::max(cnt, 1.0));
}

/// Data that no oblique impact can give: v_t'/v_t at normal incidence (v_t = 0).
void ObliqueProblem::checkData() const {
    for (size_t c = 0; c < m_.rowColumns.size(); ++c) {
        if (m_.rowColumns[c] != "vt_ratio") continue;
        for (const MeasuredRow& r : m_.rows)
            if (!std::isnan(r.values[c]) && r.key == 0)
                throw InputError(m_.dataPath + ":" + std::to_string(r.line) + " (trial " + r.id +
                                 "), column vt_ratio: undefined at incidence 0 (no incoming tangential velocity); leave "
                                 "it empty there");
    }
}

double ObliqueProblem::residualCount(size_t i) const {
    double n = 0;
    for (double v : m_.rows[i].values) n += std::isnan(v) ? 0 : 1;
    return n;
}

/// Trials grouped by which columns they measured (a digitised figure each), ranked by incidence within
/// the group, even ranks train and odd are held out: both halves span every quantity's incidences.
Split ObliqueProblem::split() const {
    std::vector<std::vector<bool>> groups;
    std::vector<std::vector<size_t>> members;
    for (size_t i = 0; i < m_.rows.size(); ++i) {
        std::vector<bool> g;
        for (double v : m_.rows[i].values) g.push_back(!std::isnan(v));
        auto it = std::find(groups.begin(), groups.end(), g);
        if (it == groups.end()) { groups.push_back(g); members.push_back({i}); }
        else members[size_t(it - groups.begin())].push_back(i);
    }
    Split s;
    for (auto& idx : members) {
        std::stable_sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return m_.rows[a].key < m_.rows[b].key; });
        for (size_t r = 0; r < idx.size(); ++r) (r % 2 == 0 ? s.train : s.heldout).push_back(idx[r]);
    }
    std::sort(s.train.begin(), s.train.end());
    std::sort(s.heldout.begin(), s.heldout.end());
    s.rule = "trials grouped by the columns they measured, ranked by incidence within each group; even ranks train, "
             "odd ranks are held out";
    return s;
}

std::vector<Candidate> ObliqueProblem::candidates(const Split& /*split*/) {
    const PairDef& bp = sim_.baselinePair();
    auto axis = [](double lo, double hi, double step) { return SearchAxis{lo, hi, 1e-4 * (hi - lo), step}; };
    auto add = [&](const char* cause, const char* key, const char* name, SearchAxis a, std::function<ObliqueModel(double)> f) {
        defs_.push_back({Candidate{cause, {key}, {a}, true}, name, std::move(f)});
    };
    defs_.clear();
    // Boxes: friction and μ_r from 0 to well above any dry pair (plausibility.h); e as drop_test; κ the
    // scene key's range.
    add("friction_offset", "interactions[].friction", "friction", axis(0.0, std::max(1.0, 3 * bp.friction), 1e-3),
        [](double u) { ObliqueModel x; x.friction = u; return x; });
    add("restitution_offset", "interactions[].restitution", "restitution", axis(0.05, 1.0, 1e-3),
        [](double u) { ObliqueModel x; x.restitution = u; return x; });
    add("tangential_stiffness", "interactions[].tangential_stiffness_ratio", "tangential_stiffness_ratio",
        axis(0.1, 2.0, 5e-3), [](double u) { ObliqueModel x; x.tangentialStiffnessRatio = u; return x; });
    add("rolling_resistance", "interactions[].rolling_friction", "rolling_friction", axis(0.0, 0.1, 2e-4),
        [](double u) { ObliqueModel x; x.rollingFriction = u; return x; });
    std::vector<Candidate> out;
    for (const ObliqueCandidate& d : defs_) out.push_back(d.info);
    return out;
}

std::vector<ObliqueRebound> ObliqueProblem::runAll(const ObliqueModel& model, const std::vector<size_t>& which,
                                                   int refine) const {
    std::vector<ObliqueRebound> out(which.size());
    const PairCoeffs c = sim_.coefficients(model);
    parallelFor(int(which.size()), sim_.slots(), [&](int k, int slot) {
        out[size_t(k)] = sim_.run(m_.rows[which[size_t(k)]].key, *m_.impactSpeed, c, refine, slot);
    });
    return out;
}

SeriesFits ObliqueProblem::fit(const ModelPoint& mp, const std::vector<size_t>& which) {
    const ObliqueModel model = mp.candidate == ModelPoint::kBaseline ? ObliqueModel{} : defs_[size_t(mp.candidate)].model(mp.u[0]);
    const std::vector<ObliqueRebound> runs = runAll(model, which, 1);
    SeriesFits out;
    for (size_t k = 0; k < which.size(); ++k) {
        const MeasuredRow& row = m_.rows[which[k]];
        auto f = std::make_shared<TrialFit>();
        for (size_t c = 0; c < m_.rowColumns.size(); ++c) {
            const double mv = quantity(runs[k], m_.rowColumns[c]);
            f->model.push_back(std::isnan(row.values[c]) ? std::numeric_limits<double>::quiet_NaN() : mv);
            if (std::isnan(row.values[c])) continue;
            const double sigma = m_.columnNoise.at(m_.rowColumns[c]);
            const double r = row.values[c] - mv;
            f->chi2 += r * r / (sigma * sigma + numVar_[which[k]][c]);
            f->sse += (r / sigma) * (r / sigma);  // in units of σ: the columns have different units
            f->n += 1;
        }
        out.push_back(f);
    }
    return out;
}

std::vector<ReportedValue> ObliqueProblem::parameters(int c, const std::vector<double>& u,
                                                      const std::vector<double>& sigmaU) const {
    return {{defs_[size_t(c)].name, u[0], true, sigmaU[0]}};
}

KindReport ObliqueProblem::report(const DiagnosisResults& r) {
    KindReport k;
    Json& h = k.head;
    h["kind"] = "oblique_impact";
    h["measurement"] = m_.file;
    h["scene"] = m_.scenePath;
    h["data"] = m_.dataPath;
    h["verdict"] = r.verdict.cause;
    h["verdict_reason"] = r.verdict.reason;
    h["residual_unit"] = "sigma";
    h["impact_speed_m_s"] = *m_.impactSpeed;
    Json noise = Json::object();
    for (const auto& [c, s] : m_.columnNoise) noise[c] = s;
    h["noise"] = noise;
    h["noise_source"] = "stated (noise: per column)";
    h["simulator_numerical_rms_sigma"] = numericalRmsSigma_;
    const PairDef& bp = sim_.baselinePair();
    k.baseline["friction"] = bp.friction;
    k.baseline["restitution"] = bp.restitution;
    k.baseline["rolling_friction"] = bp.rollingFriction;
    k.baseline["tangential_stiffness_ratio"] = bp.tangentialStiffnessRatio;  // 0: Mindlin's, from the materials
    Json sm = Json::object();
    sm["scene_dt_s"] = scene_.time.dt;
    sm["sphere_radius_m"] = sim_.radius();
    sm["sphere_mass_kg"] = sim_.mass();
    sm["gravity_during_contact"] = "off (contact of microseconds; docs/diagnose.md)";
    k.afterSplit["simulator"] = sm;
    k.plotData = plotData(r);
    return k;
}

Json ObliqueProblem::plotData(const DiagnosisResults& r) const {
    Json trials = Json::array();
    for (size_t i = 0; i < m_.rows.size(); ++i) {
        const auto& base = static_cast<const TrialFit&>(*r.baseline[i]);
        const auto& ext = static_cast<const TrialFit&>(*r.extendedAll[i]);
        Json d = Json::object();
        d["id"] = m_.rows[i].id;
        d["incidence_deg"] = m_.rows[i].key;
        d["heldout"] = std::find(r.split.heldout.begin(), r.split.heldout.end(), i) != r.split.heldout.end();
        Json data = Json::object(), b = Json::object(), e = Json::object();
        for (size_t c = 0; c < m_.rowColumns.size(); ++c) {
            if (std::isnan(m_.rows[i].values[c])) continue;
            data[m_.rowColumns[c]] = m_.rows[i].values[c];
            b[m_.rowColumns[c]] = base.model[c];
            e[m_.rowColumns[c]] = ext.model[c];
        }
        d["data"] = data;
        d["baseline"] = b;
        d["extended"] = e;
        trials.push_back(d);
    }
    Json pd = Json::object();
    pd["trials"] = trials;
    Json cols = Json::array();
    for (const std::string& c : m_.rowColumns) cols.push_back(c);
    pd["columns"] = cols;
    return pd;
}

}  // namespace

const DiagnosisKind& obliqueImpactKind() {
    static const DiagnosisKind kind{
        "oblique_impact",
        "trials",
        "(none: the noise of each column is stated)",
        DataFormat{{{"trial", "incidence_deg"}},
                   1e300,
                   1e300,
                   false,
                   quantityNames(),
                   0.0,
                   90.0,
                   // |v_t'/v_t| ≤ 1.5 (a reversal of the tangential velocity reaches −0.5 at most, Maw et al.
                   // 1976), v_n'/v_n ≤ 1.5 (≤ 1 for a passive impact), angles within ±90°, spin unbounded.
                   {1.5, 1.5, 90.0, 90.0, 0.0}},
        [](const Measurement& m) { return std::make_unique<ObliqueProblem>(m); },
        nullptr,
        {{"rebound quantities vs incidence", "diagnosis_oblique.png"}},
        {{"friction_offset", "tangential_stiffness",
          "v_t'/v_t or the rebound angle above the sliding limit tan(theta) > 7/2 mu (1 + e) (about 33 deg for mu = "
          "0.09): there v_t'/v_t = 1 - mu (1 + e)/tan(theta) depends on mu alone, the tangential stiffness only below it"},
         {"friction_offset", "restitution_offset",
          "the normal ratio v_n'/v_n (vn_ratio) at a few incidences: restitution sets it, friction does not"},
         {"friction_offset", "rolling_resistance",
          "the spin at incidences above the sliding limit: friction sets the spin there as mu (1 + e) v_n / (2/5 r), "
          "rolling resistance lowers it without changing v_t'/v_t"},
         {"restitution_offset", "tangential_stiffness", "v_n'/v_n at normal incidence: restitution alone sets it"},
         {"restitution_offset", "rolling_resistance", "v_n'/v_n at normal incidence: restitution alone sets it"},
         {"tangential_stiffness", "rolling_resistance",
          "the contact-point rebound angle below 20 deg: the tangential compliance reverses it (Maw et al. 1976), "
          "rolling resistance does not"}}};
    return kind;
}

}  // namespace rasp
