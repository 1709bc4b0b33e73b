#pragma once
// Helpers for the physics verification tests (test_chung_ooi.cpp, test_rolling_energy.cpp):
//  - SceneSpec builds a scene as YAML text in memory and parses it with parseSceneString, so every test
//    goes through the same parser and validation (time-step check included) as a user's scene file;
//  - closed-form reference quantities (E*, G*, Hertz impact) computed here from the docs/physics.md
//    formulas, independently of the engine's own pair table;
//  - runImpact() steps a Simulation through one contact and records overlap, force and contact times.
// Environment: RASP_TEST_VERBOSE=1 prints the measured numbers; RASP_TEST_QUICK=1 lets long tests run a
// shortened version (used under Debug+ASan).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "sandbox/scene/scene.h"
#include "sandbox/engine/simulation.h"

namespace rasp::phys {

constexpr double kPi = 3.14159265358979323846;

inline bool envFlag(const char* name) {
    const char* v = std::getenv(name);
    return v && *v && std::strcmp(v, "0") != 0;
}
inline bool verbose() { return envFlag("RASP_TEST_VERBOSE"); }
inline bool quick() { return envFlag("RASP_TEST_QUICK"); }

/// printf to stdout when RASP_TEST_VERBOSE is set (the tables in the test report come from this).
template <class... A>
void report(const char* fmt, A... a) {
    if (!verbose()) return;
    std::printf(fmt, a...);
    std::fflush(stdout);
}

inline double relErr(double measured, double reference) {
    return std::abs(measured - reference) / std::abs(reference);
}

// ---- YAML text ----------------------------------------------------------------------------------------

/// A double written so that it parses back to the same value.
inline std::string num(double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
}
inline std::string vec(const Vec3& v) { return "[" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "]"; }

struct MaterialSpec {
    std::string name;
    double E = 0, nu = 0, rho = 0;  ///< [Pa], [-], [kg/m³]
};
struct PairSpec {
    std::string a, b;
    double e = 1, mu = 0, muR = 0;
    double yieldVelocity = 0;  ///< > 0: restitution_model {law: thornton, yield_velocity} [m/s]
};
struct SphereSpec {
    Vec3 x = Vec3::Zero();
    Vec3 v = Vec3::Zero();
    Vec3 w = Vec3::Zero();
    double r = 0;
};
struct ListGroup {
    std::string material;
    std::vector<SphereSpec> spheres;
};
struct PlaneSpec {
    std::string name, material;
    Vec3 normal = Vec3::UnitZ();
    Vec3 position = Vec3::Zero();
};

/// One scene, written out as YAML in the documented scene format (sandbox/scene/scene_parse.cpp).
struct SceneSpec {
    std::string name = "physics_test";
    std::string model = "hertz_mindlin";
    Vec3 gravity = Vec3::Zero();
    int threads = 0;
    double dt = 0, duration = 1.0;
    std::optional<double> impactSpeed;
    std::optional<double> minStepsPerContact;  ///< time.min_steps_per_contact (the engine's default: 50)
    std::optional<double> maxRayleighFraction; ///< time.max_rayleigh_fraction (the engine's default: 0.3)
    std::vector<MaterialSpec> materials;
    std::vector<PairSpec> pairs;
    std::vector<ListGroup> groups;
    std::string extraParticles;  ///< raw YAML sequence items for `particles:` (e.g. a fill), indented by 2
    std::vector<PlaneSpec> planes;

    std::string yaml() const {
        std::ostringstream y;
        y << "name: " << name << "\n";
        y << "contact_model: " << model << "\n";
        y << "gravity: " << vec(gravity) << "\n";
        if (threads > 0) y << "threads: " << threads << "\n";
        y << "time:\n  dt: " << num(dt) << "\n  duration: " << num(duration) << "\n";
        if (impactSpeed) y << "  impact_speed: " << num(*impactSpeed) << "\n";
        if (minStepsPerContact) y << "  min_steps_per_contact: " << num(*minStepsPerContact) << "\n";
        if (maxRayleighFraction) y << "  max_rayleigh_fraction: " << num(*maxRayleighFraction) << "\n";
        y << "materials:\n";
        for (const MaterialSpec& m : materials)
            y << "  " << m.name << ": {youngs_modulus: " << num(m.E) << ", poisson_ratio: " << num(m.nu)
              << ", density: " << num(m.rho) << "}\n";
        y << "interactions:\n";
        for (const PairSpec& p : pairs) {
            y << "  - {pair: [" << p.a << ", " << p.b << "], restitution: " << num(p.e) << ", friction: " << num(p.mu)
              << ", rolling_friction: " << num(p.muR);
            if (p.yieldVelocity > 0)
                y << ", restitution_model: {law: thornton, yield_velocity: " << num(p.yieldVelocity) << "}";
            y << "}\n";
        }
        if (!groups.empty() || !extraParticles.empty()) {
            y << "particles:\n";
            for (const ListGroup& g : groups) {
                y << "  - list:\n      material: " << g.material << "\n      spheres:\n";
                for (const SphereSpec& s : g.spheres)
                    y << "        - {position: " << vec(s.x) << ", radius: " << num(s.r) << ", velocity: " << vec(s.v)
                      << ", angular_velocity: " << vec(s.w) << "}\n";
            }
            y << extraParticles;
        }
        if (!planes.empty()) {
            y << "tools:\n";
            for (const PlaneSpec& p : planes)
                y << "  - {name: " << p.name << ", material: " << p.material << ", plane: {normal: " << vec(p.normal)
                  << "}, position: " << vec(p.position) << "}\n";
        }
        return y.str();
    }

    Scene scene() const { return parseSceneString(yaml(), "tests/virtual.yaml"); }
};

// ---- closed-form reference quantities (docs/physics.md: Hertz–Mindlin, Chung & Ooi) --------------------

inline double sphereMass(double rho, double r) { return rho * 4.0 / 3.0 * kPi * r * r * r; }

/// E* = 1/[(1−ν_i²)/E_i + (1−ν_j²)/E_j]
inline double eStar(const MaterialSpec& a, const MaterialSpec& b) {
    return 1.0 / ((1 - a.nu * a.nu) / a.E + (1 - b.nu * b.nu) / b.E);
}
/// G* = 1/[2(2−ν_i)(1+ν_i)/E_i + 2(2−ν_j)(1+ν_j)/E_j]
inline double gStar(const MaterialSpec& a, const MaterialSpec& b) {
    return 1.0 / (2 * (2 - a.nu) * (1 + a.nu) / a.E + 2 * (2 - b.nu) * (1 + b.nu) / b.E);
}

/// Elastic Hertz impact at relative normal speed V (Johnson 1985, §11.4, eqs. 11.23–11.24).
struct HertzImpact {
    double deltaMax;  ///< (15 m* V² / (16 E* sqrt(R*)))^(2/5) [m]
    double forceMax;  ///< (4/3) E* sqrt(R*) δ_max^(3/2) [N]
    double duration;  ///< 2.8683 (m*² / (R* E*² V))^(1/5) [s]
};
/// Force-weighted mean overlap of an elastic Hertz impact in units of δ_max:
/// κ = ∫F δ dt / (δ_max ∫F dt) = 0.8176, by quadrature of the Hertz impact (x'' = −x^{3/2}) in the
/// turning-point substitution x = x_max (1 − s²). A torque lever c = R − δ/2 therefore transmits on
/// average (1 − κ δ_max/(2R)) of the rigid-body (lever R) angular impulse.
constexpr double kHertzMeanOverlapFraction = 0.8176;

inline HertzImpact hertzImpact(double eS, double rS, double mS, double V) {
    HertzImpact h;
    h.deltaMax = std::pow(15.0 * mS * V * V / (16.0 * eS * std::sqrt(rS)), 0.4);
    h.forceMax = 4.0 / 3.0 * eS * std::sqrt(rS) * std::pow(h.deltaMax, 1.5);
    h.duration = 2.8683 * std::pow(mS * mS / (rS * eS * eS * V), 0.2);
    return h;
}

// ---- running one contact ------------------------------------------------------------------------------

struct ImpactRecord {
    bool contacted = false;  ///< the overlap became positive
    bool separated = false;  ///< ... and then non-positive again
    double tStart = std::numeric_limits<double>::quiet_NaN();  ///< zero crossing of δ(t), linear interpolation
    double tEnd = std::numeric_limits<double>::quiet_NaN();
    double maxOverlap = 0;  ///< over the sampled steps [m]
    double maxForce = 0;    ///< largest value of force() over the sampled steps [N]
    long long steps = 0;
    double duration() const { return tEnd - tStart; }
};

/// Steps sim (prepare() is called here) until overlap() has been positive and then ≤ 0 again, i.e. one
/// complete contact, or until maxSteps. overlap() and force() are read after every step; the state the
/// caller reads afterwards is the first free-flight state after separation (no other force acts when
/// gravity is off, so its velocities are the rebound velocities).
template <class OverlapFn, class ForceFn>
ImpactRecord runImpact(Simulation& sim, OverlapFn overlap, ForceFn force, long long maxSteps) {
    ImpactRecord r;
    sim.prepare();
    const double dt = sim.world().dt;
    double dPrev = overlap();
    for (long long k = 0; k < maxSteps; ++k) {
        sim.step();
        ++r.steps;
        const double d = overlap();
        const double t = sim.world().time;
        if (!r.contacted && d > 0) {
            r.contacted = true;
            r.tStart = (t - dt) + dt * (-dPrev) / (d - dPrev);
        }
        if (r.contacted) {
            if (d > r.maxOverlap) r.maxOverlap = d;
            const double f = force();
            if (f > r.maxForce) r.maxForce = f;
            if (d <= 0) {
                r.separated = true;
                r.tEnd = (t - dt) + dt * dPrev / (dPrev - d);
                break;
            }
        }
        dPrev = d;
    }
    return r;
}

/// Normal force the tool contacts of particle i exert along their normals [N].
inline double toolNormalForce(const World& w, int i) {
    double f = 0;
    for (const ToolContact& c : w.toolContacts[i])
        if (c.active) f += c.force.dot(c.normal);
    return f;
}

}  // namespace rasp::phys
