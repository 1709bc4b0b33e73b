#pragma once
// EPSD2 rolling resistance (Ai, Chen, Rotter & Ooi 2011, Powder Technology 206:269, "model type C"
// without damping as in LIGGGHTS `rolling_friction epsd2`): an elastic-perfectly-plastic spring moment
//   k_r = k_t R*²,  M_r ← M_r + k_r ω_rel,t Δt,  |M_r| ≤ μ_r R* F_n.
// ω_rel,t is the relative angular velocity without its torsional (normal) part.
#include <cmath>

#include "contact_models/contact_types.h"

namespace rasp::epsd2 {

/// Returns the rolling resistance moment acting on i (−M_r); j receives +M_r. Updates history.
/// kt: the contact's tangential stiffness k_t [N/m]; fn: normal force ≥ 0 [N].
inline Vec3 rollingTorque(const PairCoeffs& p, const ContactGeometry& g, double kt, double fn, double dt,
                          ContactHistory& h) {
    const Vec3& n = g.normal;
    const double kr = kt * g.rEff * g.rEff;  // Ai et al. (2011) eq. 20 with the LIGGGHTS choice k_r = k_t R*²
    const Vec3 wRoll = g.omegaRel - g.omegaRel.dot(n) * n;
    h.rolling -= h.rolling.dot(n) * n;  // keep the spring moment tangential
    h.rolling += (kr * dt) * wRoll;
    const double mMax = p.rollingFriction * g.rEff * fn;  // Ai et al. (2011) eq. 21
    const double m2 = h.rolling.squaredNorm();
    if (m2 > mMax * mMax) h.rolling *= mMax / std::sqrt(m2);
    return -h.rolling;
}

}  // namespace rasp::epsd2
