#pragma once
// Independent truth for the inclined-plane diagnosis (tests/test_incline_diagnosis.cpp,
// tools/make_measurement.cpp): a rigid body on a plane that tilts at a constant rate, written from the
// textbook force balance — NOT the DEM contact code the diagnosis fits.
//
//  Tilt θ(t) = θ_0 + ω t (t from the tilt start). Normal load N(θ) = m g cos θ + F_c(θ).
//  Sliding block (Coulomb, static μ_s, kinetic μ_k): at rest while m g sin θ ≤ μ_s N(θ); then
//      m s̈ = m g sin θ − μ_k(ṡ) N(θ).
//  Rolling sphere (rolling-resistance moment M_r = μ_r r N, the plastic limit of EPSD2 for a sphere on
//  a wall, R* = r; no slip at the contact): at rest while m g sin θ ≤ μ_r N(θ); then
//      (1 + I/(m r²)) m s̈ = m g sin θ − μ_r N(θ),  I = 2/5 m r²  (so s̈ = 5/7 (…)/m).
//  Cohesion: each of the n_c contacts pulls with F = k_c π a², a² = R δ (Hertz contact radius), where δ
//  solves the Hertz balance 4/3 E* √R δ^{3/2} = m g cos θ / n_c + k_c π R δ (Johnson 1985, eq. 4.23);
//  F_c = n_c k_c π R δ. Solved by bisection.
//  Out-of-vocabulary effects (for `unexplained` tests): μ_s and μ_k multiplied by (m/m_ref)^loadExponent
//  (friction that grows with load), and velocity strengthening μ_k(v) = μ_k + c_v v.
//  Protocol: the reported angle is θ when the body has slid `slip` (experiment.inclined_plane). After
//  the onset the slide is integrated with classical RK4 at 1e-5 s (the acceleration is smooth there).
#include <algorithm>
#include <cmath>
#include <functional>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace incline_truth {

constexpr double kPi = 3.14159265358979323846;

struct Truth {
    double startDeg = 8, rateDegPerS = 0.2, slip = 1e-4, g = 9.81;
    bool rolls = false;                // sphere rolling with resistance instead of a sliding block
    double muS = 0.154, muK = 0.154;   // sliding
    double muR = 0.05;                 // rolling
    double cohesion = 0;               // k_c [J/m³]
    double eStar = 0, radius = 5e-4;   // contact E* [Pa] and sphere radius [m] (cohesion only)
    int contacts = 3;                  // spheres touching the plate
    double loadExponent = 0, massRef = 1;  // out-of-vocabulary: μ ∝ (m/m_ref)^loadExponent
    double velocityStrengthening = 0;      // out-of-vocabulary: μ_k(v) = μ_k + c_v v [s/m]
};

/// Total cohesive force [N] at tilt θ [rad] for a body of mass m [kg].
inline double cohesionForce(const Truth& T, double m, double theta) {
    if (T.cohesion <= 0) return 0;
    const double load = m * T.g * std::cos(theta) / T.contacts;
    const double kh = 4.0 / 3.0 * T.eStar * std::sqrt(T.radius);
    const double kc = T.cohesion * kPi * T.radius;
    double lo = 0, hi = 1e-9;
    while (kh * std::pow(hi, 1.5) - kc * hi < load) hi *= 2;  // bracket the root of the balance
    for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        (kh * std::pow(mid, 1.5) - kc * mid < load ? lo : hi) = mid;
    }
    return T.contacts * kc * 0.5 * (lo + hi);
}

struct Trial {
    double onsetDeg = 0;         ///< θ when s = slip [deg]
    double onsetTime = 0;        ///< [s] since the tilt start
    double startTime = 0;        ///< motion starts (static balance lost) [s]
    std::function<double(double)> s;  ///< s(t) [m], t since the tilt start
};

/// Simulates one trial; the slide is integrated up to tEnd [s] after the tilt start (or only until
/// the body has slid `slip`, if stopAtOnset).
inline Trial simulate(const Truth& T, double m, double tEnd, bool stopAtOnset = false) {
    const double w = T.rateDegPerS * kPi / 180.0, th0 = T.startDeg * kPi / 180.0;
    const double load = T.loadExponent != 0 ? std::pow(m / T.massRef, T.loadExponent) : 1.0;
    const double muS = T.muS * load, muK = T.muK * load;
    auto theta = [&](double t) { return th0 + w * t; };
    auto normal = [&](double t) { return m * T.g * std::cos(theta(t)) + cohesionForce(T, m, theta(t)); };
    auto drive = [&](double t) { return m * T.g * std::sin(theta(t)); };
    const double muStatic = T.rolls ? T.muR : muS;
    // Onset: the first t ≥ 0 with drive > μ N (bisection; the margin grows monotonically with θ).
    auto margin = [&](double t) { return drive(t) - muStatic * normal(t); };
    double t0 = 0;
    if (margin(0) < 0) {
        double hi = 1;
        while (margin(hi) < 0) hi *= 2;
        double lo = 0;
        for (int it = 0; it < 200; ++it) {
            const double mid = 0.5 * (lo + hi);
            (margin(mid) < 0 ? lo : hi) = mid;
        }
        t0 = hi;
    }
    // During the slide the cohesive force (a smooth function of θ) is interpolated from 0.01 s nodes
    // (its second derivative in t is ~ω² F_c: the interpolation error is < 1e-9 of the load).
    const double tStop = std::max(tEnd, t0 + 1e-9);
    std::vector<double> fcNodes;
    const double dtNode = 0.01;
    for (double t = t0; t <= tStop + 2 * dtNode; t += dtNode) fcNodes.push_back(cohesionForce(T, m, theta(t)));
    auto fcAt = [&](double t) {
        const double u = std::clamp((t - t0) / dtNode, 0.0, double(fcNodes.size() - 1) - 1e-9);
        const size_t k = size_t(u);
        return fcNodes[k] + (u - double(k)) * (fcNodes[k + 1] - fcNodes[k]);
    };
    auto normalSlide = [&](double t) { return m * T.g * std::cos(theta(t)) + fcAt(t); };
    auto accel = [&](double t, double v) {
        if (T.rolls) return (5.0 / 7.0) * (drive(t) - T.muR * normalSlide(t)) / m;
        return (drive(t) - (muK + T.velocityStrengthening * v) * normalSlide(t)) / m;
    };
    const double h = 1e-5;
    const int n = int(std::ceil(std::max(0.0, tEnd - t0) / h)) + 2;
    std::vector<double> ts, ss;
    ts.reserve(static_cast<size_t>(n));
    ss.reserve(static_cast<size_t>(n));
    double t = t0, s = 0, v = 0;
    Trial out;
    out.startTime = t0;
    out.onsetTime = -1;
    for (int k = 0; k < n; ++k) {
        ts.push_back(t);
        ss.push_back(s);
        // RK4 on (s, v)
        const double k1v = accel(t, v), k1s = v;
        const double k2v = accel(t + h / 2, v + h / 2 * k1v), k2s = v + h / 2 * k1v;
        const double k3v = accel(t + h / 2, v + h / 2 * k2v), k3s = v + h / 2 * k2v;
        const double k4v = accel(t + h, v + h * k3v), k4s = v + h * k3v;
        const double sNew = s + h / 6 * (k1s + 2 * k2s + 2 * k3s + k4s);
        const double vNew = std::max(0.0, v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v));
        if (out.onsetTime < 0 && sNew >= T.slip) {
            const double a = (T.slip - s) / (sNew - s);
            out.onsetTime = t + a * h;
            out.onsetDeg = theta(out.onsetTime) * 180.0 / kPi;
            if (stopAtOnset) break;
        }
        s = sNew;
        v = vNew;
        t += h;
    }
    ts.push_back(t);
    ss.push_back(s);
    out.s = [ts, ss, t0, h](double tq) {
        if (tq <= t0) return 0.0;
        const double u = (tq - t0) / h;
        const size_t k = std::min(size_t(u), ts.size() - 2);
        const double f = u - double(k);
        return ss[k] + f * (ss[k + 1] - ss[k]);
    };
    return out;
}

/// Just the onset angle [deg] of the protocol (integrates only until the detection).
inline double onsetAngle(const Truth& T, double m) {
    // The slide to `slip` takes well under 1 s at these rates; allow 3 s past the start of motion.
    const Trial probe = simulate(T, m, 0);  // finds the start of motion
    return simulate(T, m, probe.startTime + 3.0, true).onsetDeg;
}

/// trial,angle_deg[,sled_mass_kg] CSV: one protocol angle per trial with Gaussian noise σ [deg]
/// (reading error and trial-to-trial scatter). masses: the body mass of each trial [kg].
inline std::string angleCsv(const Truth& T, const std::vector<double>& masses, bool writeMass, double sigmaDeg,
                            uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0.0, sigmaDeg);
    std::string out = writeMass ? "trial,angle_deg,sled_mass_kg\n" : "trial,angle_deg\n";
    char buf[160];
    for (size_t i = 0; i < masses.size(); ++i) {
        const double a = onsetAngle(T, masses[i]) + noise(rng);
        if (writeMass) std::snprintf(buf, sizeof buf, "%zu,%.5f,%.6e\n", i + 1, a, masses[i]);
        else std::snprintf(buf, sizeof buf, "%zu,%.5f\n", i + 1, a);
        out += buf;
    }
    return out;
}

/// trial,t,s CSV: a camera at `fps` tracks the body from `before` s before the onset (slid `slip`) to
/// `after` s after it; s with Gaussian noise σ [m]; t since the tilt start as the camera clock says,
/// which is offset from the tilt's by a random N(0, clockJitter) per trial (camera and tilt drive are
/// not synchronised: the diagnosis fits the offset).
inline std::string slideCsv(const Truth& T, double mass, int trials, double fps, double sigma, double before,
                            double after, double clockJitter, uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0.0, sigma), jitter(0.0, clockJitter);
    std::uniform_real_distribution<double> phase(0.0, 1.0);
    const Trial probe = simulate(T, mass, 0);
    const Trial tr = simulate(T, mass, probe.startTime + 3.0 + after);
    std::string out = "trial,t,s\n";
    char buf[160];
    for (int i = 0; i < trials; ++i) {
        const double offset = jitter(rng);
        const double t0 = tr.onsetTime - before + phase(rng) / fps;
        for (int k = 0;; ++k) {
            const double t = t0 + k / fps;
            if (t > tr.onsetTime + after) break;
            std::snprintf(buf, sizeof buf, "%d,%.6f,%.4e\n", i + 1, t + offset, tr.s(t) + noise(rng));
            out += buf;
        }
    }
    return out;
}

}  // namespace incline_truth
