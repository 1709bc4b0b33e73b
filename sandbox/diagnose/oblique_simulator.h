#pragma once
// The oblique-impact experiment as a function for fitting (docs/diagnose.md, kind `oblique_impact`): the
// baseline scene's one sphere strikes its one plane tool at speed V and incidence θ from the plate
// normal, without spin, and the rebound is read when the contact has ended: the ratios of the centre's
// tangential and normal velocity to the incoming ones, the rebound angles of the centre and of the
// contact point, and the spin, as Kharaz, Gorham & Salman (2001, Powder Technol. 120, 281) measured them.
//
// Why in-process, and why without gravity: a trial is one contact of ≈ 10 µs; Simulation::step at the
// scene's dt resolves it in ≈ 1000 steps. Gravity changes the velocities by g t_c ≈ 1e-4 m/s during the
// contact, 3e-5 of V at 3.9 m/s; the experiment's velocities are likewise taken just before and after
// contact (the strobe images are fitted to straight lines), so the trial switches gravity off.
// The sphere starts half a step of normal travel above the plane, so every contact starts at the same
// phase of a step. The scene must have exactly one free sphere (no clumps) and one static plane tool.
#include <memory>
#include <optional>
#include <vector>

#include "contact_models/contact_types.h"
#include "sandbox/scene/scene.h"

namespace rasp {

class Simulation;

/// A candidate model: changes applied to the sphere–plate pair of the baseline. Unset = the scene's value.
struct ObliqueModel {
    std::optional<double> friction;                  ///< μ [-]
    std::optional<double> restitution;               ///< e [-]
    std::optional<double> tangentialStiffnessRatio;  ///< κ = S_t/S_n [-]
    std::optional<double> rollingFriction;           ///< μ_r [-]
};

/// The rebound of one trial (angles from the plate normal; the tangential direction is the incoming one).
struct ObliqueRebound {
    double vtRatio = 0;          ///< v_t'/v_t (NaN at normal incidence) [-]
    double vnRatio = 0;          ///< −v_n'/v_n [-] (the normal restitution)
    double reboundAngleDeg = 0;  ///< atan(v_t'/v_n') of the centre [deg]
    double contactReboundAngleDeg = 0;  ///< the same for the contact point, v_t' − ω' r [deg]
    double spin = 0;             ///< ω' about n × t, positive in the sense of rolling forward [rad/s]
    long long steps = 0;
};

class ObliqueSimulator {
public:
    /// Checks the scene (one sphere, one static plane tool, their pair) and builds `slots` simulations
    /// with gravity off. Throws InputError naming the scene.
    ObliqueSimulator(const Scene& baseline, int slots);

    ~ObliqueSimulator();
    ObliqueSimulator(const ObliqueSimulator&) = delete;
    ObliqueSimulator& operator=(const ObliqueSimulator&) = delete;

    /// The sphere–plate coefficients of a model (makePairCoeffs: the damping fitted to e, the Mindlin or κ
    /// spring). Computed once per model, not per trial: the damping's calibration integrates the contact.
    PairCoeffs coefficients(const ObliqueModel& model) const;
    /// One trial at incidence θ [deg] in [0, 90) and speed V [m/s] with the model's coefficients, at the
    /// scene's dt divided by `refine`, on the simulation of `slot` (0 ≤ slot < slots()): calls on different
    /// slots may run at once.
    ObliqueRebound run(double incidenceDeg, double speed, const PairCoeffs& c, int refine, int slot) const;
    int slots() const { return int(sims_.size()); }

    const PairDef& baselinePair() const { return scene_.pairs[pairIndex_]; }
    double radius() const { return radius_; }
    double mass() const { return mass_; }
    double gravity() const { return scene_.gravity.norm(); }

private:
    Scene scene_;
    std::vector<std::unique_ptr<Simulation>> sims_;  ///< one per slot: building one per trial cost more than the trial
    size_t pairIndex_ = 0;
    double radius_ = 0, mass_ = 0;
};

}  // namespace rasp
