#pragma once
// The per-step force loops, templated on the contact model so that the kernel is inlined: no virtual
// or indirect call per contact. contact_models/registry.cpp instantiates them once per model.
//
// Order within a step is fixed (LAMMPS granular style): for each contact, normal → tangential → rolling
// inside the kernel; particle pairs first, then particle–tool contacts, then gathering per particle.
//
// Determinism: a particle's force is (its partner-side terms in ascending entry order) + (its own row
// terms in row order). One thread applies Newton's third law directly, which produces exactly that
// order; several threads write the partner side to per-entry slots and gather them. No atomics, no
// order that depends on threads: results are bit-identical for any thread count.
#include <omp.h>

#include <vector>

#include "contact_models/contact_types.h"
#include "sandbox/mesh_collider.h"
#include "sandbox/neighbor_list.h"
#include "sandbox/world.h"

namespace rasp {

/// Result slot of one neighbour-list entry.
/// What one neighbour-list entry does to its partner j (48 bytes). (Storing the slots in reverse-index
/// order, so the gather reads them contiguously, made the 20k-bed benchmark 7 % slower: the scattered
/// stores cost more than the scattered loads they replace.)
struct PairSlot {
    Vec3 force;    ///< on j [N]
    Vec3 torque;   ///< on j [N·m]
};

/// Scratch memory reused across steps.
struct ForceScratch {
    std::vector<PairSlot> slots;
    std::vector<Aabb> toolBoxes;     ///< world AABB of each mesh tool this step
    std::vector<Vec3> planeNormals;  ///< world normal of each plane tool this step
};

template <class Model>
void computePairForces(World& w, NeighborList& nl, ForceScratch& s) {
    const int n = int(w.size());
    const double dt = w.dt;
    // Raw pointers: the compiler cannot prove that the stores below (history, slots, flags) leave the
    // vectors' internals alone, and would reload every data pointer for every contact.
    const Vec3* __restrict x = w.x.data();
    const Vec3* __restrict v = w.v.data();
    const Vec3* __restrict om = w.omega.data();
    const double* __restrict rad = w.radius.data();
    const double* __restrict invM = w.invEffMass.data();
    const uint16_t* __restrict mat = w.material.data();
    const PairCoeffs* __restrict pairs = w.pairs.data();
    const int nMat = w.nMaterials;
    const int* __restrict rowStart = nl.rowStart.data();
    const int* __restrict partner = nl.partner.data();
    char* __restrict touching = nl.touching.data();
    ContactHistory* __restrict hist = nl.history.data();
    Vec3* __restrict force = w.force.data();
    Vec3* __restrict torque = w.torque.data();

    /// The contact of entry k (i, j); false if open.
    auto contact = [&](int i, int j, int k, ContactForce& f) __attribute__((always_inline)) {
        const Vec3 d = x[i] - x[j];
        const double ri = rad[i], rj = rad[j];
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
        g.mEff = 1.0 / (invM[i] + invM[j]);
        g.leverI = ri - 0.5 * g.overlap;  // c = r − δ/2 (physics.md §1)
        g.leverJ = rj - 0.5 * g.overlap;
        g.vRel = v[i] - v[j] - (g.leverI * om[i] + g.leverJ * om[j]).cross(g.normal);
        g.omegaRel = om[i] - om[j];
        f = Model::compute(pairs[size_t(mat[i]) * nMat + mat[j]], g, dt, hist[k]);
        return true;
    };

    // Both paths give the same bits: particle p's total is (Σ partner-side terms over its reverse
    // entries in ascending entry order, from zero) + (Σ its own row terms in row order, from zero).
    if (n < kParallelMin || omp_get_max_threads() == 1) {
        // One thread: Newton's third law applied directly. Rows are visited in ascending i and every
        // partner j > i, so p's reverse entries arrive in ascending entry order before its own row.
        for (int i = 0; i < n; ++i) {
            force[i].setZero();
            torque[i].setZero();
        }
        for (int i = 0; i < n; ++i) {
            Vec3 fi = Vec3::Zero(), ti = Vec3::Zero();
            ContactForce f;
            for (int k = rowStart[i]; k < rowStart[i + 1]; ++k) {
                const int j = partner[k];
                if (!contact(i, j, k, f)) continue;
                fi += f.force;
                ti += f.torqueI;
                force[j] += -f.force;
                torque[j] += f.torqueJ;
            }
            force[i] += fi;
            torque[i] += ti;
        }
        return;
    }

    // Threads: each row writes its own sums and, per entry, the partner side to a slot; a second pass
    // gathers the slots per particle.
    s.slots.resize(nl.entries());
    PairSlot* __restrict slots = s.slots.data();
#pragma omp parallel for schedule(dynamic, 512)
    for (int i = 0; i < n; ++i) {
        Vec3 fi = Vec3::Zero(), ti = Vec3::Zero();
        ContactForce f;
        for (int k = rowStart[i]; k < rowStart[i + 1]; ++k) {
            if (!contact(i, partner[k], k, f)) {
                slots[k] = {Vec3::Zero(), Vec3::Zero()};
                continue;
            }
            fi += f.force;
            ti += f.torqueI;
            slots[k] = {-f.force, f.torqueJ};
        }
        force[i] = fi;
        torque[i] = ti;
    }
    const int* __restrict revStart = nl.revStart.data();
    const int* __restrict revEntry = nl.revEntry.data();
#pragma omp parallel for schedule(static)
    for (int p = 0; p < n; ++p) {
        Vec3 f = Vec3::Zero(), t = Vec3::Zero();
        for (int r = revStart[p]; r < revStart[p + 1]; ++r) {
            const PairSlot& sl = slots[revEntry[r]];
            f += sl.force;
            t += sl.torque;
        }
        force[p] = f + force[p];
        torque[p] = t + torque[p];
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
    // Per-thread scratch, so that the per-particle body allocates nothing in the steady state.
    struct Scratch {
        std::vector<TriangleHit> hits;
        std::vector<ToolContact> fresh;
        std::vector<char> used;
    };
    auto particle = [&](int i, Scratch& sc) {
        std::vector<TriangleHit>& hits = sc.hits;
        std::vector<ToolContact>& fresh = sc.fresh;
        std::vector<char>& used = sc.used;
        {
            std::vector<ToolContact>& old = w.toolContacts[i];
            if (old.empty()) {
                // Fast reject before any work: most particles touch no tool.
                bool any = false;
                for (int t = 0; t < nt && !any; ++t) {
                    const Tool& tool = w.tools[t];
                    if (tool.collider) {
                        const Aabb& b = s.toolBoxes[t];
                        const Vec3 r = Vec3::Constant(w.radius[i]);
                        any = ((w.x[i] - r).array() <= b.hi.array()).all() &&
                              ((w.x[i] + r).array() >= b.lo.array()).all() &&
                              (!tool.hasEnvelope || tool.nearEnvelope(w.x[i], w.radius[i]));
                    } else {
                        const double dist = (w.x[i] - tool.pose.origin).dot(s.planeNormals[t]);
                        any = dist < w.radius[i] && dist > -w.radius[i];
                    }
                }
                if (!any) return;
            }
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
            old = fresh;
        }
    };
    // Below kParallelMin no OpenMP construct is entered at all: even a serialised region's work-sharing
    // barriers cost futex system calls (≈ 10 µs per step, measured on the one-particle drop simulator).
    if (n < kParallelMin) {
        Scratch sc;
        for (int i = 0; i < n; ++i) particle(i, sc);
    } else {
#pragma omp parallel
        {
            Scratch sc;
#pragma omp for schedule(dynamic, 256)
            for (int i = 0; i < n; ++i) particle(i, sc);
        }
    }
    // Reaction loads, summed in particle order.
    for (Tool& tool : w.tools) {
        tool.force.setZero();
        tool.torque.setZero();
    }
    for (int i = 0; i < n; ++i)
        for (const ToolContact& c : w.toolContacts[i]) {
            Tool& tool = w.tools[c.tool];
            tool.force -= c.force;
            tool.torque += (c.point - tool.momentPoint()).cross(-c.force) + c.couple;
        }
}

}  // namespace rasp
