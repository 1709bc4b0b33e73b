#pragma once
// Damping that reproduces the input restitution when the normal force may not pull.
//
// With γ_n = −2 sqrt(5/6) β sqrt(S_n m*), β = ln e / sqrt(ln² e + π²) (docs/physics.md, "Restitution") the rebound
// speed ratio equals e only if the normal force is allowed to turn attractive just before separation.
// An attractive normal force is an artefact of the dashpot (non-cohesive grains cannot pull), and it
// breaks Coulomb friction: the tangential impulse μ∫|F_n|dt exceeds μ times the normal impulse
// (1+e) m v by 3 % at e = 0.5 and 21 % at e = 0.2, so oblique impacts miss the rigid-body sliding
// limit of Chung & Ooi (2011) test 4. We therefore clamp F_n ≥ 0 and pick the damping coefficient that
// gives the input e for the clamped law (Thornton, Cummins & Cleary 2013 describe the same effect and
// fit a polynomial; we solve for it numerically instead).
//
// Why one number suffices: in units of the Hertz time scale the clamped contact obeys
//   x'' = −max(0, x^{3/2} + ζ x^{1/4} x'),  x(0) = 0, x'(0) = 1,  ζ = −sqrt(5) β,
// which has no other parameter, so e(ζ) is independent of impact speed, radius, mass and stiffness.
namespace rasp {

/// Restitution of the clamped Hertz + δ^{1/4}-dashpot contact for damping ζ ≥ 0 (RK4 integration of
/// the dimensionless equation above).
double clampedHertzRestitution(double zeta);

/// β to use in γ_n = −2 sqrt(5/6) β sqrt(S_n m*) so that the clamped contact rebounds with restitution e
/// (0 < e ≤ 1). Bisection on clampedHertzRestitution; |e_out − e| < 1e-7.
double dampingBetaForRestitution(double e);

}  // namespace rasp
