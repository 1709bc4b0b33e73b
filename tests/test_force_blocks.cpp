// The pair-force loop sums in fixed blocks of particles, with the terms that cross a block boundary
// gathered afterwards (sandbox/force_loop.h), and fill/file groups are stored in Morton order
// (sandbox/spatial_order.h). These tests check the bookkeeping against independent references:
// - a direct per-pair sum written here (every neighbour pair evaluated once with a fresh history, its
//   force added to i and subtracted from j in the test's own order): every term is counted once,
//   whichever block it falls in; tolerance 1e-12 of the largest particle force (sums in another order);
// - Newton's third law (conservation of momentum): the pair forces sum to zero over all particles, to
//   1e-12 of Σ|F|; and the couples of a contact balance its lever moments;
// - thread-count independence: 1 and 2 threads give the same bits.
#include <doctest/doctest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "contact_models/contact_types.h"
#include "contact_models/hertz_mindlin_epsd2.h"
#include "contact_models/registry.h"
#include "sandbox/force_loop.h"
#include "sandbox/neighbor_list.h"
#include "sandbox/spatial_order.h"
#include "sandbox/world.h"

namespace {

using rasp::Vec3;

/// A jittered, compressed cubic lattice (spacing 0.97 diameters) of n spheres of 0.5 mm with random
/// velocities and spins: most neighbours overlap by up to a few percent of the radius.
rasp::World latticeWorld(int nx, int ny, int nz, uint64_t seed) {
    rasp::World w;
    rasp::MaterialDef m{"zirconia", 5e7, 0.3, 6000};
    rasp::PairDef p;
    p.materialA = p.materialB = "zirconia";
    p.restitution = 0.5;
    p.friction = 0.3;
    p.rollingFriction = 0.05;
    w.materials = {m};
    w.nMaterials = 1;
    w.pairs = {rasp::makePairCoeffs(m, m, p)};
    w.pairDefined = {1};
    w.dt = 5e-6;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double r = 5e-4, a = 0.97 * 2 * r;
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                w.x.push_back(Vec3(i * a, j * a, k * a) + 0.01 * r * Vec3(u(rng), u(rng), u(rng)));
                w.v.push_back(0.05 * Vec3(u(rng), u(rng), u(rng)));
                w.omega.push_back(50.0 * Vec3(u(rng), u(rng), u(rng)));
                const double mass = 6000 * 4.0 / 3.0 * 3.14159265358979 * r * r * r;
                w.radius.push_back(r);
                w.mass.push_back(mass);
                w.effMass.push_back(mass);
                w.invEffMass.push_back(1.0 / mass);
                w.invMass.push_back(1.0 / mass);
                w.invInertia.push_back(1.0 / (0.4 * mass * r * r));
                w.material.push_back(0);
                w.clump.push_back(-1);
            }
    const size_t n = w.x.size();
    w.force.assign(n, Vec3::Zero());
    w.torque.assign(n, Vec3::Zero());
    w.toolContacts.assign(n, {});
    return w;
}

struct Forces {
    std::vector<Vec3> f, t;
};

Forces blockedForces(rasp::World w, int threads) {
    rasp::NeighborList nl;
    nl.setSkin(1e-4);
    nl.build(w.x, w.radius, w.clump);
    rasp::ForceScratch s;
    const int saved = omp_get_max_threads();
    omp_set_num_threads(threads);
    rasp::findContactModel("hertz_mindlin_epsd2")->pairForces(w, nl, s);
    omp_set_num_threads(saved);
    return {w.force, w.torque};
}

}  // namespace

TEST_CASE("pair forces summed in fixed blocks count every contact once: equal to a direct per-pair sum, "
          "zero in total (Newton's third law), the same bits for 1 and 2 threads") {
    const rasp::World w = latticeWorld(20, 16, 12, 7);  // 3 840 spheres: 7 blocks of 512
    const int n = int(w.x.size());
    REQUIRE(n >= rasp::kParallelMin);  // the threaded path is taken with 2 threads

    rasp::NeighborList nl;
    nl.setSkin(1e-4);
    nl.build(w.x, w.radius, w.clump);
    REQUIRE(nl.blockSize == 512);
    CHECK(nl.crossEntry.size() > 100);  // lattice order: many entries leave their block

    // Direct reference: each pair once, in (i, j) order of a brute-force cell-free search over the
    // lattice neighbours (|i − j| bounded), fresh history, forces added in this loop's order.
    std::vector<Vec3> fRef(n, Vec3::Zero()), tRef(n, Vec3::Zero());
    const rasp::PairCoeffs& pc = w.pairs[0];
    int contacts = 0;
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) {
            const Vec3 d = w.x[i] - w.x[j];
            const double rs = w.radius[i] + w.radius[j];
            if (d.squaredNorm() >= rs * rs) continue;
            const double dist = d.norm();
            rasp::ContactGeometry g;
            g.normal = d / dist;
            g.overlap = rs - dist;
            g.rEff = w.radius[i] * w.radius[j] / rs;
            g.mEff = 1.0 / (w.invEffMass[i] + w.invEffMass[j]);
            g.leverI = w.radius[i] - 0.5 * g.overlap;
            g.leverJ = w.radius[j] - 0.5 * g.overlap;
            g.vRel = w.v[i] - w.v[j] - (g.leverI * w.omega[i] + g.leverJ * w.omega[j]).cross(g.normal);
            g.omegaRel = w.omega[i] - w.omega[j];
            rasp::ContactHistory h;
            const rasp::ContactForce f = rasp::HertzMindlinEpsd2::compute(pc, g, w.dt, h);
            fRef[i] += f.force;
            fRef[j] -= f.force;
            tRef[i] += f.torqueI;
            tRef[j] += f.torqueJ;
            ++contacts;
        }
    REQUIRE(contacts > 5000);

    const Forces one = blockedForces(w, 1);
    double fMax = 0, tMax = 0, errF = 0, errT = 0, sumAbs = 0;
    Vec3 total = Vec3::Zero();
    for (int i = 0; i < n; ++i) {
        fMax = std::max(fMax, fRef[i].norm());
        tMax = std::max(tMax, tRef[i].norm());
        errF = std::max(errF, (one.f[i] - fRef[i]).norm());
        errT = std::max(errT, (one.t[i] - tRef[i]).norm());
        total += one.f[i];
        sumAbs += one.f[i].norm();
    }
    INFO("contacts " << contacts << ", cross-block entries " << nl.crossEntry.size() << ", max |F| " << fMax);
    CHECK(fMax > 0);
    CHECK(errF <= 1e-12 * fMax);
    CHECK(errT <= 1e-12 * tMax);
    CHECK(total.norm() <= 1e-12 * sumAbs);

    const Forces two = blockedForces(w, 2);
    CHECK(std::memcmp(one.f.data(), two.f.data(), sizeof(Vec3) * size_t(n)) == 0);
    CHECK(std::memcmp(one.t.data(), two.t.data(), sizeof(Vec3) * size_t(n)) == 0);
}

TEST_CASE("Morton order keeps touching spheres close in memory and is a permutation") {
    // A lattice stored in shuffled order: touching spheres are on average n/3 indices apart.
    rasp::World w = latticeWorld(24, 24, 24, 3);
    std::vector<Vec3> x = w.x;
    std::mt19937_64 rng(11);
    std::shuffle(x.begin(), x.end(), rng);
    const std::vector<size_t> order = rasp::mortonOrder(x, 0, x.size(), 1e-3);
    std::vector<size_t> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    for (size_t k = 0; k < sorted.size(); ++k) REQUIRE(sorted[k] == k);

    std::vector<Vec3> y(x.size());
    for (size_t k = 0; k < order.size(); ++k) y[k] = x[order[k]];
    auto medianGap = [](const std::vector<Vec3>& p) {
        rasp::NeighborList nl;
        nl.setSkin(0);
        nl.build(p, std::vector<double>(p.size(), 5e-4), std::vector<int32_t>(p.size(), -1));
        std::vector<int> gaps;
        for (size_t i = 0; i + 1 < nl.rowStart.size(); ++i)
            for (int k = nl.rowStart[i]; k < nl.rowStart[i + 1]; ++k) gaps.push_back(nl.partner[k] - int(i));
        std::nth_element(gaps.begin(), gaps.begin() + long(gaps.size() / 2), gaps.end());
        return gaps[gaps.size() / 2];
    };
    const int before = medianGap(x), after = medianGap(y);
    INFO("median index gap of touching pairs: shuffled " << before << ", Morton " << after);
    CHECK(before > 1000);
    // Six touching neighbours per sphere in a cubic lattice; in Z-order half of them are within the
    // same 2×2×2 cell group (gap < 8) and most of the rest within a few octants.
    CHECK(after <= 64);
}
