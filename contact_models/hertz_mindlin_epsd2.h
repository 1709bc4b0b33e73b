#pragma once
// The study's contact model (Riccobono et al., section 3): Hertz–Mindlin normal–tangential with history
// plus EPSD2 rolling resistance. Fixed evaluation order: normal → tangential → rolling.
#include "contact_models/epsd2.h"
#include "contact_models/hertz_mindlin.h"
#include "contact_models/restitution_calibration.h"
#include "contact_models/restitution_law.h"

namespace rasp {

constexpr double kPiContact = 3.14159265358979323846;

/// Hertz–Mindlin forces, with or without EPSD2 rolling resistance (shared by the two registered models).
template <bool kRolling>
[[gnu::always_inline]] inline ContactForce hertzMindlinContact(const PairCoeffs& p, const ContactGeometry& g,
                                                               double dt, ContactHistory& h) {
    const Vec3& n = g.normal;
    const double vn = g.vRel.dot(n);
    const Vec3 vt = g.vRel - vn * n;
    double overlap = g.overlap;
    double dampFactor = p.dampFactor;
    if (p.restitution < 1.0 || p.yieldVelocity > 0) {
        // A damped contact (restitution_calibration.h, docs/physics.md "Restitution at the contact's own
        // step count"). At first touch (a new contact's history has dampFactor < 0) its approach speed w
        // fixes, for the whole contact, (1) the origin of its overlap: the overlap gained in the step it
        // was detected (at most w Δt), so that every contact starts at zero overlap on a step and its
        // discrete rebound no longer depends on where in a step it began; and (2) its damping: the β that
        // makes the contact, integrated at its own dimensionless step Δt/τ(w), rebound with the pair's e,
        // or with e(w) = e_0 e_Th(w) for the Thornton law (restitution_law.h). A contact that forms at
        // rest (w = 0) keeps its whole overlap and the exact-contact β.
        if (h.dampFactor < 0) {
            const double w = std::max(-vn, 0.0);
            h.onsetOverlap = std::min(g.overlap, w * dt);
            const double e = p.yieldVelocity > 0
                                 ? p.restitution * thorntonRestitution(std::max(w, 1e-12), p.yieldVelocity)
                                 : p.restitution;
            const double hStep = hertzDimensionlessStep(dt, p.eStar, g.rEff, g.mEff, w);
            h.dampFactor = -2.0 * std::sqrt(5.0 / 6.0) * discreteDampingBeta(e, hStep);
        }
        overlap = std::max(g.overlap - h.onsetOverlap, 0.0);
        dampFactor = h.dampFactor;
    }
    const auto k = hertz_mindlin::stiffness(p, g, overlap, dampFactor);
    const double fn = hertz_mindlin::normalForce(k, overlap, vn);
    const Vec3 ft = hertz_mindlin::tangential(p, k, n, vt, fn, dt, h);
    const Vec3 mr = kRolling ? epsd2::rollingTorque(p, g, k.st, fn, dt, h) : Vec3(Vec3::Zero());
    // Cohesion: an attractive normal force proportional to the Hertz contact area, F_c = k_c π a²,
    // a² = R* δ (Johnson 1985, eq. 4.22), the simplified-JKR form of LIGGGHTS `cohesion sjkr` (there with
    // the geometric lens area, ≈ 2π R* δ). Conservative (potential −k_c π R* δ²/2); friction and rolling
    // resistance use the compressive Hertz force fn, which balances the applied load plus F_c.
    // k_c = 0 (the default) costs one multiply-add.
    const double fc = p.cohesionEnergyDensity * kPiContact * g.rEff * overlap;
    ContactForce out;
    out.force = (fn - fc) * n + ft;
    const Vec3 nxft = n.cross(ft);
    out.torqueI = -g.leverI * nxft + mr;  // τ_i = −c_i n × F_t − M_r
    out.torqueJ = -g.leverJ * nxft - mr;  // τ_j = −c_j n × F_t + M_r
    out.coupleJ = -mr;
    out.normalForce = fn;
    return out;
}

struct HertzMindlinEpsd2 {
    static constexpr const char* name = "hertz_mindlin_epsd2";
    [[gnu::always_inline]] static inline ContactForce compute(const PairCoeffs& p, const ContactGeometry& g,
                                                              double dt, ContactHistory& h) {
        return hertzMindlinContact<true>(p, g, dt, h);
    }
};

}  // namespace rasp
