// The shipped Chung & Ooi (2011) benchmark scenes (Granular Matter 13:643–656; set-ups and materials
// in docs/physics.md, "Chung & Ooi benchmark data"), scenes/chung_ooi/*.yaml: one case of each of tests
// 1–7 of tests/test_chung_ooi.cpp, as a file a user runs with `build/sandbox run`.
//  - "reproduce their benchmark": each file is loaded with loadScene, one contact is run with runImpact
//    (stopped at the file's own duration, so the duration must cover the contact), and the measured
//    quantity is checked against the closed-form reference at the tolerance of the matching test in
//    test_chung_ooi.cpp. The references come from Hertz theory (Johnson 1985, §11.4) and rigid-body
//    impulse theory with Coulomb friction (Maw, Barber & Fawcett 1976; Wu, Thornton & Li 2003), computed
//    here from the data of docs/physics.md, "Chung & Ooi benchmark data" — never from the engine or the file.
//  - "parse to the scenes the harness builds": each file gives the same Scene as the SceneSpec that
//    test_chung_ooi.cpp's impactOnPlane / impactOfPair build for that case, so the files cannot drift
//    from the tests. Derived numbers (dt = t_c / steps, the start position 3 v dt from contact, the 45°
//    velocity) are written in the files to 17 significant digits; they are compared to 1e-12 relative
//    (a few thousand ulps) so that a different libm rounding of pow/sin cannot fail the comparison.
//    The duration is the exception: the harness's 1 s is only a step cap that runImpact never reaches;
//    the files carry a duration just longer than the contact (checked by the first test case).
// Conventions as in test_chung_ooi.cpp: the plane is z = 0 with outward normal +z; an oblique sphere
// arrives with velocity (v_t, 0, −v_n); ω_y > 0 is the rolling sense for motion along +x; a "rigid" plane
// is a wall material with E = 1e4 E_sphere (same ν, ρ).
//
// Set RASP_TEST_VERBOSE=1 to print every measured value.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/chung_ooi_cases.h"

using namespace rasp;
using namespace rasp::phys;

namespace {

const std::string kDir = "scenes/chung_ooi/";

// The representative case of each test (values of the test_chung_ooi.cpp grids).
struct T1 { static constexpr double R = 0.01, vEach = 10.0; static constexpr int steps = 2000; };
struct T2 { static constexpr double R = 0.1, V = 0.2; static constexpr int steps = 2000; };
struct T3 { static constexpr double R = 2.5e-3, V = 3.9, e = 0.6; };
struct T4 { static constexpr double R = 2.5e-3, V = 3.9, e = 0.98, mu = 0.092, deg = 45; };
struct T5 { static constexpr double R = 1e-5, vn = 5.0, vt = 14.0, e = 1.0, mu = 0.3; };
struct T6 { static constexpr double R = 0.1, vn = 0.2, e = 0.5, mu = 0.4, w0 = 10.0; };
struct T7 { static constexpr double R = 0.1, vn = 0.2, e = 0.5, mu = 0.4, w0 = 10.0; };

Vec3 test4Velocity() {
    const double th = T4::deg * kPi / 180.0;
    return Vec3(T4::V * std::sin(th), 0, -T4::V * std::cos(th));
}

struct ShippedCase {
    std::string file;  ///< under scenes/chung_ooi/
    int test;          ///< Chung & Ooi test number
    SceneSpec harness;
};

std::vector<ShippedCase> shippedCases() {
    return {
        {"test1_two_spheres_glass.yaml", 1, pairSpec(kGlass, 1.0, 0.0, T1::R, T1::vEach, Vec3::Zero(), T1::steps)},
        {"test2_sphere_plane_al_alloy.yaml", 2,
         planeSpec(kAlAlloy, rigidWallFor(kAlAlloy), 1.0, 0.0, T2::R, Vec3(0, 0, -T2::V), Vec3::Zero(), T2::steps)},
        {"test3_damped_impact_al_oxide.yaml", 3,
         planeSpec(kAlOxide, rigidWallFor(kAlOxide), T3::e, 0.0, T3::R, Vec3(0, 0, -T3::V), Vec3::Zero())},
        {"test4_oblique_al_oxide_45deg.yaml", 4,
         planeSpec(kAlOxide, kAlAlloyT4, T4::e, T4::mu, T4::R, test4Velocity(), Vec3::Zero())},
        {"test5_oblique_steel_vt14.yaml", 5,
         planeSpec(kSteel, rigidWallFor(kSteel), T5::e, T5::mu, T5::R, Vec3(T5::vt, 0, -T5::vn), Vec3::Zero())},
        {"test6_spinning_al_alloy.yaml", 6,
         planeSpec(kAlAlloy, rigidWallFor(kAlAlloy), T6::e, T6::mu, T6::R, Vec3(0, 0, -T6::vn), Vec3(0, T6::w0, 0))},
        {"test7_two_spinning_spheres_al_copper.yaml", 7,
         pairSpec(kAlAlloy, T7::e, T7::mu, T7::R, T7::vn, Vec3(0, T7::w0, 0))},
    };
}

// ---- one contact of a loaded scene ----------------------------------------------------------------------

/// One sphere (index 0) against the scene's single plane tool; run until separation, at most the file's
/// duration (so a file whose duration does not cover the contact fails the REQUIREs).
struct PlaneRun {
    ImpactRecord rec;
    Vec3 v1, w1;  ///< after separation
};
PlaneRun runOnPlane(const Scene& scene) {
    REQUIRE(scene.particles.size() == 1);
    REQUIRE(scene.particles[0].entries.size() == 1);
    REQUIRE(scene.tools.size() == 1);
    const ToolDef& plane = scene.tools[0];
    REQUIRE(plane.shape == ToolDef::Shape::Plane);
    REQUIRE(plane.orientationAngleDeg == 0.0);
    const Vec3 n = plane.planeNormal.normalized(), p = plane.position;
    Simulation sim(scene);
    const World& w = sim.world();
    const double R = w.radius[0];
    PlaneRun out;
    out.rec = runImpact(
        sim, [&] { return R - n.dot(w.x[0] - p); }, [&] { return toolNormalForce(w, 0); }, sim.stepsTotal());
    out.v1 = w.v[0];
    out.w1 = w.omega[0];
    REQUIRE(out.rec.contacted);
    REQUIRE(out.rec.separated);  // within the file's duration
    return out;
}

/// Two spheres (A = index 0 below, B = index 1 above) meeting head on; as runOnPlane.
struct PairRun {
    ImpactRecord rec;
    Vec3 vA, wA, vB, wB;  ///< after separation
};
PairRun runPair(const Scene& scene) {
    REQUIRE(scene.particles.size() == 1);
    REQUIRE(scene.particles[0].entries.size() == 2);
    REQUIRE(scene.tools.empty());
    Simulation sim(scene);
    const World& w = sim.world();
    const double rSum = w.radius[0] + w.radius[1];
    PairRun out;
    out.rec = runImpact(
        sim, [&] { return rSum - (w.x[1] - w.x[0]).norm(); }, [&] { return w.force[0].norm(); }, sim.stepsTotal());
    out.vA = w.v[0];
    out.wA = w.omega[0];
    out.vB = w.v[1];
    out.wB = w.omega[1];
    REQUIRE(out.rec.contacted);
    REQUIRE(out.rec.separated);  // within the file's duration
    return out;
}

// ---- comparison of a parsed file with the harness's scene -------------------------------------------------

bool same(double a, double b) { return a == b || std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b)); }

void checkSame(const std::string& what, double file, double harness) {
    INFO(what << ": file " << num(file) << ", harness " << num(harness));
    CHECK(same(file, harness));
}
void checkSame(const std::string& what, const Vec3& file, const Vec3& harness) {
    for (int k = 0; k < 3; ++k) checkSame(what + "[" + std::to_string(k) + "]", file[k], harness[k]);
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------
// Each file's header comment states the same reference and value; the tolerances are those of
// test_chung_ooi.cpp for the same test.
TEST_CASE("shipped Chung & Ooi scene files reproduce their benchmark") {
    // Test 1: Hertz theory (Johnson 1985, §11.4) with V = the relative normal speed 20 m/s, R* = R/2,
    // m* = m/2. Tolerances: 1 % engine vs formula; 0.2 % formula vs physics.md's computed numbers.
    SUBCASE("test 1: two glass spheres, elastic Hertz impact") {
        const Scene s = loadScene(kDir + "test1_two_spheres_glass.yaml");
        const HertzImpact h = hertzImpact(eStar(kGlass, kGlass), T1::R / 2, sphereMass(kGlass.rho, T1::R) / 2, 2 * T1::vEach);
        CHECK(relErr(h.deltaMax, 274.1e-6) < 0.002);
        CHECK(relErr(h.forceMax, 10.70e3) < 0.002);
        CHECK(relErr(h.duration, 40.3e-6) < 0.002);
        const PairRun p = runPair(s);
        report("scene test1 glass     dmax %.5e (Hertz %.5e)  Fmax %.5e (%.5e)  tc %.5e (%.5e)  tEnd %.3e of %.3e s\n",
               p.rec.maxOverlap, h.deltaMax, p.rec.maxForce, h.forceMax, p.rec.duration(), h.duration, p.rec.tEnd,
               s.time.duration);
        CHECK(relErr(p.rec.maxOverlap, h.deltaMax) < 0.01);
        CHECK(relErr(p.rec.maxForce, h.forceMax) < 0.01);
        CHECK(relErr(p.rec.duration(), h.duration) < 0.01);
    }
    // Test 2: Hertz theory with R* = R, m* = m on the rigid plane (E_wall = 1e4 E). Tolerances as test 1.
    SUBCASE("test 2: Al alloy sphere on a rigid plane, elastic Hertz impact") {
        const Scene s = loadScene(kDir + "test2_sphere_plane_al_alloy.yaml");
        const HertzImpact h = hertzImpact(eStar(kAlAlloy, rigidWallFor(kAlAlloy)), T2::R, sphereMass(kAlAlloy.rho, T2::R), T2::V);
        CHECK(relErr(h.deltaMax, 49.7e-6) < 0.002);
        CHECK(relErr(h.forceMax, 11.37e3) < 0.002);
        CHECK(relErr(h.duration, 732e-6) < 0.002);
        const PlaneRun p = runOnPlane(s);
        report("scene test2 al_alloy  dmax %.5e (Hertz %.5e)  Fmax %.5e (%.5e)  tc %.5e (%.5e)  tEnd %.3e of %.3e s\n",
               p.rec.maxOverlap, h.deltaMax, p.rec.maxForce, h.forceMax, p.rec.duration(), h.duration, p.rec.tEnd,
               s.time.duration);
        CHECK(relErr(p.rec.maxOverlap, h.deltaMax) < 0.01);
        CHECK(relErr(p.rec.maxForce, h.forceMax) < 0.01);
        CHECK(relErr(p.rec.duration(), h.duration) < 0.01);
    }
    // Test 3: the definition e = v'_n / v_n with the input as target, speed-independent for the Hertzian
    // damping (Tsuji et al. 1992; Thornton et al. 2013, Powder Technol. 233:30). Tolerance 0.5 %.
    SUBCASE("test 3: Al oxide, e = 0.6 at 3.9 m/s, restitution") {
        const Scene s = loadScene(kDir + "test3_damped_impact_al_oxide.yaml");
        const PlaneRun p = runOnPlane(s);
        const double eOut = p.v1.z() / T3::V;
        report("scene test3 al_oxide  e_out %.6f (e_in %.2f, rel err %.2e)  tEnd %.3e of %.3e s\n", eOut, T3::e,
               relErr(eOut, T3::e), p.rec.tEnd, s.time.duration);
        CHECK(relErr(eOut, T3::e) < 0.005);
    }
    // Test 4 (after Kharaz, Gorham & Salman 2001): rigid-body impulse theory with Coulomb friction (Maw,
    // Barber & Fawcett 1976; Wu, Thornton & Li 2003). At 45°, tan θ = 1 ≥ 3.5 μ(1+e) = 0.638: sliding
    // throughout, e_t = 1 − μ(1+e) cot θ, ω' = (5/2) μ(1+e) v cos θ / R (rolling sense, +y here),
    // contact-point rebound tan θ'_c = (tan θ − 3.5 μ(1+e))/e, centre tan θ' = (tan θ − μ(1+e))/e.
    // Finite overlap: the lever is c = R − δ/2 (docs/physics.md, "Hertz–Mindlin equations"), so ω' is the rigid-body
    // value times (1 − κ δ_max/(2R)), κ = kHertzMeanOverlapFraction = 0.8176 (the force-weighted mean
    // overlap of a Hertz impact), δ_max from Hertz theory at v_n; the references for ω' and the
    // contact-point angle carry that correction, ω' is also checked against the rigid-body value and the
    // contact-point angle against the rigid-body angle (2 %), as in test_chung_ooi.cpp. Tolerance 1 %.
    SUBCASE("test 4: Al oxide on Al alloy at 45 deg, rigid-body sliding limits") {
        const Scene s = loadScene(kDir + "test4_oblique_al_oxide_45deg.yaml");
        const double th = T4::deg * kPi / 180.0, R = T4::R, e = T4::e;
        const double k = T4::mu * (1 + e);
        const Vec3 v0 = test4Velocity();
        const double vt = v0.x(), vn = -v0.z();
        REQUIRE(std::tan(th) >= 3.5 * k);  // sliding regime
        const PlaneRun p = runOnPlane(s);
        const double et = p.v1.x() / vt;
        const double om = p.w1.y();
        const double reboundC = std::atan((p.v1.x() - R * om) / p.v1.z());
        const double reboundCom = std::atan(p.v1.x() / p.v1.z());
        const double etLim = 1 - k / std::tan(th);
        const double omLim = 2.5 * k * vn / R;
        const double dMax = hertzImpact(eStar(kAlOxide, kAlAlloyT4), R, sphereMass(kAlOxide.rho, R), vn).deltaMax;
        const double omLimLever = omLim * (1 - kHertzMeanOverlapFraction * dMax / (2 * R));
        const double reboundCLimRigid = std::atan((std::tan(th) - 3.5 * k) / e);
        const double reboundCLim = std::atan((vt * etLim - R * omLimLever) / (e * vn));
        const double reboundComLim = std::atan((std::tan(th) - k) / e);
        report("scene test4 45 deg    e_t %.5f (lim %.5f)  w' %.3f (lim %.3f, lever %.3f) rad/s  rebound_c %.3f (lim %.3f,"
               " rigid %.3f) deg  rebound_com %.3f (lim %.3f) deg  tEnd %.3e of %.3e s\n",
               et, etLim, om, omLim, omLimLever, reboundC * 180 / kPi, reboundCLim * 180 / kPi,
               reboundCLimRigid * 180 / kPi, reboundCom * 180 / kPi, reboundComLim * 180 / kPi, p.rec.tEnd,
               s.time.duration);
        CHECK(relErr(et, etLim) < 0.01);
        CHECK(relErr(om, omLimLever) < 0.01);
        CHECK(relErr(om, omLim) < 0.01);
        CHECK(relErr(reboundC, reboundCLim) < 0.01);
        CHECK(relErr(reboundC, reboundCLimRigid) < 0.02);
        CHECK(relErr(reboundCom, reboundComLim) < 0.01);
    }
    // Test 5: rigid-body impulse theory (as test 4). v_t = 14 m/s ≥ v_t* = 3.5 μ(1+e) v_n = 10.5 m/s:
    // J = |Δv_t| / (μ(1+e) v_n) = 1, e_t = 1 − μ(1+e) v_n / v_t, and J_ω = 2 R ω' / (5 μ(1+e) v_n) =
    // 1 − κ δ_max/(2R) with the lever-arm correction of test 4. Tolerance 1 %; J ≤ 1 (Coulomb, 0.1 % slack).
    SUBCASE("test 5: steel, v_n 5 m/s, v_t 14 m/s, tangential impulse") {
        const Scene s = loadScene(kDir + "test5_oblique_steel_vt14.yaml");
        const double k = T5::mu * (1 + T5::e), vt = T5::vt, vn = T5::vn, R = T5::R;
        REQUIRE(vt >= 3.5 * k * vn);  // sliding regime
        const PlaneRun p = runOnPlane(s);
        const double J = (vt - p.v1.x()) / (k * vn);
        const double jOmega = 2 * R * p.w1.y() / (5 * k * vn);
        const double et = p.v1.x() / vt;
        const double dMax = hertzImpact(eStar(kSteel, rigidWallFor(kSteel)), R, sphereMass(kSteel.rho, R), vn).deltaMax;
        const double jOmegaRef = 1.0 - kHertzMeanOverlapFraction * dMax / (2 * R);
        report("scene test5 steel     J %.5f (1)  J_omega %.5f (lever %.5f)  e_t %.5f (lim %.5f)  tEnd %.3e of %.3e s\n",
               J, jOmega, jOmegaRef, et, 1 - k * vn / vt, p.rec.tEnd, s.time.duration);
        CHECK(J <= 1.001);
        CHECK(relErr(J, 1.0) < 0.01);
        CHECK(relErr(jOmega, jOmegaRef) < 0.01);
        CHECK(relErr(et, 1 - k * vn / vt) < 0.01);
    }
    // Test 6: rigid-body impulse theory (as test 4). ω0 = 10 rad/s ≥ ω0* = 3.5 μ(1+e) v_n / R = 4.2 rad/s:
    // v_t' = μ(1+e) v_n = 0.12 m/s, ω0 − ω' = (5/2) μ(1+e) v_n / R = 3 rad/s. Tolerance 1 % on v_t', ω'
    // and ω0 − ω'; v_t' ≤ μ(1+e) v_n (0.1 % slack).
    SUBCASE("test 6: spinning Al alloy sphere on a rigid plane, sliding limits") {
        const Scene s = loadScene(kDir + "test6_spinning_al_alloy.yaml");
        const double k = T6::mu * (1 + T6::e), vn = T6::vn, R = T6::R, w0 = T6::w0;
        REQUIRE(w0 >= 3.5 * k * vn / R);  // sliding regime
        const PlaneRun p = runOnPlane(s);
        const double vtLim = k * vn, dOmLim = 2.5 * k * vn / R;
        report("scene test6 al_alloy  v_t' %.5f (lim %.5f)  w' %.4f (lim %.4f)  w0-w' %.4f (lim %.4f)  e_n %.5f"
               "  tEnd %.3e of %.3e s\n",
               p.v1.x(), vtLim, p.w1.y(), w0 - dOmLim, w0 - p.w1.y(), dOmLim, p.v1.z() / vn, p.rec.tEnd,
               s.time.duration);
        CHECK(p.v1.x() <= 1.001 * vtLim);
        CHECK(relErr(p.v1.x(), vtLim) < 0.01);
        CHECK(relErr(p.w1.y(), w0 - dOmLim) < 0.01);
        CHECK(relErr(w0 - p.w1.y(), dOmLim) < 0.01);
    }
    // Test 7: rigid-body impulse theory for two spheres. ω0 = 10 rad/s ≥ ω0* = 7 μ(1+e) v_n / (2R) =
    // 4.2 rad/s: A (below) v_x' = −μ(1+e) v_n, B +μ(1+e) v_n (0.12 m/s), both ω0 − ω' = (5/2) μ(1+e) v_n / R
    // = 3 rad/s. Tolerance 1 %; |v_x'| ≤ μ(1+e) v_n (0.1 % slack).
    SUBCASE("test 7: two spinning Al alloy spheres, sliding limits") {
        const Scene s = loadScene(kDir + "test7_two_spinning_spheres_al_copper.yaml");
        const double k = T7::mu * (1 + T7::e), vn = T7::vn, R = T7::R, w0 = T7::w0;
        REQUIRE(w0 >= 7 * k * vn / (2 * R));  // sliding regime
        const PairRun p = runPair(s);
        const double vtLim = k * vn, dOmLim = 2.5 * k * vn / R;
        report("scene test7 al_alloy  vA_x' %.5f vB_x' %.5f (lim -/+%.5f)  wA' %.4f wB' %.4f (lim %.4f)"
               "  w0-w' %.4f %.4f (lim %.4f)  tEnd %.3e of %.3e s\n",
               p.vA.x(), p.vB.x(), vtLim, p.wA.y(), p.wB.y(), w0 - dOmLim, w0 - p.wA.y(), w0 - p.wB.y(), dOmLim,
               p.rec.tEnd, s.time.duration);
        CHECK(std::abs(p.vA.x()) <= 1.001 * vtLim);
        CHECK(std::abs(p.vB.x()) <= 1.001 * vtLim);
        CHECK(relErr(-p.vA.x(), vtLim) < 0.01);
        CHECK(relErr(p.vB.x(), vtLim) < 0.01);
        CHECK(relErr(p.wA.y(), w0 - dOmLim) < 0.01);
        CHECK(relErr(p.wB.y(), w0 - dOmLim) < 0.01);
        CHECK(relErr(w0 - p.wA.y(), dOmLim) < 0.01);
        CHECK(relErr(w0 - p.wB.y(), dOmLim) < 0.01);
    }
}

// Each file must give the scene test_chung_ooi.cpp builds for its case (everything that enters the
// physics: model, gravity, materials, pairs, particles, tools, dt and the time-step checks), must start
// with its header comment naming the test, and must be listed in scenes/chung_ooi/README.md.
TEST_CASE("shipped Chung & Ooi scene files parse to the scenes tests/test_chung_ooi.cpp builds") {
    std::string readme;
    {
        std::ifstream in(kDir + "README.md");
        REQUIRE(in.good());
        std::ostringstream ss;
        ss << in.rdbuf();
        readme = ss.str();
    }
    for (const ShippedCase& c : shippedCases()) {
        INFO("file " << kDir << c.file);
        CHECK(readme.find(c.file) != std::string::npos);
        {
            std::ifstream in(kDir + c.file);
            REQUIRE(in.good());
            std::string first;
            std::getline(in, first);
            CHECK(first.rfind("# Chung & Ooi (2011) benchmark test " + std::to_string(c.test) + " ", 0) == 0);
        }
        const Scene f = loadScene(kDir + c.file);
        const Scene h = c.harness.scene();

        CHECK(f.contactModel == h.contactModel);
        checkSame("gravity", f.gravity, h.gravity);

        REQUIRE(f.materials.size() == h.materials.size());
        for (size_t i = 0; i < h.materials.size(); ++i) {
            const MaterialDef &a = f.materials[i], &b = h.materials[i];
            INFO("material " << i << " " << b.name);
            CHECK(a.name == b.name);
            checkSame("E", a.youngsModulus, b.youngsModulus);
            checkSame("nu", a.poissonRatio, b.poissonRatio);
            checkSame("rho", a.density, b.density);
        }

        REQUIRE(f.pairs.size() == h.pairs.size());
        for (size_t i = 0; i < h.pairs.size(); ++i) {
            const PairDef &a = f.pairs[i], &b = h.pairs[i];
            INFO("pair " << i << " [" << b.materialA << ", " << b.materialB << "]");
            CHECK(a.materialA == b.materialA);
            CHECK(a.materialB == b.materialB);
            checkSame("e", a.restitution, b.restitution);
            checkSame("mu", a.friction, b.friction);
            checkSame("mu_r", a.rollingFriction, b.rollingFriction);
        }

        REQUIRE(f.particles.size() == h.particles.size());
        for (size_t g = 0; g < h.particles.size(); ++g) {
            const ParticleGroupDef &a = f.particles[g], &b = h.particles[g];
            INFO("particle group " << g);
            CHECK(a.kind == ParticleGroupDef::Kind::List);
            CHECK(a.kind == b.kind);
            CHECK(a.material == b.material);
            REQUIRE(a.entries.size() == b.entries.size());
            for (size_t i = 0; i < b.entries.size(); ++i) {
                INFO("sphere " << i);
                checkSame("radius", a.entries[i].radius, b.entries[i].radius);
                checkSame("position", a.entries[i].position, b.entries[i].position);
                checkSame("velocity", a.entries[i].velocity, b.entries[i].velocity);
                checkSame("angular_velocity", a.entries[i].omega, b.entries[i].omega);
            }
        }
        CHECK(f.clumps.empty());
        CHECK(h.clumps.empty());

        REQUIRE(f.tools.size() == h.tools.size());
        for (size_t t = 0; t < h.tools.size(); ++t) {
            const ToolDef &a = f.tools[t], &b = h.tools[t];
            INFO("tool " << t << " " << b.name);
            CHECK(a.name == b.name);
            CHECK(a.material == b.material);
            CHECK(a.shape == ToolDef::Shape::Plane);
            CHECK(a.shape == b.shape);
            checkSame("plane normal", a.planeNormal, b.planeNormal);
            checkSame("position", a.position, b.position);
            checkSame("orientation angle", a.orientationAngleDeg, b.orientationAngleDeg);
            CHECK(a.rotation.enabled == b.rotation.enabled);
            CHECK(a.translation.enabled == b.translation.enabled);
        }

        checkSame("dt", f.time.dt, h.time.dt);
        REQUIRE(f.time.impactSpeed.has_value());
        REQUIRE(h.time.impactSpeed.has_value());
        checkSame("impact_speed", *f.time.impactSpeed, *h.time.impactSpeed);
        checkSame("max_rayleigh_fraction", f.time.maxRayleighFraction, h.time.maxRayleighFraction);
        CHECK(f.time.minStepsPerContact == h.time.minStepsPerContact);
        CHECK(f.settle.enabled == h.settle.enabled);
        CHECK(f.experiment.kind == h.experiment.kind);
        // The duration is the file's own (the harness's is a step cap): it must be a positive number of
        // steps; that it covers the contact is checked by the test case above (runImpact stops there).
        CHECK(f.time.duration > f.time.dt);
    }
}
