#pragma once
// Hertz–Mindlin without rolling resistance (for comparison and for the Chung & Ooi tests, which have
// no rolling resistance).
#include "contact_models/hertz_mindlin.h"

namespace rasp {

struct HertzMindlin {
    static constexpr const char* name = "hertz_mindlin";
    [[gnu::always_inline]] static inline ContactForce compute(const PairCoeffs& p, const ContactGeometry& g,
                                                              double dt, ContactHistory& h) {
        const Vec3& n = g.normal;
        const double vn = g.vRel.dot(n);
        const Vec3 vt = g.vRel - vn * n;
        const auto k = hertz_mindlin::stiffness(p, g);
        const double fn = hertz_mindlin::normalForce(k, g.overlap, vn);
        const Vec3 ft = hertz_mindlin::tangential(p, k, n, vt, fn, dt, h);
        ContactForce out;
        out.force = fn * n + ft;
        const Vec3 nxft = n.cross(ft);
        out.torqueI = -g.leverI * nxft;
        out.torqueJ = -g.leverJ * nxft;
        out.coupleJ = Vec3::Zero();
        out.normalForce = fn;
        return out;
    }
};

}  // namespace rasp
