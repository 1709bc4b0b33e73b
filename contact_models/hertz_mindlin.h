#pragma once
// Hertz normal force with restitution-based damping, and Mindlin no-slip tangential spring with history
// and a Coulomb limit. Equations: docs/physics.md, "Hertz–Mindlin equations"; Di Renzo & Di Maio (2004) for the
// Mindlin no-slip stiffness; Tsuji et al. (1992) form of the damping with the sqrt(5/6) factor used by
// LIGGGHTS.
//
// The normal force never pulls: F_n = max(0, k_n δ − γ_n v_n). Non-cohesive grains cannot transmit
// tension, and an attractive dashpot force would make Coulomb friction act on more than the normal
// impulse. The damping coefficient β is fitted so that this clamped law, integrated at the contact's own
// time step, rebounds with the input e at every impact speed (restitution_calibration.h); the standard
// β = ln e / sqrt(ln² e + π²) would give 0.65 → 0.6745 (docs/physics.md, "Restitution"). Verified by tests/test_chung_ooi.cpp (Chung & Ooi 2011 test 3).
#include <algorithm>
#include <cmath>

#include "contact_models/contact_types.h"

namespace rasp::hertz_mindlin {

/// Stiffness and damping of one contact at its current overlap (docs/physics.md, "Hertz–Mindlin equations").
struct Stiffness {
    double kn;      ///< k_n = 4/3 E* sqrt(R* δ) [N/m] (secant: F = k_n δ)
    double st;      ///< S_t = k_t = 8 G* sqrt(R* δ) [N/m]
    double gammaN;  ///< γ_n = −2 sqrt(5/6) β sqrt(S_n m*) [N·s/m], S_n = 2 E* sqrt(R* δ)
    double gammaT;  ///< γ_t = −2 sqrt(5/6) β sqrt(S_t m*) [N·s/m]
};

/// overlap: the contact's δ ≥ 0 [m] and dampFactor: its −2 sqrt(5/6) β (for a damped pair both set at first
/// touch, hertz_mindlin_epsd2.h).
inline Stiffness stiffness(const PairCoeffs& p, const ContactGeometry& g, double overlap, double dampFactor) {
    const double sqrtRd = std::sqrt(g.rEff * overlap);
    const double sn = 2.0 * p.eStar * sqrtRd;
    Stiffness k;
    k.kn = (2.0 / 3.0) * sn;
    // A pair's `tangential_stiffness_ratio` κ replaces Mindlin's ratio S_t/S_n = 4 G*/E* (the tangential
    // compliance that decides the rebound spin of a near-normal oblique impact, Maw, Barber & Fawcett 1976).
    const double kappa = p.tangentialStiffnessRatio;
    k.st = kappa > 0 ? kappa * sn : 8.0 * p.gStar * sqrtRd;
    k.gammaN = dampFactor * std::sqrt(sn * g.mEff);
    // sqrt(S_t m*) = sqrt(S_n m*) sqrt(S_t/S_n)
    k.gammaT = k.gammaN * (kappa > 0 ? std::sqrt(kappa) : p.tangentDampRatio);
    return k;
}

/// Normal force magnitude along n [N], ≥ 0. vn = v_rel · n (negative while approaching).
inline double normalForce(const Stiffness& k, double overlap, double vn) {
    return std::max(0.0, k.kn * overlap - k.gammaN * vn);
}

/// Tangential force on i [N]. Updates the shear history and the slip since the contact stuck.
/// |F_t| ≤ μ F_n (Coulomb), μ from μ_s (sticking) to μ_k (sliding farther than D_c).
inline Vec3 tangential(const PairCoeffs& p, const Stiffness& k, const Vec3& n, const Vec3& vt, double fn,
                       double dt, ContactHistory& h) {
    // Keep the spring in the current tangent plane: remove the normal part and restore its length, so a
    // rotating contact frame neither creates nor destroys stored elastic energy (as LIGGGHTS does).
    const double sn = h.shear.dot(n);
    const double s2 = h.shear.squaredNorm();
    if (sn * sn > 1e-16 * s2) {  // below this the length factor rounds to 1: skip the sqrt
        h.shear -= sn * n;
        const double s2p = s2 - sn * sn;  // |s − (s·n)n|² for unit n
        if (s2p > 0.0) h.shear *= std::sqrt(s2 / s2p);
    }
    h.shear += vt * dt;  // s ← s + v_t Δt
    // Static and kinetic friction as linear slip weakening (Ida 1972, J. Geophys. Res. 77, 3796; Palmer &
    // Rice 1973, Proc. R. Soc. A 332, 527): μ = μ_s − (μ_s − μ_k) min(D/D_c, 1), D the slip since the
    // contact last stuck. A contact that sticks holds up to μ_s F_n; gross sliding (D ≫ D_c) carries
    // μ_k F_n. Nanometre micro-slip (partial slip of the least-loaded contact of a body that still
    // sticks, the settling of a freshly placed contact) does not weaken it: an abrupt switch to μ_k at
    // the first saturation of any spring makes a three-contact sled break away early and erratically
    // (measured: 8.0–8.6° instead of 8.76° for μ_k = 0.13–0.145). Without `kinetic_friction`,
    // μ_k = μ_s and 1/D_c = 0: μ = μ_s, no branch.
    const double weak = std::min(h.slip * p.invWeakeningDistance, 1.0);
    const double fCrit = (p.friction - (p.friction - p.kineticFriction) * weak) * fn;
    const Vec3 fSpring = -k.st * h.shear;
    const double fs2 = fSpring.squaredNorm();
    if (fs2 > fCrit * fCrit) {
        // Sliding: the spring is cut back to the Coulomb limit and carries the whole force; no damping
        // while sliding (LIGGGHTS convention), so |F_t| = μ F_n exactly. The cut is this step's slip.
        const double fs = std::sqrt(fs2);
        const double scale = fCrit / fs;
        if (p.invWeakeningDistance > 0) h.slip += (fs - fCrit) / k.st;  // only slip weakening reads it
        h.shear *= scale;
        return fSpring * scale;
    }
    h.slip = 0;  // stuck: the contact heals at once (no ageing)
    Vec3 ft = fSpring - k.gammaT * vt;
    const double ft2 = ft.squaredNorm();
    if (ft2 > fCrit * fCrit) ft *= fCrit / std::sqrt(ft2);  // the damped force obeys Coulomb too
    return ft;
}

}  // namespace rasp::hertz_mindlin
