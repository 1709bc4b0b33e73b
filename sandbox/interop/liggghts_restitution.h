#pragma once
// Which coefficient of restitution to give LIGGGHTS so that its contact rebounds like ours.
//
// Both codes damp the Hertz contact with γ_n = −2 sqrt(5/6) β sqrt(S_n m*) (docs/physics.md, "Hertz–Mindlin
// equations"; LIGGGHTS 3.8 doc page gran_model_hertz.html), and with `limitForce on` LIGGGHTS clamps the
// normal force at zero as we do (F_n ≥ 0). They differ in β: LIGGGHTS computes it from its input e with
// the formula that is exact only when the force may pull, β_L(e) = ln e / sqrt(ln² e + π²), whereas we fit
// β for the clamped law (contact_models/restitution_calibration.h). Writing e_L with β_L(e_L) = β_ours(e)
// gives LIGGGHTS our damping, hence our realised restitution (and the same tangential damping γ_t, which
// uses the same β). Inverting β_L: ln e_L = π β / sqrt(1 − β²).
namespace rasp {

/// The LIGGGHTS `coefficientRestitution` (with `limitForce on`) whose damping equals ours for input e,
/// 0 < e ≤ 1. Smaller than e: e.g. 0.65 → 0.621, 0.5 → 0.443.
double liggghtsRestitutionFor(double e);

}  // namespace rasp
