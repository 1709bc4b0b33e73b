#pragma once
// Hertz normal force with restitution-based damping, and Mindlin no-slip tangential spring with history
// and a Coulomb limit. Equations: ../shared/reference/physics.md §1; Di Renzo & Di Maio (2004) for the
// Mindlin no-slip stiffness; Tsuji et al. (1992) form of the damping with the sqrt(5/6) factor used by
// LIGGGHTS.
//
// The normal force never pulls: F_n = max(0, k_n δ − γ_n v_n). Non-cohesive grains cannot transmit
// tension, and an attractive dashpot force would make Coulomb friction act on more than the normal
// impulse. The damping coefficient β is fitted so that this clamped law rebounds with the input e at
// every impact speed (restitution_calibration.h); the standard β = ln e / sqrt(ln² e + π²) would give
// 0.65 → 0.6745 (physics.md §6). Verified by tests/test_chung_ooi.cpp (Chung & Ooi 2011 test 3).
#include <algorithm>
#include <cmath>

#include "contact_models/contact_types.h"

namespace rasp::hertz_mindlin {

/// Normal force magnitude (signed, along n) and the normal stiffness quantities needed downstream.
struct NormalResult {
    double fn;   ///< max(0, k_n δ − γ_n v_n) [N]
    double sn;   ///< S_n = 2 E* sqrt(R* δ) [N/m]
};

inline NormalResult normal(const PairCoeffs& p, const ContactGeometry& g, double vn) {
    const double sqrtRd = std::sqrt(g.rEff * g.overlap);
    const double sn = 2.0 * p.eStar * sqrtRd;                 // S_n, physics.md §1
    const double kn = (4.0 / 3.0) * p.eStar * sqrtRd;         // k_n = 4/3 E* sqrt(R* δ)
    const double gammaN = -2.0 * std::sqrt(5.0 / 6.0) * p.beta * std::sqrt(sn * g.mEff);
    return {std::max(0.0, kn * g.overlap - gammaN * vn), sn};
}

/// Tangential force on i. Updates the shear history. |F_t| ≤ μ |F_n| (Coulomb).
inline Vec3 tangential(const PairCoeffs& p, const ContactGeometry& g, const Vec3& vt, double fn,
                       double dt, ContactHistory& h) {
    const double st = 8.0 * p.gStar * std::sqrt(g.rEff * g.overlap);  // S_t = k_t, physics.md §1
    const double gammaT = -2.0 * std::sqrt(5.0 / 6.0) * p.beta * std::sqrt(st * g.mEff);
    // Keep the spring in the current tangent plane: remove the normal part and restore its length, so a
    // rotating contact frame neither creates nor destroys stored elastic energy (as LIGGGHTS does).
    const Vec3& n = g.normal;
    const double len0 = h.shear.norm();
    h.shear -= h.shear.dot(n) * n;
    const double len1 = h.shear.norm();
    if (len1 > 0.0) h.shear *= len0 / len1;
    h.shear += vt * dt;  // s ← s + v_t Δt
    const double fCrit = p.friction * fn;
    Vec3 fSpring = -st * h.shear;
    const double fs = fSpring.norm();
    if (fs > fCrit) {
        // Sliding: the spring is cut back to the Coulomb limit and carries the whole force; no damping
        // while sliding (LIGGGHTS convention), so |F_t| = μ|F_n| exactly.
        const double scale = fs > 0.0 ? fCrit / fs : 0.0;
        h.shear *= scale;
        return fSpring * scale;
    }
    Vec3 ft = fSpring - gammaT * vt;
    const double ftn = ft.norm();
    if (ftn > fCrit && ftn > 0.0) ft *= fCrit / ftn;  // the damped force obeys Coulomb too
    return ft;
}

}  // namespace rasp::hertz_mindlin
