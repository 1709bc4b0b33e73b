#pragma once
// The inclined-plane experiment as a function for fitting (docs/diagnose.md, kind `incline`): the
// baseline scene's body (a clump: the three-sphere sled, or a one-sphere clump that can roll) on its
// tilting plane tool, run in-process with a candidate model, returning the protocol's incipient-motion
// angle (the plate angle when the body has slid `slip_distance` along the plate, as
// experiment.inclined_plane reports it) and the slide s(t) down the slope.
//
// Why it is not simply Simulation::step over the scene (millions of steps for one tilt, tens of seconds):
//  * Frame. The plate is held at its initial pose and gravity is turned about the tilt axis by −Δ(t):
//    in the plate's frame that is the same loading. The fictitious forces the real rotation adds are
//    ω² L ≈ (3.5e-3 rad/s)² · 5 mm ≈ 6e-8 m/s² and L dω/dt = 0 (constant rate), 1e-8 of g.
//  * Quasi-static fast-forward. Before the onset the body sticks and its state is the elastic
//    equilibrium of the current tilt, independent of how fast (≪ the contact's natural frequency) it
//    got there. So the tilt runs in a cascade of rates 16ω, 4ω, ω: each fast pass stops once the body
//    moved 1 µm (≈ 100× its elastic tangential displacement) and the next, slower pass restarts from a
//    snapshot taken at least 1.5 × the fast pass's worst-case detection lag before that angle (lag
//    Δθ = (6 s ω²/a')^{1/3}, the slide s = a' ω τ³/6 of a body whose acceleration grows as a' Δθ,
//    a' ≥ 3.5 m/s² for sliding or rolling, μ ≤ 1). Only the last pass, at the scene's rate ω, sees the
//    onset and the slide, so the angle keeps the protocol's own detection lag (0.05° for μ_k = μ_s).
//  * Step. The body rests in persistent contacts whose period is far longer than the scene's dt, which
//    the impact check set for 1 cm/s impacts. The fit steps at min(step(), T/16), T the period of the
//    stiffest resting mode (normal spring at the rest overlap with the cohesive pull, ×1.5 for the
//    tangential and rolling springs): 3.1e-5 s (10 dt) for the sled, 1.8e-5 s for the 1 mm sphere.
//    The sled's onset angle moves by 5e-6° between dt and 10 dt (measured); the diagnosis estimates the
//    numerical error by running the baseline again at half the step and adds it to the noise.
// The scene must have one clump, one rotating plane tool and an experiment.inclined_plane entry;
// anything else is an InputError.
#include <optional>
#include <string>
#include <vector>

#include "sandbox/scene/scene.h"

namespace rasp {

/// A candidate model: changes applied to the body–plate pair of the baseline. Unset = the scene's value.
struct InclineModel {
    std::optional<double> friction;               ///< μ_s [-]
    std::optional<double> kineticFriction;        ///< μ_k [-] (clamped to ≤ μ_s)
    /// D_c used with kineticFriction when the scene's pair has none [m]: 1 µm, far below what an incline
    /// camera resolves (the slide reaches 1 µm within ≈ 5 ms of the onset), far above the nanometre
    /// micro-slip of a body that still sticks (contact_models/hertz_mindlin.h).
    double weakeningDistance = 1e-6;
    std::optional<double> cohesionEnergyDensity;  ///< k_c [J/m³]
    std::optional<double> rollingFriction;        ///< μ_r [-]
};

/// One simulated trial.
struct InclineRun {
    double onsetAngleDeg = 0;   ///< plate angle when the body had slid slip_distance [deg]
    double onsetTime = 0;       ///< time since the tilt started, at the plate's rate [s]
    bool complete = false;      ///< false: no onset before max_angle_deg of tilt
    std::vector<double> t, s;   ///< slide curve: time since the tilt started [s], displacement down the
                                ///< slope from the position at the tilt start [m], every curveStep
    long long steps = 0;        ///< DEM steps taken
};

class InclineSimulator {
public:
    explicit InclineSimulator(const Scene& baseline);

    void setModel(const InclineModel& m) { model_ = m; }
    /// Runs one trial with the body's mass set to massKg (≤ 0: the scene's). After the onset the slide
    /// continues for `afterOnset` seconds (0: stop at the onset). Thread-safe (each call builds its own
    /// Simulation from the scene).
    InclineRun run(double massKg, double afterOnset) const;

    double step() const { return step_; }
    void setStep(double h) { step_ = h; }
    double sceneMass() const { return sceneMass_; }
    double startAngleDeg() const { return startAngleDeg_; }
    double rateDegPerS() const { return rateDegPerS_; }
    double slipDistance() const { return slip_; }
    bool canRoll() const { return canRoll_; }     ///< the body is a single sphere
    const PairDef& baselinePair() const { return pair_; }
    static constexpr double curveStep = 1e-3;     ///< slide-curve sample interval [s]

private:
    /// The scene of one trial: the model's pair keys, the body mass (≤ 0: the scene's), the plate's
    /// rotation disabled.
    Scene trialScene(double massKg) const;

    Scene scene_;
    InclineModel model_;
    PairDef pair_;
    size_t pairIndex_ = 0;
    int clump_ = 0, tool_ = 0;
    double step_ = 0;
    double sceneMass_ = 0;
    double startAngleDeg_ = 0, rateDegPerS_ = 0, maxTiltDeg_ = 0, restTime_ = 0, slip_ = 0;
    bool canRoll_ = false;
};

}  // namespace rasp
