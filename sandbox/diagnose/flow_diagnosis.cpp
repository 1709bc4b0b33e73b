#include "sandbox/diagnose/flow_diagnosis.h"

#include <omp.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <numeric>

#include "sandbox/diagnose/diagnosis_report.h"
#include "sandbox/core/errors.h"
#include "sandbox/diagnose/flight_simulator.h"
#include "sandbox/engine/fluid_drag.h"
#include "sandbox/stats/model_selection.h"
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

/// A track fitted by one model with its initial position and velocity profiled out.
struct TrackFit {
    std::vector<double> p, u;               ///< start position and velocity along the axes
    double chi2 = 0, sse = 0, n = 0;        ///< χ², squared residuals [m²], residual count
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

class FlowProblem {
public:
    FlowProblem(const Measurement& m, FlightSimulator& sim, double sigma, int threads)
        : sim_(sim), sigma_(sigma), threads_(threads), obs_(observation(m, sim.gravity())) {
        const size_t d = obs_.axes.size();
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
            tracks_.push_back(std::move(tr));
        }
    }

    size_t size() const { return tracks_.size(); }
    const Track& track(size_t i) const { return tracks_[i]; }
    const Observation& obs() const { return obs_; }
    size_t dims() const { return obs_.axes.size(); }
    FlightSimulator& sim() { return sim_; }
    std::vector<size_t> allIndices() const {
        std::vector<size_t> v(tracks_.size());
        std::iota(v.begin(), v.end(), size_t(0));
        return v;
    }

    FlightStart start(const std::vector<double>& p, const std::vector<double>& u) const {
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
    std::vector<TrackFit> fitAll(const std::vector<size_t>& which) const {
        const size_t d = dims(), np = 2 * d;
        std::vector<TrackFit> fits(which.size());
        for (size_t j = 0; j < which.size(); ++j) {
            fits[j].p = tracks_[which[j]].p0;
            fits[j].u = tracks_[which[j]].u0;
        }
        std::vector<size_t> active(which.size());
        std::iota(active.begin(), active.end(), size_t(0));
        for (int it = 0; it < kMaxGaussNewton && !active.empty(); ++it) {
            std::vector<FlightStart> starts;
            std::vector<const std::vector<double>*> times;
            std::vector<double> delta(active.size());
            for (size_t q = 0; q < active.size(); ++q) {
                const TrackFit& f = fits[active[q]];
                const Track& tr = tracks_[which[active[q]]];
                double sp = 0;
                for (double x : f.u) sp += x * x;
                delta[q] = 1e-4 * (std::sqrt(sp) + 0.1);  // [m/s]
                starts.push_back(start(f.p, f.u));
                times.push_back(&tr.tau);
                for (size_t b = 0; b < d; ++b) {
                    std::vector<double> u = f.u;
                    u[b] += delta[q];
                    starts.push_back(start(f.p, u));
                    times.push_back(&tr.tau);
                }
            }
            const auto flown = sim_.run(starts, times, threads_);
            std::vector<size_t> still;
            for (size_t q = 0; q < active.size(); ++q) {
                TrackFit& f = fits[active[q]];
                const Track& tr = tracks_[which[active[q]]];
                const auto& nom = flown[q * (d + 1)];
                Eigen::MatrixXd JtJ = Eigen::MatrixXd::Zero(long(np), long(np));
                Eigen::VectorXd Jtr = Eigen::VectorXd::Zero(long(np));
                Eigen::VectorXd row(static_cast<long>(np));
                for (size_t k = 0; k < tr.tau.size(); ++k)
                    for (size_t a = 0; a < d; ++a) {
                        const double r = tr.q[a][k] - nom[k].dot(obs_.axes[a]);
                        row.setZero();
                        row(long(a)) = 1.0;
                        for (size_t b = 0; b < d; ++b)
                            row(long(d + b)) = (flown[q * (d + 1) + 1 + b][k] - nom[k]).dot(obs_.axes[a]) / delta[q];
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
                f.iterations = it + 1;
                if (!(move < 1e-3 * sigma_)) still.push_back(active[q]);
            }
            active = still;
        }
        // The fitted flights, once more at the final starts.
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
        return fits;
    }

    /// The flight step's error on fitted tracks under the simulator's current fluid: the same starts flown
    /// at half the step; the step loop is first order in h with drag, so the error is ≈ 2× the change.
    /// Returns its rms over the residual components [m].
    double stepErrorRms(const std::vector<size_t>& which, const std::vector<TrackFit>& fits) const {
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

    double chi2(const std::vector<size_t>& which) const {
        double c = 0;
        for (const TrackFit& f : fitAll(which)) c += f.chi2;  // summed in track order: deterministic
        return c;
    }

private:
    FlightSimulator& sim_;  // setStep in stepErrorRms: the simulator is the problem's to drive
    double sigma_;
    int threads_;
    Observation obs_;
    std::vector<Track> tracks_;
};

Json numberArray(const std::vector<double>& v) {
    Json a = Json::array();
    for (double x : v) a.push_back(x);
    return a;
}

Json vecJson(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }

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

Json diagnoseFlowTracks(const Measurement& m, const DiagnoseSettings& settings) {
    const auto wall0 = std::chrono::steady_clock::now();
    if (m.series.size() < 2)
        throw InputError(m.dataPath + ": diagnose needs at least 2 tracks (found " + std::to_string(m.series.size()) +
                         "): candidates are fitted on some tracks and judged on the others");
    const Scene scene = loadScene(m.scenePath);
    FlightSimulator sim(scene);
    const double noiseEst = estimateNoiseFromThirdDifferences(m);
    const double sigma = m.noise ? *m.noise : noiseEst;
    if (!(sigma > 0))
        throw InputError(m.file + ": noise_m is not given and cannot be estimated from the data (no four equally "
                         "spaced samples); add noise_m");
    const int threads = std::max(1, omp_get_max_threads());
    FlowProblem prob(m, sim, sigma, threads);
    const size_t d = prob.dims();
    for (size_t i = 0; i < prob.size(); ++i)
        if (double(prob.track(i).tau.size() * d) <= double(2 * d))
            throw InputError(m.dataPath + ": track " + prob.track(i).data->id + " (line " +
                             std::to_string(prob.track(i).data->line.front()) + ") has " +
                             std::to_string(prob.track(i).tau.size()) + " samples; its start position and velocity (" +
                             std::to_string(2 * d) + " numbers) leave nothing to judge a model by: at least 3 needed");

    // Split: tracks ranked by their model-free initial speed, alternately training (even ranks) and
    // held out (odd), so both halves span the same speeds (drag grows with speed).
    std::vector<size_t> order = prob.allIndices();
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return prob.track(a).speed0 < prob.track(b).speed0; });
    std::vector<size_t> train, test;
    for (size_t r = 0; r < order.size(); ++r) (r % 2 == 0 ? train : test).push_back(order[r]);
    std::sort(train.begin(), train.end());
    std::sort(test.begin(), test.end());
    auto countPoints = [&](const std::vector<size_t>& w) {
        double n = 0;
        for (size_t i : w) n += double(prob.track(i).tau.size() * d);
        return n;
    };
    const double nuisPerTrack = double(2 * d);  // start position and velocity along the measured axes
    const double nTrain = countPoints(train), nTest = countPoints(test), nAll = nTrain + nTest;

    // Baseline: the scene as it is (its fluid, if any).
    sim.setFluid(scene.fluid);
    const auto baseAll = prob.fitAll(prob.allIndices());
    double chi2All = 0;
    for (const auto& f : baseAll) chi2All += f.chi2;
    const double dofAll = nAll - nuisPerTrack * double(prob.size());
    CandidateScore baseScore;
    baseScore.cause = "baseline";
    baseScore.nTrain = nTrain;
    for (size_t i : train) baseScore.chi2Train += baseAll[i].chi2;
    for (size_t i : test) baseScore.chi2Test += baseAll[i].chi2;
    baseScore.dofTest = nTest - nuisPerTrack * double(test.size());

    // Candidate air_drag: C_d scale of still air (or of the scene's fluid), on a log axis.
    const FluidDef air = scene.fluid ? *scene.fluid : FluidDef{kAirDensity, kAirViscosity, 1.0};
    auto airModel = [&](double u) {
        FluidDef f = air;
        f.dragCoefficientScale = air.dragCoefficientScale * std::exp(u);
        return f;
    };
    const double lo = std::log(0.02), hi = std::log(50.0);
    const auto tc0 = std::chrono::steady_clock::now();
    int evaluations = 0;
    auto f = [&](const std::vector<double>& u) {
        ++evaluations;
        sim.setFluid(airModel(u[0]));
        return prob.chi2(train);
    };
    const Minimum best = minimize1D([&](double u) { return f({u}); }, lo, hi, 7, 1e-4 * (hi - lo));
    const double dofTrain = nTrain - nuisPerTrack * double(train.size()) - 1;
    const std::vector<double> sigU = curvatureSigmas(f, best, {0.01}, best.f / dofTrain);
    const double scale = std::exp(best.u[0]);
    const double scaleSigma = scale * sigU[0];
    sim.setFluid(airModel(best.u[0]));
    const auto fitsTest = prob.fitAll(test);
    const double stepError = prob.stepErrorRms(test, fitsTest);
    CandidateScore sc;
    sc.cause = "air_drag";
    sc.parameters = 1;
    sc.chi2Train = best.f;
    sc.nTrain = nTrain;
    for (const auto& ft : fitsTest) sc.chi2Test += ft.chi2;
    sc.dofTest = nTest - nuisPerTrack * double(test.size()) - 1;
    double sseT = 0, nT = 0;
    for (const auto& ft : fitsTest) { sseT += ft.sse; nT += ft.n; }
    Json cands = Json::array();
    {
        Json j = Json::object();
        j["cause"] = "air_drag";
        Json p = Json::object(), ps = Json::object();
        p["drag_coefficient_scale"] = scale;
        ps["drag_coefficient_scale"] = scaleSigma;
        p["fluid_density"] = air.density;
        p["fluid_viscosity"] = air.viscosity;
        j["parameters"] = p;
        j["uncertainty_1sigma"] = ps;
        j["train_chi2"] = best.f;
        j["train_chi2_per_dof"] = best.f / dofTrain;
        j["bic"] = sc.bic();
        j["delta_bic_vs_baseline"] = baseScore.bic() - sc.bic();
        j["heldout_rmse"] = std::sqrt(sseT / nT);
        j["heldout_chi2_per_dof"] = sc.chi2Test / sc.dofTest;
        j["simulator_evaluations"] = evaluations;
        j["fit_wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - tc0).count();
        cands.push_back(j);
    }
    if (!settings.quiet)
        std::fprintf(stderr, "  %-32s chi2/dof %.3f  dBIC %.1f  held-out chi2/dof %.3f  (%d evaluations)\n", "air_drag",
                     best.f / dofTrain, baseScore.bic() - sc.bic(), sc.chi2Test / sc.dofTest, evaluations);
    const std::vector<CandidateScore> scores = {sc};

    const Verdict v = decideVerdict(baseScore, scores, chi2All, dofAll);
    const int ext = v.winner >= 0 ? v.winner : (v.cause == "unexplained" ? v.best : -1);
    std::vector<double> sseB, sseE, nn;
    for (size_t k = 0; k < test.size(); ++k) {
        sseB.push_back(baseAll[test[k]].sse);
        sseE.push_back(ext >= 0 ? fitsTest[k].sse : baseAll[test[k]].sse);
        nn.push_back(baseAll[test[k]].n);
    }
    const Gain gain = heldOutGain(sseB, sseE, nn, settings.resamples, settings.seed);

    Json out = diagnosisHeader(m, v, sigma, noiseEst, "third differences");
    out["measured_coordinates"] = prob.obs().description;
    // The flight step's error (first order with drag) on the held-out tracks under the fitted air_drag
    // model; it is exact (0) for gravity alone. Compare with noise_m: it should be far below.
    out["simulator_numerical_rms_m"] = stepError;
    Json part = Json::object();
    part["radius"] = sim.radius();
    part["mass"] = sim.mass();
    part["material"] = sim.material();
    part["gravity"] = vecJson(sim.gravity());
    part["flight_step_s"] = sim.step();
    out["particle"] = part;
    double sseAll = 0, nAllRes = 0;
    for (const auto& fa : baseAll) { sseAll += fa.sse; nAllRes += fa.n; }
    Json b = baselineJson(baseScore, chi2All, dofAll, sseAll, nAllRes);
    b["nuisance_parameters_per_track"] = nuisPerTrack;
    out["baseline"] = b;
    out["candidates"] = cands;
    out["gain"] = gainJson(gain, ext >= 0 ? scores[size_t(ext)].cause : std::string("baseline"), settings.resamples,
                           "tracks");
    std::vector<std::string> trainIds, testIds;
    for (size_t i : train) trainIds.push_back(prob.track(i).data->id);
    for (size_t i : test) testIds.push_back(prob.track(i).data->id);
    out["split"] = splitJson(trainIds, testIds,
                             "tracks ranked by their model-free initial speed; even ranks train, odd ranks are held out");

    // Plot data: every track under the baseline and the extended model (fitted on the training tracks).
    Json pd = Json::object();
    std::vector<TrackFit> extAll = baseAll;
    if (ext >= 0) {
        sim.setFluid(airModel(best.u[0]));
        extAll = prob.fitAll(prob.allIndices());
    }
    Json tracks = Json::array();
    for (size_t i = 0; i < prob.size(); ++i) {
        const Track& t = prob.track(i);
        Json j = Json::object();
        j["id"] = t.data->id;
        j["heldout"] = std::find(test.begin(), test.end(), i) != test.end();
        j["t"] = numberArray(t.data->t);
        Json q = Json::array(), qb = Json::array(), qe = Json::array();
        for (size_t a = 0; a < d; ++a) {
            q.push_back(numberArray(t.q[a]));
            qb.push_back(numberArray(baseAll[i].pred[a]));
            qe.push_back(numberArray(extAll[i].pred[a]));
        }
        j["q"] = q;
        j["q_baseline"] = qb;
        j["q_extended"] = qe;
        tracks.push_back(j);
    }
    pd["tracks"] = tracks;
    Json axes = Json::array(), names = Json::array(), gAxes = Json::array();
    for (size_t a = 0; a < d; ++a) {
        axes.push_back(vecJson(prob.obs().axes[a]));
        names.push_back(prob.obs().names[a]);
        gAxes.push_back(sim.gravity().dot(prob.obs().axes[a]));
    }
    pd["axes"] = axes;
    pd["axis_names"] = names;
    pd["gravity_along_axes"] = gAxes;
    // Deceleration along the velocity by drag, |F_drag(v)|/m, of the baseline and the extended model.
    double vMax = 0;
    for (size_t i = 0; i < prob.size(); ++i) vMax = std::max(vMax, prob.track(i).speed0);
    std::vector<double> vs, decBase, decExt;
    for (int k = 0; k <= 60; ++k) {
        const double vv = 1.2 * std::max(vMax, 0.1) * k / 60.0;
        vs.push_back(vv);
        decBase.push_back(scene.fluid ? sphereDragForce(*scene.fluid, sim.radius(), Vec3(vv, 0, 0)).norm() / sim.mass() : 0.0);
        decExt.push_back(ext >= 0 ? sphereDragForce(airModel(best.u[0]), sim.radius(), Vec3(vv, 0, 0)).norm() / sim.mass()
                                  : decBase.back());
    }
    pd["curve_speeds"] = numberArray(vs);
    pd["deceleration_baseline"] = numberArray(decBase);
    pd["deceleration_extended"] = numberArray(decExt);
    out["plot_data"] = pd;
    out["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    out["threads"] = threads;
    return out;
}

}  // namespace rasp
