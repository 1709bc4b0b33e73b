#pragma once
// Damping that reproduces the input restitution when the normal force may not pull, at the time step the
// contact is integrated with.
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
// Why two numbers suffice: in units of the Hertz time scale the clamped contact obeys
//   x'' = −max(0, x^{3/2} + ζ x^{1/4} x'),  x(0) = 0, x'(0) = 1,  ζ = −sqrt(5) β,
// with δ = L x, t = τ s, L = (m* w² / K)^{2/5}, τ = L / w, K = 4/3 E* sqrt(R*), w the approach speed.
// The exact solution has no other parameter, so e(ζ) is independent of impact speed, radius, mass and
// stiffness. The engine integrates it with velocity Verlet at the step Δt, i.e. at the dimensionless
// step h = Δt / τ, and the discrete rebound differs from e(ζ): by −0.37 % at e = 0.65 and 20 steps per
// contact, −5.4 % at e = 0.2 (docs/physics.md, "Restitution at the contact's own step count"). The
// discrete rebound also depends on where in a step the contact began (±0.9 % at e = 0.65, 20 steps),
// which no choice of β can remove; the kernel therefore measures the overlap from the one it first
// detects (hertz_mindlin_epsd2.h), which makes every contact start at x = 0 exactly, and the discrete
// rebound a function e_h(ζ, h) of two numbers. discreteDampingBeta inverts it.
namespace rasp {

/// Restitution of the clamped Hertz + δ^{1/4}-dashpot contact for damping ζ ≥ 0 (RK4 integration of
/// the dimensionless equation above; the h → 0 limit).
double clampedHertzRestitution(double zeta);

/// Restitution of the same contact integrated as the engine does (velocity Verlet, damping evaluated
/// with the half-step velocity) at the dimensionless step h > 0, starting at x = 0, x' = 1 on a step.
double discreteClampedRestitution(double zeta, double h);

/// β to use in γ_n = −2 sqrt(5/6) β sqrt(S_n m*) so that the clamped contact rebounds with restitution e
/// (0 < e ≤ 1). Bisection on clampedHertzRestitution; |e_out − e| < 1e-7.
double dampingBetaForRestitution(double e);

/// Dimensionless step h = Δt / τ of a contact first touched at approach speed w ≥ 0 [m/s] (τ above);
/// 0 for w = 0 (a contact that forms at rest is resolved by any step).
double hertzDimensionlessStep(double dt, double eStar, double rEff, double mEff, double w);

/// β ≤ 0 that makes the contact integrated at dimensionless step h rebound with restitution e, from a
/// table of e_h(ζ, h) built lazily, column by column in h (docs/physics.md, "Restitution at the contact's
/// own step count"). Calibrated for h ≤ kMaxCalibratedStep (about 8 steps per contact); larger h uses
/// the last column. e ≥ 1 gives 0; e below the table's range (≈ 0.02) gives the table's smallest e.
double discreteDampingBeta(double e, double h);

/// Largest dimensionless step of the calibration table (the elastic contact lasts ≈ 3.2 in these units).
constexpr double kMaxCalibratedStep = 0.4;

}  // namespace rasp
