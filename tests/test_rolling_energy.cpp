// Rolling resistance (EPSD2), energy conservation and determinism, through the public scene format.
// Expected values come from closed-form theory (Newton–Euler for a rolling sphere; conservation of energy
// for an elastic frictionless gas), never from the engine.
//
// Environment: RASP_TEST_QUICK=1 shortens the runs for Debug+ASan CI (energy: 10^4 instead of 10^5 steps;
// determinism: 150 instead of 250 steps; EPSD2: one μ_r instead of two); RASP_TEST_VERBOSE=1 prints the
// measured numbers.
#include <doctest/doctest.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "sandbox/core/types.h"
#include "tests/physics_harness.h"

using namespace rasp;
using namespace rasp::phys;

namespace {
constexpr double kG = 9.81;
}

// EPSD2 — Ai, Chen, Rotter & Ooi (2011), Powder Technol. 206:269 (model type C without damping, as in
// LIGGGHTS `rolling_friction epsd2`): a sphere (R = 5 mm, ρ 2500, E 1e9; floor of the same E) rolls on a
// horizontal plane under gravity with v0 = 0.1 m/s and ω0 = v0/R (no slip), μ = 0.5, μ_r ∈ {0.1, 0.05}.
// Newton–Euler with the friction force F (along x) and the fully mobilised rolling moment
// M = μ_r R* F_n = μ_r R m g (R* = R on a wall), I = 2/5 m R²:
//   m dv/dt = F,  I dω/dt = −R F − μ_r R m g,  rolling v = R ω
//   ⇒ a = −μ_r g / (1 + I/(m R²)) = −(5/7) μ_r g,  stopping distance d = v0² / (2|a|) = 7 v0² / (10 μ_r g)
// (7.136 mm for μ_r = 0.1), needing |F|/F_n = (5/7) μ_r ≤ μ to keep rolling (0.071 ≪ 0.5).
// Elastic preload: the EPSD2 spring starts at M_r = 0 and reaches μ_r R F_n after turning by
// μ_r R F_n / k_r (k_r = k_t R²), i.e. after μ_r F_n / k_t ≈ 3e-8 m of travel here, 4e-6 of d: the lower
// deceleration during spin-up is negligible. Tolerance: 2 % on d. Once stopped the sphere must stay
// (EPSD2 holds it; only the spring's elastic rocking, amplitude ~ μ_r F_n / k_t, remains): it may move
// less than 0.1 % of d during the next 0.05 s. (RASP_TEST_QUICK=1: μ_r = 0.1 only, 0.02 s hold.)
TEST_CASE("EPSD2 rolling resistance stops a rolling sphere after the distance 7 v0^2 / (10 mu_r g) within 2%") {
    const MaterialSpec ball{"ball", 1e9, 0.3, 2500};
    const MaterialSpec floorMat{"floor", 1e9, 0.3, 2500};
    const double R = 5e-3, v0 = 0.1;
    const std::vector<double> muRs = quick() ? std::vector<double>{0.1} : std::vector<double>{0.1, 0.05};
    for (double muR : muRs) {
        INFO("mu_r " << muR);
        const double m = sphereMass(ball.rho, R);
        const double eS = eStar(ball, floorMat);
        // Static Hertz overlap under the weight: m g = (4/3) E* sqrt(R) δ^(3/2)
        const double delta0 = std::pow(3.0 * m * kG / (4.0 * eS * std::sqrt(R)), 2.0 / 3.0);
        SceneSpec s;
        s.model = "hertz_mindlin_epsd2";
        s.gravity = Vec3(0, 0, -kG);
        s.impactSpeed = v0;  // no impact: a nominal speed for the contact-time check
        s.dt = hertzImpact(eS, R, m, v0).duration / 100;
        s.materials = {ball, floorMat};
        s.pairs = {{"ball", "ball", 0.5, 0.5, muR}, {"ball", "floor", 0.5, 0.5, muR}};
        s.groups = {{"ball", {{Vec3(0, 0, R - delta0), Vec3(v0, 0, 0), Vec3(0, v0 / R, 0), R}}}};
        s.planes = {{"floor", "floor", Vec3::UnitZ(), Vec3::Zero()}};
        Simulation sim(s.scene());
        const World& w = sim.world();
        sim.prepare();
        const double dPred = 7.0 * v0 * v0 / (10.0 * muR * kG);
        const double tPred = v0 / (5.0 / 7.0 * muR * kG);
        const long long maxSteps = std::llround(2.0 * tPred / s.dt);
        double xStop = std::nan(""), tStop = std::nan("");
        double xPrev = w.x[0].x(), vPrev = w.v[0].x();
        for (long long k = 0; k < maxSteps; ++k) {
            sim.step();
            const double vx = w.v[0].x();
            if (vx <= 0) {  // first stop: interpolate the zero of v_x between the two steps
                const double f = vPrev / (vPrev - vx);
                xStop = xPrev + f * (w.x[0].x() - xPrev);
                tStop = w.time - s.dt + f * s.dt;
                break;
            }
            xPrev = w.x[0].x();
            vPrev = vx;
        }
        REQUIRE(std::isfinite(xStop));
        const double dist = xStop;  // started at x = 0
        const double holdTime = quick() ? 0.02 : 0.05;
        const long long holdSteps = std::llround(holdTime / s.dt);
        double maxDrift = 0;
        for (long long k = 0; k < holdSteps; ++k) {
            sim.step();
            maxDrift = std::max(maxDrift, std::abs(w.x[0].x() - xStop));
        }
        report("epsd2 mu_r %.2f  stop distance %.6e m (theory %.6e, rel err %.2e)  stop time %.5f s (theory %.5f)"
               "  drift after stop %.3e m\n",
               muR, dist, dPred, relErr(dist, dPred), tStop, tPred, maxDrift);
        CHECK(relErr(dist, dPred) < 0.02);
        CHECK(maxDrift < 1e-3 * dPred);
    }
}

// Energy — an elastic (e = 1), frictionless (μ = 0, μ_r = 0) gas of 1000 spheres (R = 1 mm, E = 1e7, walls
// of the same E) in a closed 40 mm box of 6 planes, no gravity, random directions at 0.5 m/s. Reference:
// with no dissipative force the total energy is conserved (Hertz is conservative: U = 8/15 E* sqrt(R*)
// δ^(5/2)); velocity Verlet is symplectic, so its energy error stays bounded (Hairer, Lubich & Wanner 2006).
// dt = t_c(1 m/s)/100. Tolerance: kinetic + elastic energy within 0.1 % of its initial value at every
// sample (every 100 steps) over 10^5 steps (2 000 with RASP_TEST_QUICK=1, the sanitizer run).
TEST_CASE("Energy: elastic frictionless gas of 1000 spheres in a box conserves kinetic + elastic energy to 0.1%") {
    const MaterialSpec grain{"grain", 1e7, 0.3, 2500};
    const MaterialSpec wallMat{"wall", 1e7, 0.3, 2500};
    const double R = 1e-3, L = 0.04, speed = 0.5;
    const int perSide = 10;
    const double vRelMax = 2 * speed;
    const double m = sphereMass(grain.rho, R);
    SceneSpec s;
    s.model = "hertz_mindlin_epsd2";
    s.impactSpeed = vRelMax;
    s.dt = hertzImpact(eStar(grain, grain), R / 2, m / 2, vRelMax).duration / 100;
    s.materials = {grain, wallMat};
    s.pairs = {{"grain", "grain", 1.0, 0.0, 0.0}, {"grain", "wall", 1.0, 0.0, 0.0}};
    ListGroup g{"grain", {}};
    std::mt19937_64 rng(20240611);
    std::normal_distribution<double> nd(0.0, 1.0);
    const double pitch = L / perSide;
    for (int i = 0; i < perSide; ++i)
        for (int j = 0; j < perSide; ++j)
            for (int k = 0; k < perSide; ++k) {
                Vec3 dir(nd(rng), nd(rng), nd(rng));
                dir.normalize();
                g.spheres.push_back({Vec3((i + 0.5) * pitch, (j + 0.5) * pitch, (k + 0.5) * pitch), speed * dir,
                                     Vec3::Zero(), R});
            }
    s.groups = {g};
    for (int a = 0; a < 3; ++a) {
        const Vec3 n = Vec3::Unit(a);
        s.planes.push_back({"lo" + std::to_string(a), "wall", n, Vec3::Zero()});
        s.planes.push_back({"hi" + std::to_string(a), "wall", -n, L * n});
    }
    Simulation sim(s.scene());
    REQUIRE(sim.world().size() == 1000);
    sim.prepare();
    const long long steps = quick() ? 2000 : 100000;
    const double e0 = sim.kineticEnergy() + sim.elasticEnergy();
    double maxDev = 0, maxElastic = 0;
    for (long long k = 1; k <= steps; ++k) {
        sim.step();
        if (k % 100 == 0) {
            const double el = sim.elasticEnergy();
            const double e = sim.kineticEnergy() + el;
            maxDev = std::max(maxDev, std::abs(e - e0) / e0);
            maxElastic = std::max(maxElastic, el / e0);
        }
    }
    // Sanity: all spheres are still inside the box (no tunnelling through a wall).
    int outside = 0;
    for (const Vec3& x : sim.world().x)
        if ((x.array() < 0).any() || (x.array() > L).any()) ++outside;
    report("energy  %lld steps (dt %.3e s)  max |E-E0|/E0 %.3e  max elastic/E0 %.3e  final E/E0 %.8f\n", steps, s.dt,
           maxDev, maxElastic, (sim.kineticEnergy() + sim.elasticEnergy()) / e0);
    CHECK(outside == 0);
    CHECK(maxElastic > 0);  // contacts did happen
    CHECK(maxDev < 1e-3);
}

// Determinism — the engine is designed to give bit-identical results for repeated runs and for any
// OpenMP thread count (force_loop.h: sorted neighbour rows, one canonical summation order whatever the
// threads' shares, range-crossing contacts added after a barrier in that order, no atomics). Scene: 2500 polydisperse spheres (R 0.8–1.2 mm, solid fraction ≈ 0.35, random
// velocities ≤ 1 m/s and spins ≤ 170 rad/s) in a 30 × 30 mm box of 5 planes, gravity, friction and EPSD2
// rolling resistance, 250 steps (150 with RASP_TEST_QUICK=1). The particle count is above kParallelMin
// (2048, sandbox/core/types.h): smaller scenes run every loop on one thread, which would make the thread-count
// comparison vacuous. The run is kept short because on an oversubscribed machine every OpenMP barrier of
// the 2-thread run can wait for a time slice (docs/performance.md, "Known limits"; running the
// tests with OMP_WAIT_POLICY=passive helps). Reference: the design claim itself; tolerance:
// memcmp-identical x, v, ω arrays (run with 1 thread twice, then with 2 threads).
TEST_CASE("Determinism: 2500-sphere frictional box gives bit-identical state on repeat and with 1 and 2 threads") {
    const MaterialSpec grain{"grain", 5e7, 0.3, 2500};
    const MaterialSpec al{"al6061", 6.89e10, 0.33, 2700};
    const int count = 2500;
    const double Lx = 0.03, Lz = 0.035, rMin = 0.8e-3, rMax = 1.2e-3, vMax = 1.0;
    const double mMin = sphereMass(grain.rho, rMin);
    const double tc = std::min(hertzImpact(eStar(grain, grain), rMin / 2, mMin / 2, 2 * vMax).duration,
                               hertzImpact(eStar(grain, al), rMin, mMin, 2 * vMax).duration);
    SceneSpec base;
    base.model = "hertz_mindlin_epsd2";
    base.gravity = Vec3(0, 0, -kG);
    base.impactSpeed = 2 * vMax;
    base.dt = tc / 60;
    base.materials = {grain, al};
    base.pairs = {{"grain", "grain", 0.5, 0.5, 0.1}, {"grain", "al6061", 0.6, 0.3, 0.05}};
    base.extraParticles = "  - fill:\n      material: grain\n      box: {min: [0, 0, 0], max: " +
                          vec(Vec3(Lx, Lx, Lz)) + "}\n      count: " + std::to_string(count) +
                          "\n      radius: {uniform: {min: " + num(rMin) + ", max: " + num(rMax) +
                          "}}\n      seed: 42\n";
    base.planes = {{"floor", "al6061", Vec3::UnitZ(), Vec3::Zero()},
                   {"x0", "al6061", Vec3::UnitX(), Vec3::Zero()},
                   {"x1", "al6061", -Vec3::UnitX(), Vec3(Lx, 0, 0)},
                   {"y0", "al6061", Vec3::UnitY(), Vec3::Zero()},
                   {"y1", "al6061", -Vec3::UnitY(), Vec3(0, Lx, 0)}};
    const long long steps = quick() ? 150 : 250;

    struct State {
        std::vector<Vec3> x, v, w;
        size_t touching = 0, toolContacts = 0;
        int threadsSeen = 0;
    };
    auto run = [&](int threads) {
        SceneSpec s = base;
        s.threads = threads;
        const auto tBuild = std::chrono::steady_clock::now();
        Simulation sim(s.scene());
        report("determinism  scene build %.2f s\n",
               std::chrono::duration<double>(std::chrono::steady_clock::now() - tBuild).count());
        World& w = sim.world();
        std::mt19937_64 rng(7);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        for (size_t i = 0; i < w.size(); ++i) {
            w.v[i] = Vec3(u(rng), u(rng), u(rng)) * (vMax / std::sqrt(3.0));
            w.omega[i] = Vec3(u(rng), u(rng), u(rng)) * 100.0;
        }
        sim.prepare();
        State st;
        st.threadsSeen = omp_get_max_threads();
        const auto t0 = std::chrono::steady_clock::now();
        for (long long k = 0; k < steps; ++k) sim.step();
        report("determinism  run with %d thread(s): %.2f s, %lld neighbour-list builds, dt %.3e s\n", threads,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), sim.neighbors().builds,
               s.dt);
        st.x = w.x;
        st.v = w.v;
        st.w = w.omega;
        for (char t : sim.neighbors().touching) st.touching += t ? 1 : 0;
        for (const auto& tc2 : w.toolContacts) st.toolContacts += tc2.size();
        return st;
    };
    auto same = [](const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
        return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
    };
    const int savedThreads = omp_get_max_threads();
    const State a = run(1);
    const State b = run(1);
    const State c = run(2);
    omp_set_num_threads(savedThreads);
    report("determinism  %zu particles, %lld steps, touching pairs %zu, tool contacts %zu, threads %d/%d/%d\n",
           a.x.size(), steps, a.touching, a.toolContacts, a.threadsSeen, b.threadsSeen, c.threadsSeen);
    REQUIRE(a.x.size() == size_t(count));
    CHECK(count >= kParallelMin);
    CHECK(c.threadsSeen == 2);
    CHECK(a.touching > 100);     // a real granular interaction, not free flight
    CHECK(a.toolContacts > 10);
    CHECK(same(a.x, b.x));
    CHECK(same(a.v, b.v));
    CHECK(same(a.w, b.w));
    CHECK(same(a.x, c.x));
    CHECK(same(a.v, c.v));
    CHECK(same(a.w, c.w));
}
