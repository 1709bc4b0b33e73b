#pragma once
// Synthetic "measured" drop tests from an independent truth, for the hidden-effect tests of
// `sandbox diagnose` (tests/test_diagnose.cpp) and the example files (tools/make_measurement.cpp).
//
// Independent of the code path the diagnosis fits: no DEM, no Simulation, no contact model. A point
// sphere is integrated with classical RK4 at h = 1e-6 s under gravity, optional drag (the Schiller–
// Naumann correlation written out again here from the paper, not the sandbox function) and an optional
// constant extra acceleration (the "outside the vocabulary" effect); each bounce on the plate z = 0 is
// an instantaneous impact, located to 1e-12 s by bisection on the sub-step, v_z' = −e(v) v_z, with e
// constant or Thornton's (1997) elastic–perfectly-plastic law times e_0 (again written out here).
// Contact durations are therefore zero: a DEM scene compared with these data needs a contact time
// far below a frame (the real moduli; see scenes/measurements/).
// Samples at the camera frame rate with Gaussian position noise (Box–Muller on std::mt19937_64, whose
// output sequence the C++ standard fixes, so a seed gives the same file everywhere).
#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace rasp::truth {

struct DropTruth {
    double radius = 5e-4;          ///< sphere radius [m]
    double density = 6000;         ///< sphere density [kg/m³]
    double g = 9.81;               ///< gravity magnitude, along −z [m/s²]
    double extraAx = 0;            ///< extra constant acceleration along x [m/s²] (not in the vocabulary)
    double restitution = 0.65;     ///< e_0 [-]
    double yieldVelocity = 0;      ///< > 0: e(v) = e_0 · Thornton(v, v_y) [m/s]
    double fluidDensity = 0;       ///< 0: vacuum [kg/m³]
    double fluidViscosity = 1.81e-5;  ///< [Pa·s]
    double dragScale = 1;          ///< multiplies C_d
    int impacts = 3;               ///< stop just before this impact (data = fall, bounces, flights)
    double maxTime = 0.35;         ///< [s]
};

struct Camera {
    double fps = 2000;             ///< frame rate [1/s]
    double noise = 2e-5;           ///< Gaussian position noise σ [m]
};

inline double thornton(double v, double vy) {
    if (v <= vy) return 1.0;
    const double q = vy / v;  // Thornton (1997) eq. 41
    return std::sqrt(6.0 * std::sqrt(3.0) / 5.0) * std::sqrt(1.0 - q * q / 6.0) *
           std::pow(q / (q + 2.0 * std::sqrt(6.0 / 5.0 - q * q / 5.0)), 0.25);
}

/// Acceleration (ax, az) at velocity (vx, vz).
inline void accel(const DropTruth& p, double vx, double vz, double& ax, double& az) {
    ax = p.extraAx;
    az = -p.g;
    if (p.fluidDensity > 0) {
        const double s = std::sqrt(vx * vx + vz * vz);
        if (s > 0) {
            const double re = p.fluidDensity * s * 2 * p.radius / p.fluidViscosity;
            const double cd = p.dragScale * (re > 1000 ? 0.44 : 24 / re * (1 + 0.15 * std::pow(re, 0.687)));
            const double m = p.density * 4.0 / 3.0 * M_PI * std::pow(p.radius, 3);
            const double k = 0.5 * p.fluidDensity * cd * M_PI * p.radius * p.radius * s / m;
            ax -= k * vx;
            az -= k * vz;
        }
    }
}

struct State { double t, x, z, vx, vz; };

inline State rk4(const DropTruth& p, State s, double h) {
    double a1x, a1z, a2x, a2z, a3x, a3z, a4x, a4z;
    accel(p, s.vx, s.vz, a1x, a1z);
    accel(p, s.vx + 0.5 * h * a1x, s.vz + 0.5 * h * a1z, a2x, a2z);
    accel(p, s.vx + 0.5 * h * a2x, s.vz + 0.5 * h * a2z, a3x, a3z);
    accel(p, s.vx + h * a3x, s.vz + h * a3z, a4x, a4z);
    State o;
    o.t = s.t + h;
    o.x = s.x + h * s.vx + h * h / 6 * (a1x + a2x + a3x);
    o.z = s.z + h * s.vz + h * h / 6 * (a1z + a2z + a3z);
    o.vx = s.vx + h / 6 * (a1x + 2 * a2x + 2 * a3x + a4x);
    o.vz = s.vz + h / 6 * (a1z + 2 * a2z + 2 * a3z + a4z);
    return o;
}

/// Noise-free centre positions (x, z) at t = k/fps from a release at rest at (x0, z0).
inline std::vector<State> trajectory(const DropTruth& p, double x0, double z0, double fps) {
    const double h = 1e-6;
    State s{0, x0, z0, 0, 0};
    std::vector<State> out;
    int frame = 0, impacts = 0;
    double tFrame = 0;
    while (s.t < p.maxTime) {
        while (tFrame <= s.t + 1e-15) {  // h divides 1/fps only approximately: step to each frame exactly
            out.push_back(s);
            out.back().t = tFrame;
            tFrame = double(++frame) / fps;
        }
        const double hs = std::min(h, tFrame - s.t);
        State n = rk4(p, s, hs);
        if (n.z < p.radius && n.vz < 0) {
            // impact within this sub-step: bisection on the step length for z = r
            double lo = 0, hi = hs;
            for (int it = 0; it < 60; ++it) {
                const double mid = 0.5 * (lo + hi);
                (rk4(p, s, mid).z < p.radius ? hi : lo) = mid;
            }
            State c = rk4(p, s, hi);
            if (++impacts >= p.impacts) break;
            const double v = -c.vz;
            const double e = p.restitution * (p.yieldVelocity > 0 ? thornton(v, p.yieldVelocity) : 1.0);
            c.vz = e * v;
            c.z = p.radius;
            s = c;
            continue;
        }
        s = n;
    }
    if (!out.empty() && impacts >= p.impacts) {
        // drop the frames after the last impact that was not simulated
        while (!out.empty() && out.back().t > s.t) out.pop_back();
    }
    return out;
}

/// Standard normal variates from a fixed-sequence engine (Box–Muller).
struct Gauss {
    std::mt19937_64 eng;
    explicit Gauss(uint64_t seed) : eng(seed) {}
    double uniform() { return (double(eng() >> 11) + 0.5) * (1.0 / 9007199254740992.0); }
    double next() { return std::sqrt(-2 * std::log(uniform())) * std::cos(2 * M_PI * uniform()); }
};

/// CSV "drop,t,x,z" for drops released at heights z0s (centre above the plate) with the camera noise.
inline std::string dropCsv(const DropTruth& p, const std::vector<double>& z0s, const Camera& cam, uint64_t seed) {
    Gauss rng(seed);
    std::ostringstream o;
    o.precision(10);
    o << "drop,t,x,z\n";
    for (size_t d = 0; d < z0s.size(); ++d)
        for (const State& s : trajectory(p, 0.0, z0s[d], cam.fps)) {
            const double nx = cam.noise * rng.next();
            const double nz = cam.noise * rng.next();
            o << d + 1 << "," << s.t << "," << s.x + nx << "," << s.z + nz << "\n";
        }
    return o.str();
}

}  // namespace rasp::truth
