#pragma once
// The simulator as a function for fitting: the baseline scene's single particle released from rest at
// a given point, run in-process (no output files), its centre sampled at given times. The candidate
// causes of `sandbox diagnose` change the model through DropModel (restitution of the particle–tool
// pair, Thornton velocity-dependent restitution, fluid drag) — the same scene keys a user can set.
//
// Speed. A drop of 0.13 s at the scene's dt = 1e-6 s costs ≈ 0.6 s through Simulation::step; a fit
// needs hundreds of drops. In free flight, far from every tool, the forces are gravity (constant) and
// drag (smooth in v), and velocity Verlet is exact for a constant force, so the time step may grow
// there: the driver steps with h ≤ h_flight and lands exactly on the sample times and half a contact step of travel before the plate, so that
// every contact starts at the same phase of a step. Contacts are stepped at the scene's dt / 4 (the
// default of setContactRefine): the DEM's realised restitution converges to its input only to first
// order in dt (the δ^{1/4} dashpot is not smooth at first touch): at the scene's dt (≈ 100 steps per
// contact) e = 0.65 comes out as 0.6492, at dt/4 as 0.6498 — a tracker at 2000 fps resolves 1e-4 in e.
// The remaining error is estimated by the diagnosis (a second run at dt/8) and added to the noise.
// h_flight = 2e-4 s: with drag (a velocity-dependent force, for which Verlet is first order) the
// position error against an RK4 reference at 1e-6 s is 1.0 µm over a 0.1 s fall
// (tests/test_diagnose.cpp), 5 % of a tracker's noise. The scene must therefore have one free
// particle and only static plane tools; anything else is an InputError.
// A model with a low restitution brings the particle to rest on the plate within the data's time
// span; resolving that resting contact at the scene's dt would cost millions of steps, so a particle
// in sustained contact (2000 steps, ≈ 25 contact durations) and slower than 1 mm/s is taken to be at
// rest and keeps its position for the remaining samples (on a static plane nothing else can happen).
// Likewise a particle that touches the plate too slowly to rise more than 1 µm again (v² / 2g < 1 µm)
// is at rest where it touched: the simulator resolves positions to 1 µm (5 % of a typical tracker's
// noise), and a restitution that rises towards 1 at low speed (Thornton's law below v_y) would
// otherwise make an endless sequence of ever smaller bounces cost millions of contact steps.
#include <memory>
#include <optional>
#include <vector>

#include "sandbox/scene/scene.h"

namespace rasp {

class Simulation;

/// A candidate model: changes applied to the baseline scene. Unset = the scene's value.
struct DropModel {
    std::optional<double> restitution;    ///< e_0 of every particle–tool pair [-]
    std::optional<double> yieldVelocity;  ///< Thornton v_y [m/s] of every particle–tool pair (> 0)
    std::optional<FluidDef> fluid;        ///< surrounding fluid (drag)
};

/// Simulated centre positions at the requested times.
struct DropTrajectory {
    std::vector<double> x, z;  ///< [m]
    std::vector<double> impactSpeeds;  ///< normal speed at each first touch of a tool [m/s]
    double firstImpactTime = 1e300;    ///< time of the first touch [s] (1e300: none)
};

class DropSimulator {
public:
    /// Checks the scene (one free particle, static plane tools) and builds one Simulation per OpenMP
    /// thread. Throws InputError.
    explicit DropSimulator(const Scene& baseline);
    ~DropSimulator();
    DropSimulator(const DropSimulator&) = delete;
    DropSimulator& operator=(const DropSimulator&) = delete;

    /// Applies a candidate model to every per-thread simulation (call outside parallel regions).
    void setModel(const DropModel& model);
    /// Release from rest at (x0, y_scene, z0) [m]; positions at `times` (ascending, ≥ 0) [s].
    /// Thread-safe across different `thread` slots (0 ≤ thread < threads()).
    DropTrajectory run(double x0, double z0, const std::vector<double>& times, int thread) const;
    int threads() const { return int(sims_.size()); }
    /// Contacts are stepped at scene dt / refine (default 4, see the header).
    void setContactRefine(int refine) { contactRefine_ = refine; }
    int contactRefine() const { return contactRefine_; }
    double radius() const;          ///< particle radius [m]
    double gravityZ() const;        ///< g_z of the scene [m/s²]
    double baselineRestitution() const;  ///< the scene's e of the particle and the first tool [-]
    const Scene& scene() const { return scene_; }

private:
    Scene scene_;
    std::vector<std::unique_ptr<Simulation>> sims_;
    int particleMaterial_ = 0;
    int contactRefine_ = 4;
};

}  // namespace rasp
