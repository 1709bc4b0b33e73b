// Chung & Ooi (2011) benchmark tests for DEM codes (Granular Matter 13:643–656), run through the public
// scene format. Every expected value is computed here from closed-form theory (Hertz theory, Johnson
// 1985; rigid-body impulse theory with Coulomb friction) — never from the engine — and each test states
// its tolerance. Material data and set-ups: docs/physics.md, "Chung & Ooi benchmark data".
//
// Conventions used throughout: the plane is z = 0 with outward normal +z; a sphere arrives with velocity
// (v_t, 0, −v_n); θ is the incidence angle measured from the normal, tan θ = v_t / v_n. A spin ω_y > 0 is
// the rolling sense for motion along +x (contact point at −R ẑ, its velocity v − R ω_y x̂).
// A "rigid" plane is a wall material with E = 1e4 E_sphere (same ν, ρ): E* is then within 1e-4 of
// E/(1 − ν²), the rigid-plane value physics.md's computed numbers use. (The alternative E_wall = E_sphere
// halves E* and does not reproduce them.)
//
// Set RASP_TEST_VERBOSE=1 to print every measured value.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "tests/chung_ooi_cases.h"

using namespace rasp;
using namespace rasp::phys;

namespace {

/// Result of one sphere–plane impact: the record and the state after separation.
struct PlaneImpact {
    ImpactRecord rec;
    Vec3 v0, w0;  ///< before
    Vec3 v1, w1;  ///< after separation
    double R = 0;
};

/// One sphere of `sphere` (radius R) hits the plane z = 0 made of `wall` with velocity v0 and spin w0;
/// dt resolves the Hertz contact time at the normal speed with `stepsPerContact` steps.
PlaneImpact impactOnPlane(const MaterialSpec& sphere, const MaterialSpec& wall, double e, double mu, double R,
                          const Vec3& v0, const Vec3& w0, int stepsPerContact = 1000) {
    REQUIRE(-v0.z() > 0);
    const SceneSpec s = planeSpec(sphere, wall, e, mu, R, v0, w0, stepsPerContact);
    Simulation sim(s.scene());
    const World& w = sim.world();
    PlaneImpact out;
    out.R = R;
    out.v0 = v0;
    out.w0 = w0;
    out.rec = runImpact(
        sim, [&] { return R - w.x[0].z(); }, [&] { return toolNormalForce(w, 0); }, 30LL * stepsPerContact);
    out.v1 = w.v[0];
    out.w1 = w.omega[0];
    REQUIRE(out.rec.contacted);
    REQUIRE(out.rec.separated);
    return out;
}

/// Result of a head-on impact of two equal spheres along z: A below moving +z, B above moving −z.
struct PairImpact {
    ImpactRecord rec;
    Vec3 vA, wA, vB, wB;  ///< after separation
};

PairImpact impactOfPair(const MaterialSpec& m, double e, double mu, double R, double vEach, const Vec3& wEach,
                        int stepsPerContact = 1000) {
    const SceneSpec s = pairSpec(m, e, mu, R, vEach, wEach, stepsPerContact);
    Simulation sim(s.scene());
    const World& w = sim.world();
    PairImpact out;
    out.rec = runImpact(
        sim, [&] { return 2 * R - (w.x[1] - w.x[0]).norm(); }, [&] { return w.force[0].norm(); },
        30LL * stepsPerContact);
    out.vA = w.v[0];
    out.wA = w.omega[0];
    out.vB = w.v[1];
    out.wB = w.omega[1];
    REQUIRE(out.rec.contacted);
    REQUIRE(out.rec.separated);
    return out;
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------
// Test 1 — Chung & Ooi (2011) test 1: elastic normal impact of two identical spheres (glass; limestone),
// R = 0.01 m, each sphere at 10 m/s towards the other. Reference: Hertz theory (Johnson 1985, §11.4) with
// V = the relative normal velocity, 20 m/s — the convention with which the formulas give physics.md's
// computed numbers (274.1 µm, 10.70 kN, 40.3 µs for glass). No gravity, e = 1, μ = 0.
// Tolerances: engine vs formula 1 % for δ_max, F_max, t_c; formula vs physics.md numbers 0.2 %.
TEST_CASE("Chung-Ooi test 1: two-sphere elastic impact gives Hertz max overlap, max force and duration within 1%") {
    struct Case {
        MaterialSpec m;
        double deltaRef, forceRef, durationRef;  // docs/physics.md, "Chung & Ooi benchmark data", computed
    };
    const Case cases[] = {{kGlass, 274.1e-6, 10.70e3, 40.3e-6}, {kLimestone, 368.3e-6, 7.11e3, 54.2e-6}};
    const double R = 0.01, vEach = 10.0;
    for (const Case& c : cases) {
        INFO("material " << c.m.name);
        const HertzImpact h = hertzImpact(eStar(c.m, c.m), R / 2, sphereMass(c.m.rho, R) / 2, 2 * vEach);
        CHECK(relErr(h.deltaMax, c.deltaRef) < 0.002);
        CHECK(relErr(h.forceMax, c.forceRef) < 0.002);
        CHECK(relErr(h.duration, c.durationRef) < 0.002);
        const PairImpact p = impactOfPair(c.m, 1.0, 0.0, R, vEach, Vec3::Zero(), 2000);
        report("test1 %-10s dmax %.4e (Hertz %.4e)  Fmax %.5e (%.5e)  tc %.5e (%.5e)  rebound %.6f\n",
               c.m.name.c_str(), p.rec.maxOverlap, h.deltaMax, p.rec.maxForce, h.forceMax, p.rec.duration(),
               h.duration, (p.vB.z() - p.vA.z()) / (2 * vEach));
        CHECK(relErr(p.rec.maxOverlap, h.deltaMax) < 0.01);
        CHECK(relErr(p.rec.maxForce, h.forceMax) < 0.01);
        CHECK(relErr(p.rec.duration(), h.duration) < 0.01);
    }
}

// Test 2 — Chung & Ooi (2011) test 2: elastic normal impact of a sphere (Al alloy; Mg alloy), R = 0.1 m,
// 0.2 m/s, on a rigid plane (E_wall = 1e4 E, see the header). Reference: Hertz theory (Johnson 1985)
// with R* = R, m* = m. Tolerances: 1 % engine vs formula; 0.2 % formula vs physics.md numbers.
TEST_CASE("Chung-Ooi test 2: sphere on rigid plane elastic impact gives Hertz max overlap, max force and duration within 1%") {
    struct Case {
        MaterialSpec m;
        double deltaRef, forceRef, durationRef;  // docs/physics.md, "Chung & Ooi benchmark data", computed
    };
    const Case cases[] = {{kAlAlloy, 49.7e-6, 11.37e3, 732e-6}, {kMgAlloy, 52.1e-6, 7.23e3, 767e-6}};
    const double R = 0.1, V = 0.2;
    for (const Case& c : cases) {
        INFO("material " << c.m.name);
        const MaterialSpec wall = rigidWallFor(c.m);
        const HertzImpact h = hertzImpact(eStar(c.m, wall), R, sphereMass(c.m.rho, R), V);
        CHECK(relErr(h.deltaMax, c.deltaRef) < 0.002);
        CHECK(relErr(h.forceMax, c.forceRef) < 0.002);
        CHECK(relErr(h.duration, c.durationRef) < 0.002);
        const PlaneImpact p = impactOnPlane(c.m, wall, 1.0, 0.0, R, Vec3(0, 0, -V), Vec3::Zero(), 2000);
        report("test2 %-10s dmax %.4e (Hertz %.4e)  Fmax %.5e (%.5e)  tc %.5e (%.5e)  rebound %.6f\n",
               c.m.name.c_str(), p.rec.maxOverlap, h.deltaMax, p.rec.maxForce, h.forceMax, p.rec.duration(),
               h.duration, p.v1.z() / V);
        CHECK(relErr(p.rec.maxOverlap, h.deltaMax) < 0.01);
        CHECK(relErr(p.rec.maxForce, h.forceMax) < 0.01);
        CHECK(relErr(p.rec.duration(), h.duration) < 0.01);
    }
}

// Test 3 — Chung & Ooi (2011) test 3: normal impact with damping, sphere (Al oxide; cast iron), R = 2.5 mm,
// on a rigid plane, e_in ∈ {0.2, 0.4, 0.6, 0.8, 1.0}, μ = 0, no gravity. Reference: the definition of the
// coefficient of restitution, e = v'_n / v_n (the input is the target), and its speed independence for
// the Hertzian damping γ_n ∝ δ^(1/4) (Tsuji et al. 1992; Thornton et al. 2013, Powder Technol. 233:30):
// checked at 3.9 m/s (Chung & Ooi) and 0.5 m/s. Tolerance: 0.5 % on e.
TEST_CASE("Chung-Ooi test 3: measured restitution equals input e within 0.5% at 3.9 and 0.5 m/s") {
    const double R = 2.5e-3;
    for (const MaterialSpec& m : {kAlOxide, kCastIron})
        for (double e : {0.2, 0.4, 0.6, 0.8, 1.0})
            for (double V : {3.9, 0.5}) {
                INFO("material " << m.name << ", e_in " << e << ", V " << V);
                const PlaneImpact p = impactOnPlane(m, rigidWallFor(m), e, 0.0, R, Vec3(0, 0, -V), Vec3::Zero());
                const double eOut = p.v1.z() / V;
                report("test3 %-10s e_in %.2f V %.1f  e_out %.6f  (rel err %.2e)\n", m.name.c_str(), e, V, eOut,
                       relErr(eOut, e));
                CHECK(relErr(eOut, e) < 0.005);
            }
}

// Test 4 — Chung & Ooi (2011) test 4 (after Kharaz, Gorham & Salman 2001): Al oxide sphere, R = 2.5 mm,
// on an Al alloy plane (its real E: not rigid), |v| = 3.9 m/s at θ = 5°…85°, e = 0.98, μ = 0.092.
// Reference: rigid-body impulse theory with Coulomb friction (Maw, Barber & Fawcett 1976; Wu, Thornton
// & Li 2003; Chung & Ooi eqs.). Normal impulse P = m(1+e)v_n. While the contact slides the tangential
// impulse is μP; the contact-point slip v_t − R ω changes by 3.5 μ(1+e)v_n (1/m + R²/I = 3.5/m), so the
// contact slides throughout iff tan θ ≥ 3.5 μ(1+e) (θ* = 32.52° here). Then
//   e_t = v_t'/v_t = 1 − μ(1+e) cot θ,
//   ω'  = (5/2) μ(1+e) v cos θ / R  in the rolling sense: the friction impulse −J x̂ at the contact point
//         −R ẑ gives the torque (−R ẑ) × (−J x̂) = +R J ŷ, so ω_y' > 0 in our axes (physics.md writes the
//         formula with a minus sign, i.e. in a convention where this rolling-sense spin is negative),
//   contact-point rebound angle: tan θ'_c = (v_t' − R ω')/v_n' = (tan θ − 3.5 μ(1+e))/e   (physics.md),
//   centre-of-mass rebound angle: tan θ' = v_t'/v_n' = (tan θ − μ(1+e))/e.
// Tolerance: 1 % on each of these for the grid angles with tan θ ≥ 3.5 μ(1+e) (35°…85°). Below the
// threshold (5°…30°, sticking regime, where tangential compliance matters) the qualitative claims: the
// tangential impulse never exceeds the Coulomb value μP, so |ω'| is at most the sliding-limit formula and
// e_t at least its value (0.1 % slack); and |ω'| grows with θ there (rigid-body sticking: ω' = 5 v_t/(7R)).
// Finite overlap: the lever arm is c = R − δ/2 (docs/physics.md, "Hertz–Mindlin equations"): ω' is the rigid-body
// value times (1 − κ δ_max/(2R)), κ = 0.8176 the force-weighted mean overlap of a Hertz impact
// (physics_harness.h), δ_max from Hertz theory at v_n: −0.23 % at 35°. The contact-point rebound angle, a
// small difference v_t' − Rω' just above θ*, amplifies that to 1.7 % at 35°, so the reference for ω' and
// for the contact-point angle carries this analytic correction; ω' is also checked against the pure
// rigid-body value (1 %).
TEST_CASE("Chung-Ooi test 4: oblique impacts above tan(theta) = 3.5 mu (1+e) match the rigid-body sliding limits within 1%") {
    const double R = 2.5e-3, V = 3.9, e = 0.98, mu = 0.092;
    const double k = mu * (1 + e);
    const double tanThreshold = 3.5 * k;
    std::vector<double> omegaStick;  // |ω'| for angles below the threshold, in increasing θ
    for (int deg = 5; deg <= 85; deg += 5) {
        const double th = deg * kPi / 180.0;
        INFO("incidence angle " << deg << " deg");
        const Vec3 v0(V * std::sin(th), 0, -V * std::cos(th));
        const PlaneImpact p = impactOnPlane(kAlOxide, kAlAlloyT4, e, mu, R, v0, Vec3::Zero());
        const double vt = v0.x(), vn = -v0.z();
        const double et = p.v1.x() / vt;
        const double om = p.w1.y();
        const double reboundC = std::atan((p.v1.x() - R * om) / p.v1.z());  // contact point
        const double reboundCom = std::atan(p.v1.x() / p.v1.z());
        const double etLim = 1 - k / std::tan(th);
        const double omLim = 2.5 * k * vn / R;
        const double reboundCLimRigid = std::atan((std::tan(th) - tanThreshold) / e);
        const double mS = sphereMass(kAlOxide.rho, R);
        const double dMax = hertzImpact(eStar(kAlOxide, kAlAlloyT4), R, mS, vn).deltaMax;
        const double omLimLever = omLim * (1 - kHertzMeanOverlapFraction * dMax / (2 * R));
        const double reboundCLim = std::atan((vt * etLim - R * omLimLever) / (e * vn));
        const double reboundComLim = std::atan((std::tan(th) - k) / e);
        const bool sliding = std::tan(th) >= tanThreshold;
        report("test4 theta %2d %s  e_t %.5f (lim %.5f)  w' %.3f (lim %.3f) rad/s  rebound_c %.3f (lim %.3f) deg"
               "  rebound_com %.3f (lim %.3f) deg  e_n %.5f\n",
               deg, sliding ? "slide" : "stick", et, etLim, om, omLim, reboundC * 180 / kPi,
               reboundCLim * 180 / kPi, reboundCom * 180 / kPi, reboundComLim * 180 / kPi, p.v1.z() / vn);
        if (sliding) {
            CHECK(relErr(et, etLim) < 0.01);
            CHECK(relErr(om, omLim) < 0.01);
            CHECK(relErr(om, omLimLever) < 0.01);
            CHECK(relErr(reboundC, reboundCLim) < 0.01);
            CHECK(relErr(reboundC, reboundCLimRigid) < 0.02);  // the rigid-body limit, lever R
            CHECK(relErr(reboundCom, reboundComLim) < 0.01);
        } else {
            // Coulomb bound on the tangential impulse, 0.1 % slack as in tests 5–7. (Not strict: with
            // tangential compliance the contact may still slide throughout just below θ*.)
            CHECK(om > 0);  // friction spins the sphere in the rolling sense
            CHECK(om <= 1.001 * omLim);
            CHECK((1 - et) * vt <= 1.001 * k * vn);
            omegaStick.push_back(om);
        }
    }
    for (size_t i = 1; i < omegaStick.size(); ++i) CHECK(omegaStick[i] > omegaStick[i - 1]);
}

// Test 5 — Chung & Ooi (2011) test 5: sphere (steel; polyethylene), R = 1e-5 m, on a rigid plane, fixed
// v_n = 5 m/s, v_t = 0.1…21 m/s, e = 1, μ = 0.3. Measured quantity: the normalised tangential impulse
// J = |Δv_t| / (μ(1+e) v_n) (= 2 R |ω'| / (5 μ(1+e) v_n), also checked). Reference: rigid-body impulse theory
// (as in test 4): J = min(v_t / v_t*, 1) with the threshold v_t* = 3.5 μ(1+e) v_n = 10.5 m/s (tan θ* =
// 3.5 μ(1+e) = 2.1); above it, e_t = 1 − μ(1+e) v_n / v_t and ω' R = (5/2) μ(1+e) v_n.
// Checks: for v_t ≥ v_t*: J, ω', e_t within 1 % of the sliding limits. For v_t ≤ 0.6 v_t* a sticking phase
// must exist (J < 0.99); J ≤ 1 (Coulomb, 0.1 % slack) everywhere and J non-decreasing in v_t.
// (Tangential compliance lets the slip persist somewhat below v_t* — the spring limit μF_n/k_t ∝ δ shrinks
// during restitution — so the regime just below v_t* is not asserted.)
// Finite overlap: the lever arm is c = R − δ/2 (docs/physics.md, "Hertz–Mindlin equations"), so ω' falls short of the
// rigid-body value by κ δ_max/(2R), κ = 0.8176 (Hertz force-weighted mean overlap, physics_harness.h):
// 0.26 % for steel, 1.09 % for the soft polyethylene sphere (δ_max/R = 2.7 %). The reference for ω'
// carries this analytic correction (δ_max from Hertz theory at v_n).
TEST_CASE("Chung-Ooi test 5: fixed v_n, increasing v_t: sticking-to-sliding transition at v_t = 3.5 mu (1+e) v_n") {
    const double R = 1e-5, vn = 5.0, e = 1.0, mu = 0.3;
    const double k = mu * (1 + e);
    const double vtStar = 3.5 * k * vn;
    for (const MaterialSpec& m : {kSteel, kPolyethylene}) {
        double jPrev = 0;
        for (double vt : {0.1, 1.0, 2.0, 4.0, 6.0, 8.0, 9.0, 10.0, 11.0, 12.0, 14.0, 17.0, 21.0}) {
            INFO("material " << m.name << ", v_t " << vt);
            const PlaneImpact p = impactOnPlane(m, rigidWallFor(m), e, mu, R, Vec3(vt, 0, -vn), Vec3::Zero());
            const double J = (vt - p.v1.x()) / (k * vn);
            const double jOmega = 2 * R * p.w1.y() / (5 * k * vn);
            const double et = p.v1.x() / vt;
            const double jRigid = std::min(vt / vtStar, 1.0);
            report("test5 %-12s v_t %5.1f  J %.5f (rigid %.5f)  J_omega %.5f  e_t %.5f (slide lim %.5f)\n",
                   m.name.c_str(), vt, J, jRigid, jOmega, et, 1 - k * vn / vt);
            CHECK(J <= 1.001);
            CHECK(J >= jPrev - 1e-6);
            jPrev = J;
            if (vt >= vtStar) {
                CHECK(relErr(J, 1.0) < 0.01);
                const double dMax = hertzImpact(eStar(m, rigidWallFor(m)), R, sphereMass(m.rho, R), vn).deltaMax;
                CHECK(relErr(jOmega, 1.0 - kHertzMeanOverlapFraction * dMax / (2 * R)) < 0.01);
                CHECK(relErr(et, 1 - k * vn / vt) < 0.01);
            }
            if (vt <= 0.6 * vtStar) CHECK(J < 0.99);
        }
    }
}

// Test 6 — Chung & Ooi (2011) test 6: sphere (Al alloy; nylon), R = 0.1 m, hits a rigid plane with
// v_n = 0.2 m/s, no tangential velocity and spin ω0 = 0.175…21 rad/s (about y), e = 0.5, μ = 0.4.
// Reference: rigid-body impulse theory with Coulomb friction (as in test 4). The initial contact-point slip
// is −R ω0 x̂; friction pushes the sphere along +x and slows the spin. Sliding throughout iff
// R ω0 ≥ 3.5 μ(1+e) v_n, i.e. ω0 ≥ ω0* = 4.2 rad/s; then v_t' = μ(1+e) v_n = 0.12 m/s and
// ω' = ω0 − (5/2) μ(1+e) v_n / R = ω0 − 3 rad/s. (Sticking, rigid: v_t' = 2 ω0 R / 7 < μ(1+e) v_n.)
// Tolerance: 1 % on v_t' and ω' for ω0 ≥ ω0*; for ω0 ≤ 0.6 ω0* a sticking phase must exist
// (v_t' < 0.99 μ(1+e) v_n); v_t' ≤ μ(1+e)v_n (0.1 % slack) everywhere.
TEST_CASE("Chung-Ooi test 6: spinning sphere on plane rebounds with the rigid-body sliding-limit v_t and omega for large spin") {
    const double R = 0.1, vn = 0.2, e = 0.5, mu = 0.4;
    const double k = mu * (1 + e);
    const double omegaStar = 3.5 * k * vn / R;
    for (const MaterialSpec& m : {kAlAlloy, kNylon})
        for (double w0 : {0.175, 1.0, 2.0, 4.2, 6.0, 10.0, 15.0, 21.0}) {
            INFO("material " << m.name << ", omega0 " << w0);
            const PlaneImpact p = impactOnPlane(m, rigidWallFor(m), e, mu, R, Vec3(0, 0, -vn), Vec3(0, w0, 0));
            const double vtLim = k * vn, omLim = w0 - 2.5 * k * vn / R;
            report("test6 %-10s w0 %6.3f  v_t' %.5f (slide lim %.5f, rigid stick %.5f)  w' %.4f (slide lim %.4f)"
                   "  e_n %.5f\n",
                   m.name.c_str(), w0, p.v1.x(), vtLim, 2 * w0 * R / 7, p.w1.y(), omLim, p.v1.z() / vn);
            CHECK(p.v1.x() > 0);
            CHECK(p.v1.x() <= 1.001 * vtLim);
            if (w0 >= omegaStar) {
                CHECK(relErr(p.v1.x(), vtLim) < 0.01);
                CHECK(relErr(p.w1.y(), omLim) < 0.01);
            }
            if (w0 <= 0.6 * omegaStar) CHECK(p.v1.x() < 0.99 * vtLim);
        }
}

// Test 7 — Chung & Ooi (2011) test 7: two identical spheres (Al alloy; copper), R = 0.1 m, ±0.2 m/s head on
// along z, both spinning with ω0 ŷ (0.175…21 rad/s), e = 0.5, μ = 0.4. This checks the particle–particle
// tangential path (tests 4–6 use tool contacts). Reference: rigid-body impulse theory for two spheres: the
// contact-point slip of A (below) relative to B is 2 R ω0 x̂, normal impulse P = (m/2)(1+e)(2 v_n); each
// sphere's slip contribution changes by 3.5 J/m per tangential impulse J, so the slip closes by 7 J/m.
// Sliding throughout iff 2 R ω0 ≥ 7 μ(1+e) v_n, ω0 ≥ ω0* = 4.2 rad/s; then A gets v_x' = −μ(1+e)v_n, B gets
// +μ(1+e)v_n (0.12 m/s), and both spins drop by (5/2) μ(1+e) v_n / R = 3 rad/s.
// Tolerance: 1 % for ω0 ≥ ω0*; the Coulomb bound |v_x'| ≤ μ(1+e)v_n (0.1 % slack) everywhere.
TEST_CASE("Chung-Ooi test 7: two spinning spheres rebound with the rigid-body sliding-limit v_t and omega for large spin") {
    const double R = 0.1, vn = 0.2, e = 0.5, mu = 0.4;
    const double k = mu * (1 + e);
    const double omegaStar = 7 * k * vn / (2 * R);
    for (const MaterialSpec& m : {kAlAlloy, kCopper})
        for (double w0 : {0.175, 2.0, 4.2, 6.0, 10.0, 21.0}) {
            INFO("material " << m.name << ", omega0 " << w0);
            const PairImpact p = impactOfPair(m, e, mu, R, vn, Vec3(0, w0, 0));
            const double vtLim = k * vn, omLim = w0 - 2.5 * k * vn / R;
            report("test7 %-10s w0 %6.3f  vA_x' %.5f vB_x' %.5f (slide lim -/+%.5f)  wA' %.4f wB' %.4f (slide lim %.4f)\n",
                   m.name.c_str(), w0, p.vA.x(), p.vB.x(), vtLim, p.wA.y(), p.wB.y(), omLim);
            CHECK(std::abs(p.vA.x()) <= 1.001 * vtLim);
            CHECK(std::abs(p.vB.x()) <= 1.001 * vtLim);
            if (w0 >= omegaStar) {
                CHECK(relErr(-p.vA.x(), vtLim) < 0.01);
                CHECK(relErr(p.vB.x(), vtLim) < 0.01);
                CHECK(relErr(p.wA.y(), omLim) < 0.01);
                CHECK(relErr(p.wB.y(), omLim) < 0.01);
            }
        }
}

// Test 8 — Chung & Ooi (2011) test 8: two unequal spheres of the same material (Al alloy; nylon),
// R₂ = 5 R₁ (R₁ = 0.02 m, R₂ = 0.1 m), the small one moving at v_n = 0.2 m/s towards the big one at rest,
// the small one spinning at ω0 about y, e = 0.5, μ = 0.4. Reference: rigid-body impulse theory with
// Coulomb friction for two spheres. Normal impulse P = m*(1+e)v_n; a tangential impulse J changes the
// contact-point slip by J (3.5/m₁ + 3.5/m₂) = 3.5 J/m* (1/m + R²/I = 3.5/m for each solid sphere). The
// initial slip is R₁ω0, so the contact slides throughout iff R₁ω0 ≥ 3.5 μ(1+e) v_n, ω0* = 21 rad/s. Then
// J = μP: Δv₁ = μP/m₁, Δv₂ = μP/m₂ (opposite), Δω₁ = 2.5 μP/(m₁R₁), Δω₂ = 2.5 μP/(m₂R₂).
// Checks (regime, as the issue asks for tests 5–8): for ω0 ≥ 1.5 ω0* the sliding-limit changes within
// 2 % (the lever arm c = R − δ/2 lowers the spin changes by ≈ κ δ_max/(2R), below 0.3 % here); for
// ω0 ≤ 0.3 ω0* the contact sticks: the final contact-point slip is below 10 % of the initial one and the
// tangential impulse stays below the Coulomb value μP (0.1 % slack) everywhere.
TEST_CASE("Chung-Ooi test 8: unequal spheres (R2 = 5 R1) slide above and stick below the rigid-body spin threshold") {
    const double R1 = 0.02, R2 = 0.1, vn = 0.2, e = 0.5, mu = 0.4;
    const double omegaStar = 3.5 * mu * (1 + e) * vn / R1;
    for (const MaterialSpec& m : {kAlAlloy, kNylon})
        for (double w0 : {2.0, 6.0, 35.0, 60.0}) {
            INFO("material " << m.name << ", omega0 " << w0);
            const double m1 = sphereMass(m.rho, R1), m2 = sphereMass(m.rho, R2);
            const double mS = m1 * m2 / (m1 + m2), rS = R1 * R2 / (R1 + R2);
            const HertzImpact h = hertzImpact(eStar(m, m), rS, mS, vn);
            SceneSpec s;
            s.dt = h.duration / 1000;
            s.impactSpeed = vn;
            s.materials = {m};
            s.pairs = {{m.name, m.name, e, mu, 0.0}};
            const double gap = 3.0 * vn * s.dt;
            s.groups = {{m.name,
                         {{Vec3(0, 0, -(R1 + gap)), Vec3(0, 0, vn), Vec3(0, w0, 0), R1},
                          {Vec3(0, 0, R2), Vec3::Zero(), Vec3::Zero(), R2}}}};
            Simulation sim(s.scene());
            const World& w = sim.world();
            const ImpactRecord rec = runImpact(
                sim, [&] { return R1 + R2 - (w.x[1] - w.x[0]).norm(); }, [&] { return w.force[0].norm(); }, 30000);
            REQUIRE(rec.separated);
            const double P = mS * (1 + e) * vn;
            const double J = m1 * std::abs(w.v[0].x());  // tangential impulse on the small sphere
            // Contact-point slip (small sphere's material point minus the big one's), along x.
            const double slip0 = R1 * w0;
            const double slip1 = (w.v[0].x() + R1 * w.omega[0].y()) - (w.v[1].x() - R2 * w.omega[1].y());
            report("test8 %-9s w0 %5.1f (w0* %.1f)  J/(mu P) %.5f  slip'/slip0 %.4f  dw1 %.4f (lim %.4f)  dw2 %.5f (lim %.5f)\n",
                   m.name.c_str(), w0, omegaStar, J / (mu * P), slip1 / slip0, w0 - w.omega[0].y(),
                   2.5 * mu * P / (m1 * R1), w.omega[1].y(), 2.5 * mu * P / (m2 * R2));
            CHECK(J <= 1.001 * mu * P);
            if (w0 >= 1.5 * omegaStar) {
                CHECK(relErr(J, mu * P) < 0.02);
                CHECK(relErr(m2 * std::abs(w.v[1].x()), mu * P) < 0.02);
                CHECK(relErr(w0 - w.omega[0].y(), 2.5 * mu * P / (m1 * R1)) < 0.02);
                CHECK(relErr(std::abs(w.omega[1].y()), 2.5 * mu * P / (m2 * R2)) < 0.02);
                CHECK(w.omega[1].y() < 0);  // friction +x at the big sphere's bottom spins it about −y
            }
            if (w0 <= 0.3 * omegaStar) CHECK(std::abs(slip1) < 0.1 * slip0);
        }
}
