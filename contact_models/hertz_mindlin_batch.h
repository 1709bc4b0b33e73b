#pragma once
// The Hertz–Mindlin (+ EPSD2) contact of hertz_mindlin_epsd2.h for four contacts at once, one per lane of
// a 4-double vector (GCC vector extensions: AVX2 when the build enables it, two SSE2 halves otherwise).
// The equations and their order are those of hertz_mindlin.h, epsd2.h and hertz_mindlin_epsd2.h, lane
// by lane; branches become per-lane selects. Why: one scalar contact is ≈ 450 instructions with five
// square roots and three divisions in one dependency chain and several data-dependent branches, so the
// core works on about one contact at a time; four lanes keep four chains in flight and mispredict
// nothing. Not covered here: velocity-dependent restitution (the host evaluates those pairs with the
// scalar kernel). Checked against the scalar kernel by tests/test_contact_batch.cpp.
#include <cmath>

#if defined(__AVX__)
#include <immintrin.h>
#endif

#include "contact_models/contact_types.h"

// Without AVX a 32-byte vector is passed differently between functions; all of these are inlined and
// never cross a library boundary, so GCC's note about that ABI change does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace rasp::batch {

constexpr int kLanes = 4;
typedef double vd __attribute__((vector_size(32)));
typedef long long vm __attribute__((vector_size(32)));

inline vd splat(double a) { return vd{a, a, a, a}; }

inline vd vsqrt(vd a) {
#if defined(__AVX__)
    return (vd)_mm256_sqrt_pd((__m256d)a);
#else
    return vd{std::sqrt(a[0]), std::sqrt(a[1]), std::sqrt(a[2]), std::sqrt(a[3])};
#endif
}
inline vd vmin(vd a, vd b) { return a < b ? a : b; }
inline vd vmax(vd a, vd b) { return a > b ? a : b; }
inline bool anyLane(vm m) { return (m[0] | m[1] | m[2] | m[3]) != 0; }

struct V3 {
    vd x, y, z;
};
inline V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator*(vd s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline V3 operator*(V3 a, vd s) { return {a.x * s, a.y * s, a.z * s}; }
inline vd dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline V3 select(vm m, V3 a, V3 b) { return {m ? a.x : b.x, m ? a.y : b.y, m ? a.z : b.z}; }

/// Four contacts, structure of arrays. The host fills the inputs, calls compute, reads the outputs and
/// the updated history.
struct Lanes {
    // Geometry and kinematics (contact_types.h, ContactGeometry).
    V3 normal;
    vd overlap, rEff, mEff, leverI, leverJ;
    V3 vRel, omegaRel;
    // Pair coefficients (contact_types.h, PairCoeffs).
    vd eStar, gStar, dampFactor, tangentDampRatio, friction, kineticFriction, invWeakeningDistance,
        rollingFriction, cohesionEnergyDensity;
    // History in and out (ContactHistory).
    V3 shear, rolling;
    vd slip;
    // Outputs (ContactForce).
    V3 force, torqueI, torqueJ;
};

/// hertzMindlinContact<kRolling> (hertz_mindlin_epsd2.h) for constant restitution, lane by lane.
template <bool kRolling>
[[gnu::always_inline]] inline void compute(Lanes& L, double dtScalar) {
    const vd zero = splat(0.0), one = splat(1.0), dt = splat(dtScalar);
    const V3 n = L.normal;
    const vd vn = dot(L.vRel, n);
    const V3 vt = L.vRel - vn * n;
    // hertz_mindlin::stiffness
    const vd sqrtRd = vsqrt(L.rEff * L.overlap);
    const vd sn = 2.0 * L.eStar * sqrtRd;
    const vd kn = (2.0 / 3.0) * sn;
    const vd st = 8.0 * L.gStar * sqrtRd;
    const vd gammaN = L.dampFactor * vsqrt(sn * L.mEff);
    const vd gammaT = gammaN * L.tangentDampRatio;
    // hertz_mindlin::normalForce
    const vd fn = vmax(zero, kn * L.overlap - gammaN * vn);
    // hertz_mindlin::tangential: keep the spring in the tangent plane, restoring its length.
    V3 shear = L.shear;
    {
        const vd sdn = dot(shear, n);
        const vd s2 = dot(shear, shear);
        const vm project = sdn * sdn > 1e-16 * s2;
        if (anyLane(project)) {
            const V3 cut = shear - sdn * n;
            const vd s2p = s2 - sdn * sdn;
            const vm rescale = project & (s2p > zero);
            const vd factor = rescale ? vsqrt(s2 / (rescale ? s2p : one)) : one;
            shear = select(project, cut * factor, shear);
        }
    }
    shear = shear + vt * dt;
    const vd weak = vmin(L.slip * L.invWeakeningDistance, one);
    const vd fCrit = (L.friction - (L.friction - L.kineticFriction) * weak) * fn;
    const V3 fSpring = (-st) * shear;
    const vd fs2 = dot(fSpring, fSpring);
    const vm sliding = fs2 > fCrit * fCrit;
    V3 ft;
    vd slip;
    {
        // Sliding lanes: the spring is cut back to the Coulomb limit; no damping.
        const vd fs = vsqrt(fs2);
        const vd scale = sliding ? fCrit / (sliding ? fs : one) : one;
        const vd slipSliding = L.slip + (fs - fCrit) / st;
        // Stuck lanes: spring plus dashpot, limited to the Coulomb force too.
        V3 ftStuck = fSpring - gammaT * vt;
        const vd ft2 = dot(ftStuck, ftStuck);
        const vm limit = ~sliding & (ft2 > fCrit * fCrit);
        if (anyLane(limit)) {
            const vd lscale = limit ? fCrit / vsqrt(limit ? ft2 : one) : one;
            ftStuck = ftStuck * lscale;
        }
        shear = select(sliding, shear * scale, shear);
        ft = select(sliding, fSpring * scale, ftStuck);
        slip = sliding ? slipSliding : zero;
    }
    L.shear = shear;
    L.slip = slip;
    // epsd2::rollingTorque
    V3 mr{zero, zero, zero};
    if (kRolling) {
        const vd kr = st * L.rEff * L.rEff;
        const V3 wRoll = L.omegaRel - dot(L.omegaRel, n) * n;
        V3 rolling = L.rolling - dot(L.rolling, n) * n;
        rolling = rolling + (kr * dt) * wRoll;
        const vd mMax = L.rollingFriction * L.rEff * fn;
        const vd m2 = dot(rolling, rolling);
        const vm cap = m2 > mMax * mMax;
        if (anyLane(cap)) {
            const vd c = cap ? mMax / vsqrt(cap ? m2 : one) : one;
            rolling = rolling * c;
        }
        L.rolling = rolling;
        mr = {-rolling.x, -rolling.y, -rolling.z};
    }
    const vd fc = L.cohesionEnergyDensity * 3.14159265358979323846 * L.rEff * L.overlap;
    L.force = (fn - fc) * n + ft;
    const V3 nxft = cross(n, ft);
    L.torqueI = (-L.leverI) * nxft + mr;
    L.torqueJ = (-L.leverJ) * nxft - mr;
}

}  // namespace rasp::batch
