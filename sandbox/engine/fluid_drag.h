#pragma once
// Aerodynamic drag on a sphere in a still fluid: a body force applied with gravity in
// Simulation::computeForces (simulation.cpp) when the scene has a `fluid:` block.
//
//   F = ½ ρ_f C_d(Re) π r² |u − v| (u − v),   u = 0 (still fluid),   Re = ρ_f |u − v| 2r / μ_f
//
// C_d is the Schiller & Naumann (1933) correlation ("Über die grundlegenden Berechnungen bei der
// Schwerkraftaufbereitung", Z. Ver. Dtsch. Ing. 77, 318–320), as given by Clift, Grace & Weber (1978,
// Bubbles, Drops and Particles, Table 5.2) and used by most CFD–DEM codes:
//   C_d = 24/Re (1 + 0.15 Re^0.687)  for Re ≤ 1000,   C_d = 0.44 above (Newton regime).
// At Re → 0 the force tends to Stokes' 6π μ_f r |v|; the two branches meet within 2 % at Re = 1000.
// A 1 mm zirconia sphere at 1 m/s in air has Re ≈ 66 and drag ≈ 2 % of its weight.
// `drag_coefficient_scale` multiplies C_d (the parameter the diagnosis fits; 1 = the correlation).
// Rotation (Magnus lift) and unsteady (added-mass, Basset) forces are not modelled: for a dense grain
// in air they are of order ρ_f/ρ_p ≈ 2e-4 of the drag.
#include "sandbox/scene/scene.h"
#include "sandbox/core/types.h"

namespace rasp {

/// Schiller–Naumann drag coefficient C_d(Re) [-] for Re > 0.
double schillerNaumannCd(double reynolds);

/// Drag force [N] on a sphere of radius r [m] moving with velocity v [m/s] through a still fluid.
Vec3 sphereDragForce(const FluidDef& fluid, double radius, const Vec3& velocity);

}  // namespace rasp
