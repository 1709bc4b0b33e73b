#pragma once
// The study's contact model (Riccobono et al., section 3): Hertz–Mindlin normal–tangential with history
// plus EPSD2 rolling resistance. Fixed evaluation order: normal → tangential → rolling.
#include "contact_models/epsd2.h"
#include "contact_models/hertz_mindlin.h"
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
    auto k = hertz_mindlin::stiffness(p, g);
    if (p.yieldVelocity > 0) {
        // Velocity-dependent restitution (restitution_law.h): the impact speed is stored at first touch
        // (the history of a new contact is zero) and sets the dashpot for the whole contact.
        if (h.impactSpeed <= 0) h.impactSpeed = std::max(-vn, 1e-12);
        const double e = p.restitution * thorntonRestitution(h.impactSpeed, p.yieldVelocity);
        const double beta = dampingBetaFromTable(e);
        const double sn = 2.0 * p.eStar * std::sqrt(g.rEff * g.overlap);  // S_n, as in stiffness()
        const double gammaN = -2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(sn * g.mEff);
        k.gammaN = gammaN;
        k.gammaT = gammaN * p.tangentDampRatio;
    }
    const double fn = hertz_mindlin::normalForce(k, g.overlap, vn);
    const Vec3 ft = hertz_mindlin::tangential(p, k, n, vt, fn, dt, h);
    const Vec3 mr = kRolling ? epsd2::rollingTorque(p, g, k.st, fn, dt, h) : Vec3(Vec3::Zero());
    // Cohesion: an attractive normal force proportional to the Hertz contact area, F_c = k_c π a²,
    // a² = R* δ (Johnson 1985, eq. 4.22), the simplified-JKR form of LIGGGHTS `cohesion sjkr` (there with
    // the geometric lens area, ≈ 2π R* δ). Conservative (potential −k_c π R* δ²/2); friction and rolling
    // resistance use the compressive Hertz force fn, which balances the applied load plus F_c.
    // k_c = 0 (the default) costs one multiply-add.
    const double fc = p.cohesionEnergyDensity * kPiContact * g.rEff * g.overlap;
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
