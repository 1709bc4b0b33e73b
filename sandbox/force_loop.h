#pragma once
// The per-step force loops, templated on the contact model so that the kernel is inlined: no virtual
// or indirect call per contact. contact_models/registry.cpp instantiates them once per model.
//
// Order within a step is fixed (LAMMPS granular style): for each contact, normal → tangential → rolling
// inside the kernel; particle pairs first, then particle–tool contacts.
//
// Determinism: a particle's force is its own row's terms (last entry first) followed by its
// partner-side terms in descending row order (computePairForces). Threads take contiguous row ranges and apply
// Newton's third law directly inside their range; only contacts that cross a range boundary are
// deferred, and added afterwards in the order one thread would have added them. No atomics, no order
// that depends on threads: results are bit-identical for any thread count.
#include <omp.h>

#include <algorithm>
#include <vector>

#include "contact_models/contact_types.h"
#include "sandbox/mesh_collider.h"
#include "sandbox/neighbor_list.h"
#include "sandbox/parallel_loop.h"
#include "sandbox/world.h"

namespace rasp {

/// What a contact whose partner lies in another thread's row range does to that partner.
struct CrossTerm {
    int partner;   ///< j
    Vec3 force;    ///< on j [N]
    Vec3 torque;   ///< on j [N·m]
};

/// Per-thread scratch of the tool loop, so that the per-particle body allocates nothing in the steady
/// state.
struct ToolScratch {
    std::vector<TriangleHit> hits;
    std::vector<ToolContact> fresh;
    std::vector<char> used;
};

/// Reaction load of one block of particles on one tool.
struct ToolLoad {
    Vec3 force = Vec3::Zero();   ///< [N]
    Vec3 torque = Vec3::Zero();  ///< about the tool's moment point [N·m]
};

/// Particles per block of the tool reaction-load sum (fixed, so the sum is thread-count independent).
constexpr int kToolLoadBlock = 1024;

/// What the pair loop reads of one particle, packed (96 bytes): one stream through memory per side of a
/// contact instead of six (x, v, ω, radius, 1/m*, material).
struct PairState {
    Vec3 x;              ///< position [m]
    double radius;       ///< [m]
    Vec3 v;              ///< velocity [m/s]
    double invEffMass;   ///< 1/m* contribution [1/kg]
    Vec3 omega;          ///< angular velocity [rad/s]
    int32_t material;
    int32_t unused;
};

/// Scratch memory reused across steps.
struct ForceScratch {
    std::vector<std::vector<CrossTerm>> crossing;  ///< per pair-loop thread, in visiting order
    std::vector<ToolScratch> toolScratch;          ///< per tool-loop thread
    std::vector<PairState> state;                  ///< the pair loop's packed copy of the particles
    std::vector<ToolLoad> blockLoads;              ///< [block][tool]
    Partition* partition = nullptr;                ///< the pair loop's shares, for the tool loop
    std::vector<Aabb> toolBoxes;     ///< world AABB of each mesh tool this step
    std::vector<Vec3> planeNormals;  ///< world normal of each plane tool this step
};

/// The arrays the pair loop reads and writes, as raw pointers.
struct PairArrays {
    const PairState* ps;
    const PairCoeffs* pairs;
    int nMat;
    double dt;
    const int* rowStart;
    const int* partner;
    char* touching;
    ContactHistory* hist;
    Vec3* force;
    Vec3* torque;
};

/// Rows [lo, hi) from the top down, each row's entries from its last (canonical order:
/// computePairForces). Partners j ≥ hi go to cross.
/// A function of its own with the pointers copied into locals: locals whose address is never taken
/// stay in registers, whereas pointers reached through a closure or a shared OpenMP struct are
/// reloaded after every store through `touching` (a char, which may alias anything) — measured: the
/// base pointers were reloaded for every contact.
template <class Model>
void pairRows(const PairArrays& arrays, int lo, int hi, std::vector<CrossTerm>& cross) {
    const PairState* __restrict ps = arrays.ps;
    const PairCoeffs* __restrict pairs = arrays.pairs;
    const int nMat = arrays.nMat;
    const double dt = arrays.dt;
    const int* __restrict rowStart = arrays.rowStart;
    const int* __restrict partner = arrays.partner;
    char* __restrict touching = arrays.touching;
    ContactHistory* __restrict hist = arrays.hist;
    Vec3* __restrict force = arrays.force;
    Vec3* __restrict torque = arrays.torque;

    /// The contact of entry k (i, j); false if open.
    auto contact = [=](int i, int j, int k, ContactForce& f) __attribute__((always_inline)) {
        const PairState& a = ps[i];
        const PairState& b = ps[j];
        const Vec3 d = a.x - b.x;
        const double ri = a.radius, rj = b.radius;
        const double rsum = ri + rj;
        const double dist2 = d.squaredNorm();
        if (dist2 >= rsum * rsum) {
            touching[k] = 0;  // contact open: history is dropped
            return false;
        }
        if (!touching[k]) {
            hist[k] = ContactHistory{};
            touching[k] = 1;
        }
        const double dist = std::sqrt(dist2);
        ContactGeometry g;
        g.normal = d * (1.0 / dist);
        g.overlap = rsum - dist;
        g.rEff = ri * rj / rsum;
        g.mEff = 1.0 / (a.invEffMass + b.invEffMass);
        g.leverI = ri - 0.5 * g.overlap;  // c = r − δ/2 (physics.md §1)
        g.leverJ = rj - 0.5 * g.overlap;
        g.vRel = a.v - b.v - (g.leverI * a.omega + g.leverJ * b.omega).cross(g.normal);
        g.omegaRel = a.omega - b.omega;
        f = Model::compute(pairs[size_t(a.material) * nMat + size_t(b.material)], g, dt, hist[k]);
        return true;
    };

    cross.clear();
    for (int i = hi - 1; i >= lo; --i) {
        Vec3 fi = Vec3::Zero(), ti = Vec3::Zero();
        ContactForce f;
        // Entries from the last down too: the whole pass then streams through the entry arrays (history:
        // 64 bytes per entry) in one direction. Ascending entries within descending rows was 15 %
        // slower on the 40k bed, one thread (the prefetcher loses a zigzag stream).
        for (int k = rowStart[i + 1] - 1; k >= rowStart[i]; --k) {
            const int j = partner[k];
            if (!contact(i, j, k, f)) continue;
            fi += f.force;
            ti += f.torqueI;
            if (j < hi) {
                force[j] += -f.force;
                torque[j] += f.torqueJ;
            } else {
                cross.push_back({j, -f.force, f.torqueJ});
            }
        }
        force[i] = fi;
        torque[i] = ti;
    }
}

template <class Model>
void computePairForces(World& w, NeighborList& nl, ForceScratch& s) {
    const int n = int(w.size());
    if (s.state.size() < size_t(n)) s.state.resize(size_t(n));
    PairState* __restrict state = s.state.data();
    const PairArrays arrays{state,              w.pairs.data(),     w.nMaterials,         w.dt,
                            nl.rowStart.data(), nl.partner.data(),  nl.touching.data(),   nl.history.data(),
                            w.force.data(),     w.torque.data()};
    auto pack = [&](int lo, int hi) {
        for (int i = lo; i < hi; ++i)
            state[i] = {w.x[i], w.radius[i], w.v[i], w.invEffMass[i], w.omega[i], int32_t(w.material[i]), 0};
    };
    // Canonical order, the same bits for any thread count: particle p's total is its own row's sum (in
    // descending entry order, from zero), then the partner-side terms of the rows i < p that list it, in DESCENDING
    // i. Rows are visited from the last to the first, so when row p is reached no other row has
    // touched p yet (only rows i < p list p) and its sum is stored, not added; every later row adds
    // its partner side directly (Newton's third law). Each thread takes its owned row range
    // (parallel_loop.h: the same particles it integrates), from its top row down. A thread writes only
    // forces of particles in its own range; a contact whose partner lies above the range (a "crossing"
    // entry, only near the range boundaries of a spatially ordered bed) goes to the thread's crossing
    // list, in visiting order. After one barrier each thread adds the lists of the threads below it,
    // nearest first: these rows lie below all of its own rows, so this continues p's descending-i order
    // exactly as one thread would.
    const int maxThreads = (n < kParallelMin) ? 1 : std::max(1, omp_get_max_threads());
    if (int(s.crossing.size()) < maxThreads) s.crossing.resize(size_t(maxThreads));
    s.partition = &nl.partition;
    nl.partition.prepare(n, maxThreads);
    if (maxThreads == 1) {
        pack(0, n);
        pairRows<Model>(arrays, 0, n, s.crossing[0]);
        return;
    }
    Vec3* __restrict force = w.force.data();
    Vec3* __restrict torque = w.torque.data();
#pragma omp parallel num_threads(maxThreads)
    {
        const int T = omp_get_num_threads(), t = omp_get_thread_num();
        const int lo = nl.partition.begin(n, t, T), hi = nl.partition.begin(n, t + 1, T);
        double t0 = omp_get_wtime();
        pack(lo, hi);
        double busy = omp_get_wtime() - t0;
#pragma omp barrier
        t0 = omp_get_wtime();
        pairRows<Model>(arrays, lo, hi, s.crossing[size_t(t)]);
        busy += omp_get_wtime() - t0;
        if (T == maxThreads) nl.partition.addBusy(t, busy);
#pragma omp barrier
        for (int u = t - 1; u >= 0; --u)
            for (const CrossTerm& c : s.crossing[size_t(u)])
                if (c.partner >= lo && c.partner < hi) {
                    force[c.partner] += c.force;
                    torque[c.partner] += c.torque;
                }
    }
}

/// Hand-over of tool-contact history: the same (tool, triangle, feature) keeps its history; otherwise an
/// old contact with the same tool and nearly the same normal (a sphere sliding from one triangle of a
/// flat or gently curved surface onto the next, or from a face onto the shared edge) passes its history
/// on, so the tangential force does not jump at triangle edges.
inline const ContactHistory* findToolHistory(const std::vector<ToolContact>& old, std::vector<char>& used,
                                             int tool, int tri, uint8_t feature, const Vec3& normal) {
    for (size_t a = 0; a < old.size(); ++a)
        if (!used[a] && old[a].tool == tool && old[a].triangle == tri && old[a].feature == feature) {
            used[a] = 1;
            return &old[a].history;
        }
    int best = -1;
    double bestDot = 0.9;  // ≈ 25°
    for (size_t a = 0; a < old.size(); ++a)
        if (!used[a] && old[a].tool == tool) {
            const double c = old[a].normal.dot(normal);
            if (c > bestDot) { bestDot = c; best = int(a); }
        }
    if (best < 0) return nullptr;
    used[best] = 1;
    return &old[best].history;
}

template <class Model>
void computeToolForces(World& w, ForceScratch& s) {
    const int n = int(w.size());
    const int nt = int(w.tools.size());
    if (nt == 0) return;
    s.toolBoxes.assign(nt, Aabb{});
    s.planeNormals.assign(nt, Vec3::Zero());
    for (int t = 0; t < nt; ++t) {
        const Tool& tool = w.tools[t];
        s.planeNormals[t] = tool.pose.rotation * tool.planeNormalLocal;
        if (!tool.collider) continue;
        const Aabb lb = tool.collider->localBounds();
        for (int c = 0; c < 8; ++c) {
            const Vec3 corner((c & 1) ? lb.hi.x() : lb.lo.x(), (c & 2) ? lb.hi.y() : lb.lo.y(),
                              (c & 4) ? lb.hi.z() : lb.lo.z());
            s.toolBoxes[t].extend(tool.pose.rotation * corner + tool.pose.origin);
        }
    }
    const double dt = w.dt;
    // Fast reject, before the per-particle body is entered: most particles touch no tool (on the 20k
    // bed 88 % of particle-steps), and entering the body costs more than this test.
    auto nearAnyTool = [&](int i) __attribute__((always_inline)) {
        const Vec3 xi = w.x[i];
        const double ri = w.radius[i];
        for (int t = 0; t < nt; ++t) {
            const Tool& tool = w.tools[t];
            if (tool.collider) {
                const Aabb& b = s.toolBoxes[t];
                const Vec3 r = Vec3::Constant(ri);
                if (((xi - r).array() <= b.hi.array()).all() && ((xi + r).array() >= b.lo.array()).all() &&
                    (!tool.hasEnvelope || tool.nearEnvelope(xi, ri)))
                    return true;
            } else {
                const double dist = (xi - tool.pose.origin).dot(s.planeNormals[t]);
                if (dist < ri && dist > -ri) return true;
            }
        }
        return false;
    };
    auto particle = [&](int i, ToolScratch& sc) {
        std::vector<TriangleHit>& hits = sc.hits;
        std::vector<ToolContact>& fresh = sc.fresh;
        std::vector<char>& used = sc.used;
        {
            std::vector<ToolContact>& old = w.toolContacts[i];
            fresh.clear();
            used.assign(old.size(), 0);
            const Vec3 xi = w.x[i];
            const double ri = w.radius[i];
            for (int t = 0; t < nt; ++t) {
                const Tool& tool = w.tools[t];
                hits.clear();
                if (tool.collider) {
                    const Aabb& b = s.toolBoxes[t];
                    const Vec3 r = Vec3::Constant(ri);
                    if (!(((xi - r).array() <= b.hi.array()).all() && ((xi + r).array() >= b.lo.array()).all()))
                        continue;
                    if (tool.hasEnvelope && !tool.nearEnvelope(xi, ri)) continue;
                    const Vec3 cl = tool.pose.rotation.transpose() * (xi - tool.pose.origin);
                    tool.collider->query(cl, ri, hits);
                    for (TriangleHit& h : hits) {
                        h.point = tool.pose.rotation * h.point + tool.pose.origin;
                        h.normal = tool.pose.rotation * h.normal;
                    }
                } else {
                    const Vec3& nw = s.planeNormals[t];
                    const double dist = (xi - tool.pose.origin).dot(nw);
                    if (dist < ri && dist > -ri) {
                        TriangleHit h;
                        h.point = xi - dist * nw;
                        h.normal = nw;
                        h.overlap = ri - dist;
                        h.triangle = -1;
                        h.feature = TriFeature::Face;
                        hits.push_back(h);
                    }
                }
                for (const TriangleHit& h : hits) {
                    ToolContact c;
                    c.tool = t;
                    c.triangle = h.triangle;
                    c.feature = uint8_t(h.feature);
                    c.active = true;
                    c.normal = h.normal;
                    if (const ContactHistory* prev =
                            findToolHistory(old, used, t, c.triangle, c.feature, h.normal))
                        c.history = *prev;
                    ContactGeometry g;
                    g.normal = h.normal;
                    g.overlap = h.overlap;
                    g.rEff = ri;
                    g.mEff = w.effMass[i];
                    g.leverI = ri - 0.5 * h.overlap;
                    g.leverJ = 0;
                    // The tool's side of the contact is its surface point (a rigid tool does not deform);
                    // the sphere's material point is at its lever arm r − δ/2 (physics.md §1).
                    c.point = h.point;
                    g.vRel = w.v[i] - g.leverI * w.omega[i].cross(g.normal) - tool.pose.surfaceVelocity(c.point);
                    g.omegaRel = w.omega[i] - tool.pose.omega;
                    const ContactForce f = Model::compute(w.pair(w.material[i], tool.material), g, dt, c.history);
                    c.force = f.force;
                    c.couple = f.coupleJ;
                    w.force[i] += f.force;
                    w.torque[i] += f.torqueI;
                    fresh.push_back(c);
                }
            }
            old.swap(fresh);  // the scratch takes the old buffer: no copy, no allocation once warm
        }
    };
    // Reaction loads: each block of kToolLoadBlock particles is summed in particle order from zero, then
    // the blocks in order, so the loads do not depend on the thread count.
    const int nBlocks = (n + kToolLoadBlock - 1) / kToolLoadBlock;
    s.blockLoads.assign(size_t(nBlocks) * size_t(nt), ToolLoad{});
    auto blockLoad = [&](int b) {
        ToolLoad* out = s.blockLoads.data() + size_t(b) * size_t(nt);
        const int end = std::min(n, (b + 1) * kToolLoadBlock);
        for (int i = b * kToolLoadBlock; i < end; ++i)
            for (const ToolContact& c : w.toolContacts[i]) {
                ToolLoad& l = out[c.tool];
                l.force -= c.force;
                l.torque += (c.point - w.tools[c.tool].momentPoint()).cross(-c.force) + c.couple;
            }
    };
    // Below kParallelMin no OpenMP construct is entered at all: even a serialised region's work-sharing
    // barriers cost futex system calls (≈ 10 µs per step, measured on the one-particle drop simulator).
    const int maxThreads = (n < kParallelMin) ? 1 : std::max(1, omp_get_max_threads());
    if (int(s.toolScratch.size()) < maxThreads) s.toolScratch.resize(size_t(maxThreads));
    if (maxThreads == 1) {
        for (int i = 0; i < n; ++i)
            if (!w.toolContacts[i].empty() || nearAnyTool(i)) particle(i, s.toolScratch[0]);
        for (int b = 0; b < nBlocks; ++b) blockLoad(b);
    } else {
#pragma omp parallel num_threads(maxThreads)
        {
            // The owned share of each thread (parallel_loop.h); so are the blocks, nearly.
            const int T = omp_get_num_threads(), t = omp_get_thread_num();
            ToolScratch& sc = s.toolScratch[size_t(t)];
            Partition none;
            Partition& part = s.partition ? *s.partition : none;
            const int hi = part.begin(n, t + 1, T);
            const double t0 = omp_get_wtime();
            for (int i = part.begin(n, t, T); i < hi; ++i)
                if (!w.toolContacts[i].empty() || nearAnyTool(i)) particle(i, sc);
            if (int(part.busy.size()) == T) part.addBusy(t, omp_get_wtime() - t0);
#pragma omp barrier
            const int bHi = ownedBegin(nBlocks, t + 1, T);
            for (int b = ownedBegin(nBlocks, t, T); b < bHi; ++b) blockLoad(b);
        }
    }
    for (int t = 0; t < nt; ++t) {
        Tool& tool = w.tools[t];
        tool.force.setZero();
        tool.torque.setZero();
        for (int b = 0; b < nBlocks; ++b) {
            tool.force += s.blockLoads[size_t(b) * size_t(nt) + size_t(t)].force;
            tool.torque += s.blockLoads[size_t(b) * size_t(nt) + size_t(t)].torque;
        }
    }
}

}  // namespace rasp
