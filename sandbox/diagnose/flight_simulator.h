#pragma once
// The simulator as a function for fitting flight tracks (`sandbox diagnose`, kind flow_tracks): spheres
// of the baseline scene's particle (radius, material, hence mass) launched from given states and flown
// through Simulation — the scene's gravity, the scene's `fluid` or a candidate's — with their centres
// sampled at given times. Nothing else of the scene takes part: a flight segment touches no tool and no
// other particle by definition (a track that hits something is not a flight segment), so tools, clumps
// and the other particles are left out.
//
// Which particle. Tracks do not say which particle they follow, so the baseline scene must have one
// particle kind: every free sphere of the same radius (to 1e-9 relative) and material, and no clumps.
// Anything else is an InputError naming the radii and materials found (a scene with a size
// distribution needs a baseline scene made of the tracked size, e.g. a launch scene).
//
// Many flights in one Simulation. The flights of a batch are independent spheres of one World, placed
// on a grid far apart: gravity is uniform and the fluid still, so the motion does not depend on where
// a flight starts and the result is shifted back to its start. The spacing exceeds the largest travel
// of the batch and the neighbour skin is set so that no pair is ever listed (no contact, no rebuild):
// every sphere moves as a lone sphere would; the layout is that of the whole batch, so results do not
// depend on the thread count (bit-identical). A batch is split over worker threads round-robin
// (one Simulation each).
//
// Step. Fixed h = kFlightStep (1e-5 s) in place of the scene's contact-resolving dt (no contacts in
// flight). Velocity Verlet is exact for gravity alone; drag depends on the velocity, and the step loop
// evaluates it at the half-step velocity, which makes it first order in h: against an RK4 reference at
// 1 µs the position error is ≈ 1 µm over 40 ms for a 0.5 mm ice sphere at 4 m/s, whose drag is about
// its weight (tests/test_flow_diagnosis.cpp). Samples between steps come from the cubic Hermite
// interpolant of the positions and velocities at the two ends of the step (error O(h⁴ x⁗), < 1e-12 m).
#include <optional>
#include <vector>

#include "sandbox/scene/scene.h"
#include "sandbox/core/types.h"

namespace rasp {

/// Initial state of one flight at its time 0.
struct FlightStart {
    Vec3 x0 = Vec3::Zero();  ///< centre [m]
    Vec3 v0 = Vec3::Zero();  ///< velocity [m/s]
};

class FlightSimulator {
public:
    /// Checks the scene (one particle kind, see the header). Throws InputError.
    explicit FlightSimulator(const Scene& baseline);

    /// The surrounding fluid of the flights (nullopt: vacuum); the scene's own `fluid` at construction.
    void setFluid(const std::optional<FluidDef>& fluid) { fluid_ = fluid; }
    const std::optional<FluidDef>& fluid() const { return fluid_; }

    /// Centres at `times[i]` (ascending, ≥ 0, relative to the start) of each flight i. Deterministic and
    /// independent of `threads` (worker threads, ≥ 1).
    std::vector<std::vector<Vec3>> run(const std::vector<FlightStart>& starts,
                                       const std::vector<const std::vector<double>*>& times, int threads) const;

    double radius() const { return radius_; }
    double mass() const { return mass_; }
    const Vec3& gravity() const { return gravity_; }
    const std::string& material() const { return material_; }
    void setStep(double h) { step_ = h; }
    double step() const { return step_; }
    const Scene& scene() const { return baseline_; }

private:
    std::vector<std::vector<Vec3>> runChunk(const std::vector<FlightStart>& starts,
                                            const std::vector<const std::vector<double>*>& times,
                                            const std::vector<Vec3>& origin, double skin) const;
    Scene baseline_;
    Scene flight_;  ///< the baseline without tools, clumps, cameras, metrics, experiment, settling
    double radius_ = 0, mass_ = 0;
    Vec3 gravity_ = Vec3::Zero();
    std::string material_;
    std::optional<FluidDef> fluid_;
    double step_ = 1e-5;
};

constexpr double kFlightStep = 1e-5;  ///< default flight step [s] (see the header)

}  // namespace rasp
