#include "sandbox/diagnose/incline_simulator.h"

#include <algorithm>
#include <cmath>

#include "sandbox/core/errors.h"
#include "sandbox/engine/simulation.h"

namespace rasp {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kEarlySlip = 1e-6;     ///< a fast pass stops once the body moved this far [m]
constexpr double kMinSlopeAccel = 3.5;  ///< a' lower bound in the lag estimate [m/s² per rad] (header)
constexpr double kLagSafety = 1.5;      ///< restart this many lags before the fast detection
constexpr double kMaxTiltDeg = 25.0;    ///< give up after this much tilt: no onset [deg]
constexpr int kStepFactor = 16;         ///< largest fitting step = scene dt × this (header)

/// Worst-case tilt [rad] between the onset and the body having slid `s` at tilt rate r [rad/s].
double detectionLag(double s, double r) { return std::cbrt(6.0 * s * r * r / kMinSlopeAccel); }

/// The dynamic state of a world (what a step changes), for rewinding to a snapshot in memory.
struct WorldState {
    std::vector<Vec3> x, v, omega, force, torque;
    std::vector<std::vector<ToolContact>> toolContacts;
    std::vector<Clump> clumps;
    double delta = 0;  ///< tilt [rad] at the snapshot
    void save(const World& w, double d) {
        x = w.x; v = w.v; omega = w.omega; force = w.force; torque = w.torque;
        toolContacts = w.toolContacts;
        clumps = w.clumps;
        delta = d;
    }
    void restore(World& w) const {
        w.x = x; w.v = v; w.omega = omega; w.force = force; w.torque = torque;
        w.toolContacts = toolContacts;
        w.clumps = clumps;
    }
};
/// Period [s] of the fastest mode of the body resting on the plate: the normal spring
/// k_n' = 2 E* sqrt(R δ) (dF/dδ of Hertz) at the rest overlap δ of the load per sphere plus the
/// cohesive pull (4/3 E* sqrt(R) δ^{3/2} = W_c + k_c π R δ, bisection), against the body's mass (the
/// clump members' m*), times 1.5 for the tangential and rolling springs (ω_r = sqrt(2.5 k_t/m) ≈ 1.3 ω_n
/// for a sphere with k_t/k_n' = 4G*/E* ≈ 0.7).
double restingContactPeriod(const Scene& sc, const World& w) {
    const Clump& c = w.clumps[0];
    const int i = c.members[0];
    const Tool& t = w.tools[0];
    const PairCoeffs& p = w.pair(w.material[size_t(i)], t.material);
    const double r = w.radius[size_t(i)];
    const double wc = c.mass * w.gravity.norm() / double(c.members.size());
    const double kh = 4.0 / 3.0 * p.eStar * std::sqrt(r), kc = p.cohesionEnergyDensity * kPi * r;
    double lo = 0, hi = 1e-9;
    while (kh * std::pow(hi, 1.5) - kc * hi < wc) hi *= 2;
    for (int it = 0; it < 100; ++it) {
        const double mid = 0.5 * (lo + hi);
        (kh * std::pow(mid, 1.5) - kc * mid < wc ? lo : hi) = mid;
    }
    const double kn = 2.0 * p.eStar * std::sqrt(r * hi);
    (void)sc;
    return 2 * kPi / (1.5 * std::sqrt(kn / c.mass));
}
}  // namespace

InclineSimulator::InclineSimulator(const Scene& baseline) : scene_(baseline) {
    const ExperimentDef& e = scene_.experiment;
    if (e.kind != ExperimentDef::Kind::InclinedPlane)
        throw InputError(scene_.file + ": diagnose incline needs a scene with experiment.inclined_plane (the body, "
                         "the tilting plate and the slip distance)");
    clump_ = -1;
    for (size_t c = 0; c < scene_.clumps.size(); ++c)
        if (scene_.clumps[c].name == e.clump) clump_ = int(c);
    if (clump_ < 0 || scene_.clumps.size() != 1 || !scene_.particles.empty())
        throw InputError(scene_.file + ": diagnose incline needs exactly one body, the clump '" + e.clump +
                         "' of experiment.inclined_plane, and no other particles");
    tool_ = -1;
    for (size_t t = 0; t < scene_.tools.size(); ++t)
        if (scene_.tools[t].name == e.tool) tool_ = int(t);
    if (tool_ < 0 || scene_.tools.size() != 1)
        throw InputError(scene_.file + ": diagnose incline needs exactly one tool, the plate '" + e.tool + "'");
    const ToolDef& plate = scene_.tools[size_t(tool_)];
    if (plate.shape != ToolDef::Shape::Plane || !plate.rotation.enabled || plate.translation.enabled)
        throw InputError(scene_.file + ": tool '" + plate.name +
                         "': diagnose incline needs a plane tool that tilts (motion.rotation only)");
    const ClumpDef& body = scene_.clumps[size_t(clump_)];
    bool found = false;
    for (size_t k = 0; k < scene_.pairs.size(); ++k) {
        const PairDef& p = scene_.pairs[k];
        if ((p.materialA == body.material && p.materialB == plate.material) ||
            (p.materialB == body.material && p.materialA == plate.material)) {
            pair_ = p;
            pairIndex_ = k;
            found = true;
        }
    }
    if (!found)
        throw InputError(scene_.file + ": no interaction for the pair [" + body.material + ", " + plate.material + "]");
    canRoll_ = body.spheres.size() == 1;
    slip_ = e.slipDistance;
    rateDegPerS_ = plate.rotation.rpm * 360.0 / 60.0;
    restTime_ = plate.rotation.start;
    if (!(rateDegPerS_ > 0))
        throw InputError(scene_.file + ": tool '" + plate.name + "': the tilt rate (motion.rotation.rpm) must be positive");
    const Simulation sim(scene_);
    const World& w = sim.world();
    sceneMass_ = w.clumps[0].mass;
    const Tool& t = w.tools[size_t(tool_)];
    const Vec3 n = t.pose.rotation * t.planeNormalLocal;
    const Vec3 up = -w.gravity.normalized();
    startAngleDeg_ = std::acos(std::clamp(n.dot(up), -1.0, 1.0)) * 180.0 / kPi;
    maxTiltDeg_ = kMaxTiltDeg;
    step_ = scene_.time.dt * kStepFactor;
}

Scene InclineSimulator::trialScene(double massKg) const {
    Scene sc = scene_;
    PairDef& p = sc.pairs[pairIndex_];
    if (model_.friction) {
        // μ_k keeps its ratio to μ_s when the scene has one (a recalibrated μ_s shifts both).
        if (p.kineticFriction) p.kineticFriction = *p.kineticFriction * (*model_.friction / p.friction);
        p.friction = *model_.friction;
    }
    if (model_.kineticFriction) {
        p.kineticFriction = std::min(*model_.kineticFriction, p.friction);
        if (!(p.weakeningDistance > 0)) p.weakeningDistance = model_.weakeningDistance;
    }
    if (model_.cohesionEnergyDensity) p.cohesionEnergyDensity = *model_.cohesionEnergyDensity;
    if (model_.rollingFriction) p.rollingFriction = *model_.rollingFriction;
    if (massKg > 0) sc.clumps[size_t(clump_)].mass = massKg;
    sc.tools[size_t(tool_)].rotation.enabled = false;  // the plate stays; gravity turns (header)
    return sc;
}

InclineRun InclineSimulator::run(double massKg, double afterOnset) const {
    const RotationDef tilt = scene_.tools[size_t(tool_)].rotation;
    const Scene sc = trialScene(massKg);
    Simulation sim(sc);
    World& w = sim.world();
    // Step: ≤ 1/16 of the period of the stiffest resting-contact mode (header), which cohesion stiffens.
    const double h = std::min(step_, restingContactPeriod(sc, w) / 16.0);
    w.dt = h;
    const Tool& plate = w.tools[size_t(tool_)];
    const Vec3 n = plate.pose.rotation * plate.planeNormalLocal;
    const Vec3 axis = tilt.axis.normalized();
    const Vec3 g0 = w.gravity;
    auto setTilt = [&](double delta) { w.gravity = Eigen::AngleAxisd(-delta, axis) * g0; };
    auto angle = [&]() { return std::acos(std::clamp(n.dot(-w.gravity.normalized()), -1.0, 1.0)); };
    Vec3 ref = Vec3::Zero();
    auto slide = [&]() {  // in-plane displacement from ref
        Vec3 d = w.clumps[0].x - ref;
        return Vec3(d - d.dot(n) * n);
    };
    InclineRun out;
    sim.prepare();
    const long long restSteps = std::llround(restTime_ / h);
    for (long long k = 0; k < restSteps; ++k) sim.step();
    out.steps += restSteps;
    ref = w.clumps[0].x;

    const double omega = rateDegPerS_ * kPi / 180.0;  // [rad/s]
    const double maxDelta = maxTiltDeg_ * kPi / 180.0;
    const double rates[3] = {16 * omega, 4 * omega, omega};
    WorldState start;
    start.save(w, 0.0);
    std::vector<WorldState> snaps;
    for (int level = 0; level < 3; ++level) {
        const bool last = level == 2;
        const double r = rates[level];
        start.restore(w);
        double delta = start.delta;
        setTilt(delta);
        snaps.clear();
        const double lag = detectionLag(kEarlySlip, r);
        const double snapEvery = 0.5 * lag;
        double nextSnap = delta;
        double nextSample = std::ceil(delta / omega / curveStep - 1e-9) * curveStep;  // last pass: t = Δ/ω
        double tPrev = delta / omega, sPrev = 0;
        bool detected = false;
        while (delta < maxDelta) {
            if (!last && delta >= nextSnap) {
                snaps.emplace_back();
                snaps.back().save(w, delta);
                nextSnap = delta + snapEvery;
            }
            delta += r * h;
            setTilt(delta);
            sim.step();
            ++out.steps;
            const Vec3 d = slide();
            if (!last) {
                if (d.norm() >= kEarlySlip) { detected = true; break; }
                continue;
            }
            // Last pass: the slide curve, s along the current down-slope direction.
            const Vec3 down = (w.gravity - w.gravity.dot(n) * n).normalized();
            const double s = d.dot(down), t = delta / omega;
            while (nextSample <= t + 1e-12) {
                const double a = t > tPrev ? (nextSample - tPrev) / (t - tPrev) : 1.0;
                out.t.push_back(nextSample);
                out.s.push_back(sPrev + a * (s - sPrev));
                nextSample += curveStep;
            }
            tPrev = t;
            sPrev = s;
            if (!out.complete && d.norm() >= slip_) {
                out.complete = true;
                out.onsetAngleDeg = angle() * 180.0 / kPi;
                out.onsetTime = t;
                if (afterOnset <= 0) break;
            }
            if (out.complete && t >= out.onsetTime + afterOnset) break;
        }
        if (last) break;
        if (!detected) {  // no motion up to the cap: the last pass would not find any either
            out.complete = false;
            return out;
        }
        // Restart the next, slower pass from the latest snapshot well before the detection.
        const double target = delta - kLagSafety * lag;
        for (auto it = snaps.rbegin(); it != snaps.rend(); ++it)
            if (it->delta <= target) { start = *it; break; }
    }
    if (!out.complete) out.onsetAngleDeg = angle() * 180.0 / kPi;
    return out;
}

}  // namespace rasp
