#pragma once
// The study's contact model (Riccobono et al., section 3): Hertz–Mindlin normal–tangential with history
// plus EPSD2 rolling resistance. Fixed evaluation order: normal → tangential → rolling.
#include "contact_models/epsd2.h"
#include "contact_models/hertz_mindlin.h"

namespace rasp {

struct HertzMindlinEpsd2 {
    static constexpr const char* name = "hertz_mindlin_epsd2";
    static ContactForce compute(const PairCoeffs& p, const ContactGeometry& g, double dt,
                                ContactHistory& h) {
        const Vec3& n = g.normal;
        const double vn = g.vRel.dot(n);
        const Vec3 vt = g.vRel - vn * n;
        const auto nr = hertz_mindlin::normal(p, g, vn);
        const Vec3 ft = hertz_mindlin::tangential(p, g, vt, nr.fn, dt, h);
        const Vec3 mr = epsd2::rollingTorque(p, g, nr.fn, dt, h);
        ContactForce out;
        out.force = nr.fn * n + ft;
        const Vec3 nxft = n.cross(ft);
        out.torqueI = -g.leverI * nxft + mr;  // τ_i = −c_i n × F_t − M_r
        out.torqueJ = -g.leverJ * nxft - mr;  // τ_j = −c_j n × F_t + M_r
        out.coupleJ = -mr;
        out.normalForce = nr.fn;
        return out;
    }
};

/// Hertz–Mindlin without rolling resistance (for comparison and for the Chung & Ooi tests).
struct HertzMindlin {
    static constexpr const char* name = "hertz_mindlin";
    static ContactForce compute(const PairCoeffs& p, const ContactGeometry& g, double dt,
                                ContactHistory& h) {
        const Vec3& n = g.normal;
        const double vn = g.vRel.dot(n);
        const Vec3 vt = g.vRel - vn * n;
        const auto nr = hertz_mindlin::normal(p, g, vn);
        const Vec3 ft = hertz_mindlin::tangential(p, g, vt, nr.fn, dt, h);
        ContactForce out;
        out.force = nr.fn * n + ft;
        const Vec3 nxft = n.cross(ft);
        out.torqueI = -g.leverI * nxft;
        out.torqueJ = -g.leverJ * nxft;
        out.coupleJ = Vec3::Zero();
        out.normalForce = nr.fn;
        return out;
    }
};

}  // namespace rasp
