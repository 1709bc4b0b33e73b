#pragma once
// The data a contact kernel sees and returns. Kernels are stateless functions: geometry and the
// per-contact history in, forces out. The host (sandbox/) owns the history storage and decides which
// pairs touch; kernels never see Bullet, particles arrays or I/O.
#include "sandbox/core/types.h"

namespace rasp {

/// Per material pair, derived once from the materials and the pair's interaction entry.
/// Formulas: docs/physics.md, "Hertz–Mindlin equations" (as in LIGGGHTS `hertz tangential history`).
struct PairCoeffs {
    double eStar = 0;           ///< E* = 1/[(1−ν_i²)/E_i + (1−ν_j²)/E_j] [Pa]
    double gStar = 0;           ///< G* = 1/[2(2−ν_i)(1+ν_i)/E_i + 2(2−ν_j)(1+ν_j)/E_j] [Pa]
    double beta = 0;            ///< damping β [-] (≤ 0), fitted to e (restitution_calibration.h)
    double friction = 0;        ///< μ [-]
    double rollingFriction = 0; ///< μ_r [-]
    // Derived once per pair so the per-contact kernel does fewer square roots:
    double dampFactor = 0;      ///< −2 sqrt(5/6) β [-]: γ_n = dampFactor · sqrt(S_n m*)
    double tangentDampRatio = 0;///< sqrt(S_t/S_n) = sqrt(4 G*/E*) [-]: γ_t = γ_n · this
    // Velocity-dependent restitution (restitution_law.h); yieldVelocity = 0: constant e, β above.
    double restitution = 0;     ///< e_0 [-], the pair's input restitution
    double yieldVelocity = 0;   ///< Thornton (1997) v_y [m/s]; > 0 turns e(v) = e_0 · e_Th(v) on
    // Slip-weakening friction (hertz_mindlin.h): the Coulomb coefficient falls from μ_s = friction to
    // μ_k over the slip D_c since the contact last stuck. makePairCoeffs sets μ_k = μ_s and 1/D_c = 0
    // when the pair has no `kinetic_friction`.
    double kineticFriction = 0;     ///< μ_k [-], 0 ≤ μ_k ≤ μ_s
    double invWeakeningDistance = 0;///< 1/D_c [1/m]
    // Cohesion (hertz_mindlin_epsd2.h): an attractive normal force k_c · π R* δ (SJKR-type).
    double cohesionEnergyDensity = 0;  ///< k_c [J/m³ = N/m²]; 0 = no cohesion
    // Tangential stiffness ratio (hertz_mindlin.h stiffness()): S_t = κ S_n instead of Mindlin's 8 G* sqrt(R* δ).
    double tangentialStiffnessRatio = 0;  ///< κ = S_t/S_n [-]; 0 = Mindlin's 4 G*/E* from the materials
};

/// Geometry and kinematics of one contact, i against j (j may be a tool). Normal points from j to i.
struct ContactGeometry {
    Vec3 normal;      ///< unit, from j towards i
    double overlap;   ///< δ > 0 [m]
    double rEff;      ///< R* [m] (r_i for a wall)
    double mEff;      ///< m* [kg] (m_i for a wall)
    double leverI;    ///< c_i: distance from i's centre to the contact point [m]
    double leverJ;    ///< c_j [m] (0 for a tool; the host computes tool moments from the point)
    Vec3 vRel;        ///< velocity of i's material point minus j's at the contact point [m/s]
    Vec3 omegaRel;    ///< ω_i − ω_j [rad/s]
};

/// Per-contact history owned by the host; a kernel reads and updates it. Default-constructed (ContactHistory{})
/// when a contact opens.
struct ContactHistory {
    Vec3 shear = Vec3::Zero();   ///< tangential spring displacement s [m]
    Vec3 rolling = Vec3::Zero(); ///< EPSD2 rolling spring moment M_r [N·m]
    // Set at first touch of a damped pair (hertz_mindlin_epsd2.h); dampFactor < 0 marks a new contact.
    double dampFactor = -1;      ///< −2 sqrt(5/6) β of this contact, β for its impact speed and step [-]
    double onsetOverlap = 0;     ///< overlap first detected, the origin of the contact's overlap [m]
    double slip = 0;             ///< slip since the contact last stuck [m] (kept only for slip-weakening pairs)
};

/// Forces of one contact. The host applies force to i and −force to j.
struct ContactForce {
    Vec3 force;    ///< total force on i [N]
    Vec3 torqueI;  ///< torque on i about its centre [N·m]
    Vec3 torqueJ;  ///< torque on j about its centre, using leverJ [N·m]
    Vec3 coupleJ;  ///< the pure couple on j (rolling resistance) for hosts that take moments elsewhere
    double normalForce;  ///< normal force magnitude, ≥ 0 [N]
};

}  // namespace rasp
