#pragma once
// Particle–particle neighbour list with a skin (Verlet list), built from a hashed cell grid.
//
// Why not Bullet's broadphase for particle pairs: measured on this machine (../shared/reference/stack.md)
// btDbvtBroadphase with a near callback costs ≈ 8.4 ms per step for 40 000 spheres, which alone exceeds
// the whole step budget of the performance target (4.4e6 particle-steps/s → 9 ms per step for everything).
// A skin list is rebuilt only when some particle moved more than skin/2, so a settled bed pays for the
// search once every many steps. Bullet keeps the job it is good at: the triangle BVH of the tool meshes.
//
// Determinism: row i lists partners j > i in ascending order, whatever the thread count or build time,
// so force sums over a row are in a canonical order. The history of contacts that persist across a
// rebuild is carried over by (i, j).
#include <vector>

#include "contact_models/contact_types.h"
#include "sandbox/parallel_loop.h"
#include "sandbox/types.h"

namespace rasp {

class NeighborList {
public:
    /// skin: extra search distance [m] beyond r_i + r_j.
    void setSkin(double skin) { skin_ = skin; }
    double skin() const { return skin_; }

    /// True if a particle moved more than skin/2 since the last build (or no build yet).
    bool needsRebuild(const std::vector<Vec3>& x) const;

    /// Rebuild from positions x; pairs with excluded(i,j) true (same clump) are left out.
    /// Carries contact history over from the previous list.
    void build(const std::vector<Vec3>& x, const std::vector<double>& radius,
               const std::vector<int32_t>& clump);

    // CSR rows over i: partners partner[rowStart[i] .. rowStart[i+1]).
    std::vector<int> rowStart;
    std::vector<int> partner;
    std::vector<ContactHistory> history;   ///< per entry
    std::vector<char> touching;            ///< per entry: in contact at the last force evaluation
    // Reverse index: for particle j, the entries k with partner[k] == j, ascending k.
    std::vector<int> revStart;
    std::vector<int> revEntry;

    std::vector<Vec3> xAtBuild;            ///< positions when last built (restart stores them)
    Partition partition;                   ///< the threads' shares of the particles (not stored)
    long long builds = 0;

    size_t entries() const { return partner.size(); }

private:
    double skin_ = 0;
};

}  // namespace rasp
