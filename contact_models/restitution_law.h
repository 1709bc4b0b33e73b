#pragma once
// Velocity-dependent restitution: e falls with impact speed because the contact yields plastically.
//
// Law `thornton` (Thornton 1997, "Coefficient of restitution for collinear collisions of elastic-
// perfectly plastic spheres", J. Appl. Mech. 64, 383–386, eq. 41): below the yield velocity v_y the
// contact is elastic (e_Th = 1); above it, with r = v_y / v,
//     e_Th(v) = sqrt(6√3/5) · sqrt(1 − r²/6) · [ r / (r + 2 sqrt(6/5 − r²/5)) ]^{1/4},
// continuous at v = v_y (e_Th = 1) and ≈ 1.185 r^{1/4} for v ≫ v_y, Johnson's (1985, Contact Mechanics
// §11.5) v^{-1/4} law. Losses that are not plastic (viscoelastic, elastic waves) are the pair's
// `restitution` e_0: the contact rebounds with
//     e(v) = e_0 · e_Th(v),
// so `restitution_model` absent means e = e_0 at every speed, as before.
//
// How the kernel uses it: at first touch (hertz_mindlin_epsd2.h) the impact normal speed gives e(v_imp),
// and the contact keeps, for its whole duration, the damping β that makes the clamped Hertz contact
// rebound with e(v_imp) at the contact's own time step (restitution_calibration.h).
namespace rasp {

/// e_Th(v) of Thornton (1997) eq. 41 for impact speed v ≥ 0 and yield velocity vy > 0 [m/s]; 1 for v ≤ vy.
double thorntonRestitution(double v, double vy);

}  // namespace rasp
