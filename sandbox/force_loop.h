#pragma once
// The per-step force loops, templated on the contact model so that the kernel is inlined: no virtual
// or indirect call per contact. contact_models/registry.cpp instantiates them once per model.
//
// Order within a step is fixed (LAMMPS granular style): for each contact, normal → tangential → rolling
// inside the kernel; particle pairs first, then particle–tool contacts, then gathering per particle.
//
// Determinism: each particle sums its own row in order; the partner side of each entry goes to a
// per-entry slot and is gathered per particle in ascending entry order. No atomics, no order that
// depends on threads, so results are bit-identical for any thread count.
#include <vector>

#include "contact_models/contact_types.h"
#include "sandbox/mesh_collider.h"
#include "sandbox/neighbor_list.h"
#include "sandbox/world.h"

namespace rasp {

/// Result slot of one neighbour-list entry.
/// Result slot of one neighbour-list entry: what the contact does to the partner j (48 bytes).
struct PairSlot {
    Vec3 force;    ///< on i [N] (j receives −force)
    Vec3 torqueJ;  ///< on j [N·m]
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
    s.slots.resize(nl.entries());
    const double dt = w.dt;
    // Row pass: particle i owns its row, so its own side is summed here; the partner's side goes to the
    // entry's slot (zero for an open contact) and is gathered below.
#pragma omp parallel for schedule(dynamic, 512) if (n >= kParallelMin)
    for (int i = 0; i < n; ++i) {
        const Vec3 xi = w.x[i];
        const double ri = w.radius[i];
        Vec3 fi = Vec3::Zero(), ti = Vec3::Zero();
        for (int k = nl.rowStart[i]; k < nl.rowStart[i + 1]; ++k) {
            const int j = nl.partner[k];
            const Vec3 d = xi - w.x[j];
            const double rsum = ri + w.radius[j];
            const double dist2 = d.squaredNorm();
            if (dist2 >= rsum * rsum) {
                nl.touching[k] = 0;  // contact open: history is dropped
                s.slots[k] = {Vec3::Zero(), Vec3::Zero()};
                continue;
            }
            if (!nl.touching[k]) {
                nl.history[k] = ContactHistory{};
                nl.touching[k] = 1;
            }
            const double dist = std::sqrt(dist2);
            ContactGeometry g;
            g.normal = d / dist;
            g.overlap = rsum - dist;
            const double rj = w.radius[j];
            g.rEff = ri * rj / rsum;
            const double mi = w.effMass[i], mj = w.effMass[j];
            g.mEff = mi * mj / (mi + mj);
            g.leverI = ri - 0.5 * g.overlap;  // c = r − δ/2 (physics.md §1)
            g.leverJ = rj - 0.5 * g.overlap;
            g.vRel = w.v[i] - w.v[j] - (g.leverI * w.omega[i] + g.leverJ * w.omega[j]).cross(g.normal);
            g.omegaRel = w.omega[i] - w.omega[j];
            const ContactForce f =
                Model::compute(w.pair(w.material[i], w.material[j]), g, dt, nl.history[k]);
            fi += f.force;
            ti += f.torqueI;
            s.slots[k] = {f.force, f.torqueJ};
        }
        w.force[i] = fi;
        w.torque[i] = ti;
    }
    // Partner side, gathered in a fixed order (ascending entry) for every particle.
#pragma omp parallel for schedule(static) if (n >= kParallelMin)
    for (int p = 0; p < n; ++p) {
        Vec3 f = w.force[p], t = w.torque[p];
        for (int r = nl.revStart[p]; r < nl.revStart[p + 1]; ++r) {
            const PairSlot& sl = s.slots[nl.revEntry[r]];
            f -= sl.force;
            t += sl.torqueJ;
        }
        w.force[p] = f;
        w.torque[p] = t;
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
#pragma omp parallel if (n >= kParallelMin)
    {
        std::vector<TriangleHit> hits;
        std::vector<ToolContact> fresh;
        std::vector<char> used;
#pragma omp for schedule(dynamic, 256)
        for (int i = 0; i < n; ++i) {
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
                              ((w.x[i] + r).array() >= b.lo.array()).all();
                    } else {
                        const double dist = (w.x[i] - tool.pose.origin).dot(s.planeNormals[t]);
                        any = dist < w.radius[i] && dist > -w.radius[i];
                    }
                }
                if (!any) continue;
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
                    c.point = xi - g.leverI * g.normal;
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
