// `sandbox diagnose` kind flow_tracks: tracked flight segments (track,t,x,y,z or track,t,x,z) of
// particles after they left the cutters, against the baseline scene's particle flown through
// Simulation (flight_simulator.h), with the candidate cause air_drag, judged by the shared method of
// diagnosis_driver.h. Method and equations: docs/diagnose.md, section "Kind flow_tracks".
#include "sandbox/diagnose/flow_diagnosis.h"

#include <omp.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>

#include "sandbox/core/errors.h"
#include "sandbox/diagnose/diagnosis_driver.h"
#include "sandbox/diagnose/diagnosis_report.h"
#include "sandbox/diagnose/flight_simulator.h"
#include "sandbox/diagnose/plausibility.h"
#include "sandbox/engine/fluid_drag.h"
#include "sandbox/scene/scene.h"
#include "sandbox/stats/statistics.h"

namespace rasp {

namespace {

/// Still air at 20 °C, 1 atm (CRC Handbook): the fluid of the air_drag candidate when the scene has none
/// (the same values as the drop_test kind).
constexpr double kAirDensity = 1.204;      // [kg/m³]
constexpr double kAirViscosity = 1.81e-5;  // [Pa·s]
constexpr double kPlanarTol = 1e-9;        ///< points within this of one plane were mapped onto it [m]
constexpr int kMaxGaussNewton = 8;

/// What the data measure: the coordinates q_a = P·e_a along `axes`; for one camera's plane also the
/// plane (normal, offset), on which every flight starts with no velocity along the normal.
struct Observation {
    std::vector<Vec3> axes;
    std::vector<std::string> names;  ///< column names of the axes, for the plots
    Vec3 normal = Vec3::Zero();
    double offset = 0;
    std::string description;
};

Observation observation(const Measurement& m, const Vec3& gravity) {
    Observation o;
    if (!m.hasY) {
        o.axes = {Vec3::UnitX(), Vec3::UnitZ()};
        o.names = {"x", "z"};
        o.normal = Vec3::UnitY();
        o.description = "x and z (one camera's plane; y not measured, flights taken to lie in a plane y = const)";
        return o;
    }
    // Points that lie on one plane to 1e-9 m were mapped onto it by a single-camera tracker (sandbox
    // track writes track,t,x,y,z on its measurement plane): only two coordinates are measured.
    Vec3 c = Vec3::Zero();
    double n = 0;
    for (const MeasuredSeries& s : m.series)
        for (size_t k = 0; k < s.t.size(); ++k) { c += Vec3(s.x[k], s.y[k], s.z[k]); n += 1; }
    c /= n;
    Mat3 cov = Mat3::Zero();
    for (const MeasuredSeries& s : m.series)
        for (size_t k = 0; k < s.t.size(); ++k) {
            const Vec3 d = Vec3(s.x[k], s.y[k], s.z[k]) - c;
            cov += d * d.transpose();
        }
    Eigen::SelfAdjointEigenSolver<Mat3> eig(cov);
    const Vec3 nrm = eig.eigenvectors().col(0).normalized();
    double dev = 0;
    for (const MeasuredSeries& s : m.series)
        for (size_t k = 0; k < s.t.size(); ++k) dev = std::max(dev, std::abs((Vec3(s.x[k], s.y[k], s.z[k]) - c).dot(nrm)));
    if (dev > kPlanarTol) {
        o.axes = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
        o.names = {"x", "y", "z"};
        o.description = "x, y and z (3-D tracks)";
        return o;
    }
    if (gravity.norm() == 0 || std::abs(nrm.dot(gravity.normalized())) > 1e-6)
        throw InputError(m.dataPath + ": every track lies on one plane (normal " + std::to_string(nrm.x()) + ", " +
                         std::to_string(nrm.y()) + ", " + std::to_string(nrm.z()) +
                         "), a single camera's measurement plane, and it is not vertical (gravity is not in it): the "
                         "flight out of that plane is not measured; diagnose flow_tracks needs a side view (a "
                         "vertical plane) or 3-D tracks");
    const Vec3 up = -gravity.normalized();
    Vec3 e1 = up.cross(nrm).normalized();
    if (e1.dot(Vec3::UnitX()) + 1e-3 * e1.dot(Vec3::UnitY()) < 0) e1 = -e1;  // the most x-like direction
    o.axes = {e1, up};
    o.names = {"horizontal", "up"};
    o.normal = nrm;
    o.offset = c.dot(nrm);
    o.description = "two in-plane coordinates (all points lie on one vertical plane: a single camera's "
                    "measurement plane; flights taken to stay in it)";
    return o;
}

/// One track prepared for fitting: times from its first sample, measured coordinates.
struct Track {
    const MeasuredSeries* data = nullptr;
    std::vector<double> tau;                ///< t − t_first [s]
    std::vector<std::vector<double>> q;     ///< q[a][k] = P_k · e_a [m]
    std::vector<double> p0, u0;             ///< model-free start: quadratic fit per coordinate at τ = 0
    double speed0 = 0;                      ///< |u0| [m/s] (ranks the split)
};

/// A track fitted by one model with its initial position and velocity profiled out (chi2, sse [m²]).
struct TrackFit : SeriesFit {
    std::vector<double> p, u;               ///< start position [m] and velocity [m/s] along the axes
    std::vector<std::vector<double>> pred;  ///< pred[a][k] [m]
    int iterations = 0;
};

/// Least-squares quadratic q ≈ c0 + c1 τ + c2 τ² (τ scaled to [0, 1] for conditioning).
void quadraticFit(const std::vector<double>& tau, const std::vector<double>& q, double& c0, double& c1) {
    const double T = std::max(tau.back(), 1e-12);
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    for (size_t k = 0; k < tau.size(); ++k) {
        const double s = tau[k] / T;
        const Eigen::Vector3d phi(1, s, s * s);
        A += phi * phi.transpose();
        b += phi * q[k];
    }
    const Eigen::Vector3d c = A.ldlt().solve(b);
    c0 = c(0);
    c1 = c(1) / T;
}

Json vecJson(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }

class FlowProblem final : public DiagnosisProblem {
public:
    explicit FlowProblem(const Measurement& m);

    size_t seriesCount() const override { return tracks_.size(); }
    std::string seriesId(size_t i) const override { return tracks_[i].data->id; }
    double residualCount(size_t i) const override { return double(tracks_[i].tau.size() * dims()); }
    /// The start position and velocity along the measured axes, fitted for every model separately.
    double nuisanceCount(size_t /*i*/) const override { return double(2 * dims()); }
    Split split() const override;
    std::vector<Candidate> candidates(const Split& split) override;
    SeriesFits fit(const ModelPoint& model, const std::vector<size_t>& which) override;
    std::vector<ReportedValue> parameters(int c, const std::vector<double>& u,
                                          const std::vector<double>& sigmaU) const override;
    int threads() const override { return threads_; }
    KindReport report(const DiagnosisResults& r) override;
    Plausibility plausibility(int /*c*/, const std::vector<ReportedValue>& values) const override {
        return standardPlausibility("air_drag", values);
    }

private:
    size_t dims() const { return obs_.axes.size(); }
    FluidDef airModel(double u) const;
    FlightStart start(const std::vector<double>& p, const std::vector<double>& u) const;
    std::vector<TrackFit> fitAll(const std::vector<size_t>& which) const;
    bool gaussNewtonUpdate(TrackFit& f, const Track& tr, const std::vector<std::vector<Vec3>>& flown, size_t first,
                           double delta) const;
    void finalFlights(std::vector<TrackFit>& fits, const std::vector<size_t>& which) const;
    double stepErrorRms(const std::vector<size_t>& which, const std::vector<TrackFit>& fits);
    Json head(const DiagnosisResults& r);
    Json plotData(const DiagnosisResults& r) const;

    const Measurement& m_;
    const Scene scene_;
    FlightSimulator sim_;   // setStep in stepErrorRms, setFluid per model: the problem drives it
    double noiseEstimate_ = 0, sigma_ = 0;
    int threads_ = 1;
    Observation obs_;
    FluidDef air_;
    std::vector<Track> tracks_;
};

/// Units guard: the acceleration along gravity of a free flight is ≈ −g (drag changes it by a fraction),
/// so the median over tracks of a free quadratic fit's 2c along "up" must be within [0.3, 3] of |g|.
/// Positions in millimetres give ≈ 1000 g, times in milliseconds ≈ 1e-6 g, both ≈ 1e-3 g: sizes the
/// plain range checks of measurement.cpp (20 m, 60 s) let through for a flight of a few centimetres.
void checkTrackUnits(const Measurement& m, const Vec3& gravity) {
    const double g = gravity.norm();
    if (!(g > 0)) return;
    const Vec3 up = -gravity / g;
    std::vector<double> acc;
    const MeasuredSeries* example = nullptr;
    for (const MeasuredSeries& s : m.series) {
        if (s.t.size() < 5) continue;
        Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
        Eigen::Vector3d b = Eigen::Vector3d::Zero();
        const double T = std::max(s.t.back() - s.t.front(), 1e-300);
        for (size_t k = 0; k < s.t.size(); ++k) {
            const double x = (s.t[k] - s.t.front()) / T;  // scaled for conditioning
            const Eigen::Vector3d row(1, x, x * x);
            A += row * row.transpose();
            b += row * Vec3(s.x[k], s.y[k], s.z[k]).dot(up);
        }
        const Eigen::Vector3d c = A.ldlt().solve(b);
        acc.push_back(2 * c[2] / (T * T));
        if (!example) example = &s;
    }
    if (acc.empty()) return;
    std::nth_element(acc.begin(), acc.begin() + long(acc.size() / 2), acc.end());
    const double a = -acc[acc.size() / 2];  // downward acceleration
    if (a >= 0.3 * g && a <= 3 * g) return;
    const double ratio = a / g;
    std::string hint = " (the file must be in SI units, m and s)";
    if (ratio > 300 && ratio < 3000) hint = " (positions in millimetres? that gives ~1000 g; the file must be in SI units, m)";
    else if (ratio > 3e-7 && ratio < 3e-6) hint = " (times in milliseconds? that gives ~1e-6 g; the file must be in SI units, s)";
    else if (ratio > 3e-4 && ratio < 3e-3) hint = " (millimetres and milliseconds? that gives ~1e-3 g; the file must be in SI units)";
    char b[400];
    std::snprintf(b, sizeof b,
                  ": columns t and x,y,z: the flights' downward acceleration (median over %zu tracks of a quadratic fit "
                  "along gravity, e.g. track %s from line %d) is %.4g m/s^2, expected about the scene's |g| = %.4g m/s^2 "
                  "(0.3 to 3 times it with drag)",
                  acc.size(), example->id.c_str(), example->line.front(), a, g);
    throw InputError(m.dataPath + b + hint);
}

FlowProblem::FlowProblem(const Measurement& m)
    : m_(m), scene_(loadScene(m.scenePath)), sim_(scene_), noiseEstimate_(estimateNoiseFromThirdDifferences(m)),
      sigma_(m.noise ? *m.noise : noiseEstimate_), threads_(std::max(1, omp_get_max_threads())),
      air_(scene_.fluid ? *scene_.fluid : FluidDef{kAirDensity, kAirViscosity, 1.0}) {
    if (!(sigma_ > 0))
        throw InputError(m.file + ": noise_m is not given and cannot be estimated from the data (no four equally "
                         "spaced samples); add noise_m");
    checkTrackUnits(m, sim_.gravity());
    obs_ = observation(m, sim_.gravity());
    const size_t d = dims();
    for (const MeasuredSeries& s : m.series) {
        Track tr;
        tr.data = &s;
        for (double t : s.t) tr.tau.push_back(t - s.t.front());
        tr.q.assign(d, {});
        for (size_t k = 0; k < s.t.size(); ++k) {
            const Vec3 P(s.x[k], m.hasY ? s.y[k] : 0.0, s.z[k]);
            for (size_t a = 0; a < d; ++a) tr.q[a].push_back(P.dot(obs_.axes[a]));
        }
        tr.p0.assign(d, 0);
        tr.u0.assign(d, 0);
        double s2 = 0;
        for (size_t a = 0; a < d; ++a) {
            quadraticFit(tr.tau, tr.q[a], tr.p0[a], tr.u0[a]);
            s2 += tr.u0[a] * tr.u0[a];
        }
        tr.speed0 = std::sqrt(s2);
        if (tr.tau.size() * d <= 2 * d)
            throw InputError(m.dataPath + ": track " + s.id + " (line " + std::to_string(s.line.front()) + ") has " +
                             std::to_string(tr.tau.size()) + " samples; its start position and velocity (" +
                             std::to_string(2 * d) + " numbers) leave nothing to judge a model by: at least 3 needed");
        tracks_.push_back(std::move(tr));
    }
}

/// C_d scale of still air (or of the scene's fluid) on a log axis: scale = e^u.
FluidDef FlowProblem::airModel(double u) const {
    FluidDef f = air_;
    f.dragCoefficientScale = air_.dragCoefficientScale * std::exp(u);
    return f;
}

FlightStart FlowProblem::start(const std::vector<double>& p, const std::vector<double>& u) const {
    FlightStart s;
    s.x0 = obs_.offset * obs_.normal;
    for (size_t a = 0; a < p.size(); ++a) {
        s.x0 += p[a] * obs_.axes[a];
        s.v0 += u[a] * obs_.axes[a];
    }
    return s;
}

/// Fits of the simulator's current fluid to the given tracks: Gauss–Newton on the start position
/// (exactly linear: the motion does not depend on where it starts) and velocity (Jacobian by forward
/// differences, flown in the same batch), from the model-free quadratic start, until the update
/// moves every predicted point by < 1e-3 σ.
std::vector<TrackFit> FlowProblem::fitAll(const std::vector<size_t>& which) const {
    const size_t d = dims();
    std::vector<TrackFit> fits(which.size());
    for (size_t j = 0; j < which.size(); ++j) {
        fits[j].p = tracks_[which[j]].p0;
        fits[j].u = tracks_[which[j]].u0;
    }
    std::vector<size_t> active(which.size());
    std::iota(active.begin(), active.end(), size_t(0));
    for (int it = 0; it < kMaxGaussNewton && !active.empty(); ++it) {
        // Each active track's nominal flight and one per velocity component (forward differences).
        std::vector<FlightStart> starts;
        std::vector<const std::vector<double>*> times;
        std::vector<double> delta(active.size());
        for (size_t q = 0; q < active.size(); ++q) {
            const TrackFit& f = fits[active[q]];
            double sp = 0;
            for (double x : f.u) sp += x * x;
            delta[q] = 1e-4 * (std::sqrt(sp) + 0.1);  // [m/s]
            starts.push_back(start(f.p, f.u));
            times.push_back(&tracks_[which[active[q]]].tau);
            for (size_t b = 0; b < d; ++b) {
                std::vector<double> u = f.u;
                u[b] += delta[q];
                starts.push_back(start(f.p, u));
                times.push_back(&tracks_[which[active[q]]].tau);
            }
        }
        const auto flown = sim_.run(starts, times, threads_);
        std::vector<size_t> still;
        for (size_t q = 0; q < active.size(); ++q) {
            TrackFit& f = fits[active[q]];
            f.iterations = it + 1;
            if (!gaussNewtonUpdate(f, tracks_[which[active[q]]], flown, q * (d + 1), delta[q])) still.push_back(active[q]);
        }
        active = still;
    }
    finalFlights(fits, which);
    return fits;
}

/// One Gauss–Newton update of a track's start from its nominal flight flown[first] and the velocity
/// perturbations after it; true once the update moves every point by < 1e-3 σ.
bool FlowProblem::gaussNewtonUpdate(TrackFit& f, const Track& tr, const std::vector<std::vector<Vec3>>& flown,
                                    size_t first, double delta) const {
    const size_t d = dims(), np = 2 * d;
    const auto& nom = flown[first];
    Eigen::MatrixXd JtJ = Eigen::MatrixXd::Zero(long(np), long(np));
    Eigen::VectorXd Jtr = Eigen::VectorXd::Zero(long(np));
    Eigen::VectorXd row(static_cast<long>(np));
    for (size_t k = 0; k < tr.tau.size(); ++k)
        for (size_t a = 0; a < d; ++a) {
            const double r = tr.q[a][k] - nom[k].dot(obs_.axes[a]);
            row.setZero();
            row(long(a)) = 1.0;
            for (size_t b = 0; b < d; ++b) row(long(d + b)) = (flown[first + 1 + b][k] - nom[k]).dot(obs_.axes[a]) / delta;
            JtJ += row * row.transpose();
            Jtr += row * r;
        }
    const Eigen::VectorXd step = JtJ.ldlt().solve(Jtr);
    double move = 0;
    for (size_t a = 0; a < d; ++a) {
        f.p[a] += step(long(a));
        f.u[a] += step(long(d + a));
        move = std::max(move, std::abs(step(long(a))) + std::abs(step(long(d + a))) * tr.tau.back());
    }
    return move < 1e-3 * sigma_;
}

/// The fitted flights, once more at the final starts: predictions and residuals.
void FlowProblem::finalFlights(std::vector<TrackFit>& fits, const std::vector<size_t>& which) const {
    const size_t d = dims();
    std::vector<FlightStart> starts;
    std::vector<const std::vector<double>*> times;
    for (size_t j = 0; j < which.size(); ++j) {
        starts.push_back(start(fits[j].p, fits[j].u));
        times.push_back(&tracks_[which[j]].tau);
    }
    const auto flown = sim_.run(starts, times, threads_);
    for (size_t j = 0; j < which.size(); ++j) {
        TrackFit& f = fits[j];
        const Track& tr = tracks_[which[j]];
        f.pred.assign(d, std::vector<double>(tr.tau.size()));
        f.chi2 = f.sse = f.n = 0;
        for (size_t k = 0; k < tr.tau.size(); ++k)
            for (size_t a = 0; a < d; ++a) {
                f.pred[a][k] = flown[j][k].dot(obs_.axes[a]);
                const double r = tr.q[a][k] - f.pred[a][k];
                f.sse += r * r;
                f.n += 1;
            }
        f.chi2 = f.sse / (sigma_ * sigma_);
    }
}

/// The flight step's error on fitted tracks under the simulator's current fluid: the same starts flown
/// at half the step; the step loop is first order in h with drag, so the error is ≈ 2× the change.
/// Returns its rms over the residual components [m].
double FlowProblem::stepErrorRms(const std::vector<size_t>& which, const std::vector<TrackFit>& fits) {
    std::vector<FlightStart> starts;
    std::vector<const std::vector<double>*> times;
    for (size_t j = 0; j < which.size(); ++j) {
        starts.push_back(start(fits[j].p, fits[j].u));
        times.push_back(&tracks_[which[j]].tau);
    }
    const double h = sim_.step();
    sim_.setStep(0.5 * h);
    const auto fine = sim_.run(starts, times, threads_);
    sim_.setStep(h);
    double s2 = 0, n = 0;
    for (size_t j = 0; j < which.size(); ++j)
        for (size_t k = 0; k < fine[j].size(); ++k)
            for (size_t a = 0; a < dims(); ++a) {
                const double e = 2.0 * (fits[j].pred[a][k] - fine[j][k].dot(obs_.axes[a]));
                s2 += e * e;
                n += 1;
            }
    return std::sqrt(s2 / std::max(n, 1.0));
}

SeriesFits FlowProblem::fit(const ModelPoint& model, const std::vector<size_t>& which) {
    // The baseline is the scene as it is (its fluid, if any).
    if (model.candidate == ModelPoint::kBaseline) sim_.setFluid(scene_.fluid);
    else sim_.setFluid(airModel(model.u[0]));
    SeriesFits out;
    for (TrackFit& f : fitAll(which)) out.push_back(std::make_shared<TrackFit>(std::move(f)));
    return out;
}

Split FlowProblem::split() const {
    // Ranked by the model-free initial speed, so both halves span the same speeds (drag grows with speed).
    std::vector<double> speed;
    for (const Track& t : tracks_) speed.push_back(t.speed0);
    return splitByRank(speed, "tracks ranked by their model-free initial speed; even ranks train, odd ranks are held out");
}

std::vector<Candidate> FlowProblem::candidates(const Split& /*split*/) {
    const double lo = std::log(0.02), hi = std::log(50.0);
    return {Candidate{"air_drag", {"fluid: {density, viscosity, drag_coefficient_scale}"}, {{lo, hi, 1e-4 * (hi - lo), 0.01}}}};
}

std::vector<ReportedValue> FlowProblem::parameters(int /*c*/, const std::vector<double>& u,
                                                   const std::vector<double>& sigmaU) const {
    const double scale = std::exp(u[0]);
    return {{"drag_coefficient_scale", scale, true, scale * sigmaU[0]},  // d(e^u) = e^u du
            {"fluid_density", air_.density, false, 0.0},
            {"fluid_viscosity", air_.viscosity, false, 0.0}};
}

KindReport FlowProblem::report(const DiagnosisResults& r) {
    KindReport k;
    k.head = head(r);
    k.baseline["nuisance_parameters_per_track"] = double(2 * dims());
    k.plotData = plotData(r);
    return k;
}

Json FlowProblem::head(const DiagnosisResults& r) {
    Json out = diagnosisHeader(m_, r.verdict, sigma_, noiseEstimate_, "third differences");
    out["measured_coordinates"] = obs_.description;
    // The flight step's error (first order with drag) on the held-out tracks under the fitted air_drag
    // model; it is exact (0) for gravity alone. Compare with noise_m: it should be far below.
    for (size_t c = 0; c < r.candidates.size(); ++c) {
        if (r.candidates[c].cause != "air_drag") continue;
        std::vector<TrackFit> fits;
        for (const auto& f : r.fitted[c].heldout) fits.push_back(static_cast<const TrackFit&>(*f));
        sim_.setFluid(airModel(r.fitted[c].best.u[0]));
        out["simulator_numerical_rms_m"] = stepErrorRms(r.split.heldout, fits);
    }
    Json part = Json::object();
    part["radius"] = sim_.radius();
    part["mass"] = sim_.mass();
    part["material"] = sim_.material();
    part["gravity"] = vecJson(sim_.gravity());
    part["flight_step_s"] = sim_.step();
    out["particle"] = part;
    return out;
}

/// Every track under the baseline and the extended model (fitted on the training tracks), and the
/// deceleration along the velocity by drag, |F_drag(v)|/m, of both.
Json FlowProblem::plotData(const DiagnosisResults& r) const {
    const size_t d = dims();
    Json tracks = Json::array();
    for (size_t i = 0; i < tracks_.size(); ++i) {
        const Track& t = tracks_[i];
        const auto& base = static_cast<const TrackFit&>(*r.baseline[i]);
        const auto& ext = static_cast<const TrackFit&>(*r.extendedAll[i]);
        Json j = Json::object();
        j["id"] = t.data->id;
        j["heldout"] = std::find(r.split.heldout.begin(), r.split.heldout.end(), i) != r.split.heldout.end();
        j["t"] = numberArray(t.data->t);
        Json q = Json::array(), qb = Json::array(), qe = Json::array();
        for (size_t a = 0; a < d; ++a) {
            q.push_back(numberArray(t.q[a]));
            qb.push_back(numberArray(base.pred[a]));
            qe.push_back(numberArray(ext.pred[a]));
        }
        j["q"] = q;
        j["q_baseline"] = qb;
        j["q_extended"] = qe;
        tracks.push_back(j);
    }
    Json pd = Json::object();
    pd["tracks"] = tracks;
    Json axes = Json::array(), names = Json::array(), gAxes = Json::array();
    for (size_t a = 0; a < d; ++a) {
        axes.push_back(vecJson(obs_.axes[a]));
        names.push_back(obs_.names[a]);
        gAxes.push_back(sim_.gravity().dot(obs_.axes[a]));
    }
    pd["axes"] = axes;
    pd["axis_names"] = names;
    pd["gravity_along_axes"] = gAxes;
    double vMax = 0;
    for (const Track& t : tracks_) vMax = std::max(vMax, t.speed0);
    const bool extended = r.extended >= 0;
    const FluidDef fitted = extended ? airModel(r.fitted[size_t(r.extended)].best.u[0]) : air_;
    std::vector<double> vs, decBase, decExt;
    for (int k = 0; k <= 60; ++k) {
        const double vv = 1.2 * std::max(vMax, 0.1) * k / 60.0;
        vs.push_back(vv);
        decBase.push_back(scene_.fluid ? sphereDragForce(*scene_.fluid, sim_.radius(), Vec3(vv, 0, 0)).norm() / sim_.mass() : 0.0);
        decExt.push_back(extended ? sphereDragForce(fitted, sim_.radius(), Vec3(vv, 0, 0)).norm() / sim_.mass() : decBase.back());
    }
    pd["curve_speeds"] = numberArray(vs);
    pd["deceleration_baseline"] = numberArray(decBase);
    pd["deceleration_extended"] = numberArray(decExt);
    return pd;
}

}  // namespace

double estimateNoiseFromThirdDifferences(const Measurement& m) {
    std::vector<double> d3;
    for (const MeasuredSeries& s : m.series) {
        std::vector<const std::vector<double>*> coords = {&s.x, &s.z};
        if (m.hasY) coords.push_back(&s.y);
        for (size_t k = 0; k + 3 < s.t.size(); ++k) {
            const double h1 = s.t[k + 1] - s.t[k], h2 = s.t[k + 2] - s.t[k + 1], h3 = s.t[k + 3] - s.t[k + 2];
            const double hm = std::max({h1, h2, h3});
            if (std::abs(h1 - h2) > 1e-9 * hm || std::abs(h2 - h3) > 1e-9 * hm) continue;
            for (const auto* c : coords) {
                const auto& q = *c;
                d3.push_back(q[k + 3] - 3 * q[k + 2] + 3 * q[k + 1] - q[k]);
            }
        }
    }
    if (d3.size() < 3) return std::numeric_limits<double>::quiet_NaN();
    return robustSigma(d3) / std::sqrt(20.0);
}

namespace {

/// diagnosis.md: the particle, what is measured, the nuisance count and the flight-step error.
std::string flowMarkdownNotes(const Json& d) {
    char b[64];
    auto fmt = [&](double v, const char* f) {
        std::snprintf(b, sizeof b, f, v);
        return std::string(b);
    };
    const Json& part = d["particle"];
    return "Particle: radius " + fmt(part["radius"].get<double>() * 1e3, "%.4g") + " mm, " +
           part["material"].get<std::string>() + ", mass " + fmt(part["mass"].get<double>(), "%.4g") +
           " kg; measured: " + d["measured_coordinates"].get<std::string>() +
           ". Per track its start position and velocity are fitted for every model (" +
           fmt(d["baseline"]["nuisance_parameters_per_track"].get<double>(), "%.0f") +
           " numbers, counted in the degrees of freedom). Flight-step error of the simulator (first order with drag, "
           "from a run at half the step): rms " + fmt(d["simulator_numerical_rms_m"].get<double>() * 1e6, "%.3f") +
           " µm.\n\n";
}

}  // namespace

const DiagnosisKind& flowTracksKind() {
    static const DiagnosisKind kind{
        "flow_tracks",
        "tracks",
        "third differences",
        // Cuttings in flight: < 20 m, < 60 s.
        DataFormat{{{"track", "t", "x", "y", "z"}, {"track", "t", "x", "z"}}, 20.0, 60.0, false},
        [](const Measurement& m) { return std::make_unique<FlowProblem>(m); },
        flowMarkdownNotes,
        {{"data vs models", "diagnosis_tracks.png"},
         {"residuals", "diagnosis_residuals.png"},
         {"deceleration along the velocity vs speed squared", "diagnosis_deceleration.png"}},
        {}};  // one candidate: never ambiguous
    return kind;
}

}  // namespace rasp
