// Realised restitution at the time steps scenes use: the clamped Hertz contact with its damping fitted
// for the contact's own step count (restitution_calibration.h) must rebound with the input e within
// 0.1 % from 20 steps per contact up, at any impact speed and wherever in a step the contact begins.
//
// The reference is the contact law's definition: e = −v_n'/v_n, the ratio of normal rebound to impact
// speed (for Thornton's law, e = e_0 e_Th(v) with e_Th of Thornton 1997, eq. 41). What is tested is the
// whole engine (scene parser, contact detection, kernel, velocity Verlet) against that number; the
// calibration table is built from a separate one-dimensional model, not from these runs.
// Before the calibration the same engine measured, for e = 0.65: 0.6473 at 20 steps per contact and
// 0.6531 at 25 in the drop test (the onset phase moved it by ±0.9 %), and −5.4 % on average at e = 0.2.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "contact_models/restitution_law.h"
#include "sandbox/core/json.h"
#include "tests/chung_ooi_cases.h"
#include "tests/run_helpers.h"

using namespace rasp;
using namespace rasp::phys;

namespace {

constexpr double kTol = 1e-3;  // 0.1 % relative (issue: "within 0.1 % of the input from 20 steps per contact up")

/// A sphere hitting the plane z = 0 head-on at speed V, dt = Hertz contact time / N, the contact
/// beginning a fraction `phase` of a step after a step (the onset phase the old damping was sensitive to).
double planeRebound(const MaterialSpec& sphere, const MaterialSpec& wall, double e, double R, double V, int N,
                    double phase, double yieldVelocity = 0, double mu = 0, double thetaDeg = 0,
                    Vec3* vOut = nullptr) {
    const double th = thetaDeg * kPi / 180;
    const Vec3 v0(V * std::sin(th), 0, -V * std::cos(th));
    SceneSpec s = planeSpec(sphere, wall, e, mu, R, v0, Vec3::Zero(), N);
    // The scene check also resolves the sphere–sphere pair (stiffer than a sphere on soft Al alloy),
    // which never touches here.
    s.minStepsPerContact = 10;
    s.maxRayleighFraction = 1;  // one impact: the Rayleigh-wave limit of dense packings does not apply
    s.pairs[1].yieldVelocity = yieldVelocity;
    const double vn = -v0.z();
    s.groups[0].spheres[0].x.z() = R + (3.0 + phase) * vn * s.dt;
    Simulation sim(s.scene());
    const World& w = sim.world();
    const ImpactRecord rec = runImpact(
        sim, [&] { return R - w.x[0].z(); }, [&] { return 0.0; }, 40LL * N);
    REQUIRE(rec.separated);
    if (vOut) *vOut = w.v[0];
    return w.v[0].z() / vn;
}

}  // namespace

TEST_CASE("sphere on a plane rebounds with the input e within 0.1% from 20 steps per contact, 0.05-10 m/s, any onset phase") {
    const double R = 2.5e-3;
    double worst = 0;
    for (double e : {0.2, 0.5, 0.65, 0.9})
        for (double V : {0.05, 1.0, 10.0})
            for (int N : {20, 25, 50, 100})
                for (double phase : {0.13, 0.62, 0.97}) {
                    INFO("e " << e << ", V " << V << " m/s, " << N << " steps per contact, onset phase " << phase);
                    const double eOut = planeRebound(kAlOxide, rigidWallFor(kAlOxide), e, R, V, N, phase);
                    worst = std::max(worst, relErr(eOut, e));
                    CHECK(relErr(eOut, e) < kTol);
                }
    report("plane impacts: worst relative error of e %.2e\n", worst);
}

TEST_CASE("two spheres head-on rebound with the input e within 0.1% at 20 and 100 steps per contact") {
    const double R = 5e-4;
    for (double e : {0.5, 0.65})
        for (double vEach : {0.025, 5.0})
            for (int N : {20, 100}) {
                INFO("e " << e << ", relative speed " << 2 * vEach << " m/s, " << N << " steps per contact");
                SceneSpec s = pairSpec(kGlass, e, 0.0, R, vEach, Vec3::Zero(), N);
                s.minStepsPerContact = 15;
                s.maxRayleighFraction = 1;
                Simulation sim(s.scene());
                const World& w = sim.world();
                const ImpactRecord rec = runImpact(
                    sim, [&] { return 2 * R - (w.x[1] - w.x[0]).norm(); }, [&] { return 0.0; }, 40LL * N);
                REQUIRE(rec.separated);
                const double eOut = (w.v[1].z() - w.v[0].z()) / (2 * vEach);
                CHECK(relErr(eOut, e) < kTol);
            }
}

TEST_CASE("Thornton's law is realised within 0.1% at 20 steps per contact: e = e_0 e_Th(v) of Thornton (1997) eq. 41") {
    // v_y = 0.1 m/s: impacts at 0.5, 3.9 and 10 m/s are 5-100 v_y, e_Th from 0.87 down to 0.38.
    const double R = 2.5e-3, vy = 0.1, e0 = 0.9;
    for (double V : {0.5, 3.9, 10.0})
        for (double phase : {0.2, 0.8}) {
            INFO("V " << V << " m/s, onset phase " << phase);
            const double ref = e0 * thorntonRestitution(V, vy);
            const double eOut = planeRebound(kAlOxide, rigidWallFor(kAlOxide), e0, R, V, 20, phase, vy);
            report("thornton V %.1f  e_ref %.5f  e_out %.5f\n", V, ref, eOut);
            CHECK(relErr(eOut, ref) < kTol);
        }
}

TEST_CASE("Chung-Ooi test 4 at 20 steps per contact: normal restitution within 0.1%, sliding tangential ratio within 1%") {
    // Chung & Ooi (2011) test 4 (Kharaz, Gorham & Salman 2001): Al oxide sphere R = 2.5 mm on an Al alloy
    // plane at 3.9 m/s, e = 0.98, μ = 0.092; at θ = 45° > θ* = 32.5° the contact slides throughout and
    // rigid-body impulse theory gives v_t'/v_t = 1 − μ(1+e) cot θ (see test_chung_ooi.cpp, test 4).
    const double R = 2.5e-3, V = 3.9, e = 0.98, mu = 0.092;
    for (double theta : {45.0, 70.0}) {
        INFO("theta " << theta << " deg");
        Vec3 v1;
        const double vnRatio = planeRebound(kAlOxide, kAlAlloyT4, e, R, V, 20, 0.4, 0.0, mu, theta, &v1);
        CHECK(relErr(vnRatio, e) < kTol);
        const double th = theta * kPi / 180;
        const double etRef = 1 - mu * (1 + e) / std::tan(th);
        CHECK(relErr(v1.x() / (V * std::sin(th)), etRef) < 0.01);
    }
}

TEST_CASE("Dual-Rasp time step: zirconia struck at tooth-tip speeds rebounds with e_pt and e_pp within 0.1%") {
    // scenes/dual_rasp.yaml: dt = 1.9e-6 s, E = 5e7 Pa zirconia (R = 0.5 mm) on Al 6061, e_pt = 0.65,
    // e_pp = 0.5; tooth tips move at 4.6-8 m/s (2000 rpm, 22 mm radius plus the cuttings' own speed).
    const MaterialSpec zr{"zirconia", 5.0e7, 0.3, 6000}, al{"al6061", 6.89e10, 0.33, 2700};
    const double dt = 1.9e-6, R = 5e-4;
    for (double V : {0.05, 4.6, 8.0}) {
        INFO("tooth strike at " << V << " m/s");
        const double tc = hertzImpact(eStar(zr, al), R, sphereMass(zr.rho, R), V).duration;
        const int N = int(std::lround(tc / dt));  // the scene's resolution of this strike
        REQUIRE(N >= 20);
        CHECK(relErr(planeRebound(zr, al, 0.65, R, V, N, 0.55), 0.65) < kTol);
        SceneSpec s = pairSpec(zr, 0.5, 0.5, R, V / 2, Vec3::Zero(), N);
        s.minStepsPerContact = 15;
        Simulation sim(s.scene());
        const World& w = sim.world();
        REQUIRE(runImpact(sim, [&] { return 2 * R - (w.x[1] - w.x[0]).norm(); }, [&] { return 0.0; }, 40LL * N).separated);
        CHECK(relErr((w.v[1].z() - w.v[0].z()) / V, 0.5) < kTol);
    }
}

TEST_CASE("drop test realises e_pt = 0.65 within 0.1% at 20, 25, 50 and 100 steps per contact") {
    // Riccobono et al., section 5.2 (scenes/drop_test.yaml): 1 mm zirconia sphere dropped 50 mm on
    // Al 6061-T6, e = v'/v of the first bounce. The Hertz contact time at the impact speed (0.99 m/s) is
    // 6.7e-5 s. Gravity acts during the contact (g t_c / v ≈ 7e-4), well inside the tolerance.
    for (int N : {20, 25, 50, 100}) {
        INFO(N << " steps per contact");
        const std::string out = "build/test_out/drop_resolution_" + std::to_string(N);
        REQUIRE(test::runQuiet("scenes/drop_test.yaml", out,
                               {"time.dt=" + num(6.7e-5 / N), "time.min_steps_per_contact=15", "time.duration=0.102"}) == 0);
        const Json s = readJsonFile(out + "/summary.json");
        CHECK(relErr(s["experiment"]["restitution"].get<double>(), 0.65) < kTol);
    }
}
