#pragma once
// Particle–particle neighbour list with a skin (Verlet list), built from a cell grid: dense over the
// particles' bounding box when that needs at most 16 cells per particle, hashed cells otherwise. The
// dense build copies the particles into cell order, so that the candidates of three adjacent cells are
// one run of memory, and tests them without a branch: several times faster per build than the hashed
// build alone (bench/neighbor_bench.cpp; the figures are in docs/performance.md, "Design decisions").
// It matters for scenes with fast particles: the cutter scene
// rebuilds about every second step.
//
// Why not Bullet's broadphase for particle pairs: fed the same positions of a real run, on one thread,
// with the same pair set every step, btDbvtBroadphase and bt32BitAxisSweep3 cost several times more
// per step than this list with its rebuild schedule, on the settled bed and with the cutters
// (bench/broadphase.sh; figures in docs/bullet.md). A skin list is rebuilt only when some particle
// moved more than skin/2, so a settled bed pays for the search once every many steps. Bullet keeps the
// job it is good at: the triangle BVH of the tool meshes.
//
// Determinism: row i lists partners j > i in ascending order, whatever the thread count or build time,
// so force sums over a row are in a canonical order. The history of contacts that persist across a
// rebuild is carried over by (i, j).
#include <cstdint>
#include <vector>

#include "contact_models/contact_types.h"
#include "sandbox/core/parallel_loop.h"
#include "sandbox/core/types.h"

namespace rasp {

class NeighborList {
public:
    /// skin: extra search distance [m] beyond r_i + r_j.
    void setSkin(double skin) { skin_ = skin; }
    double skin() const { return skin_; }

    /// True if a particle moved more than skin/2 since the last build (or no build yet).
    bool needsRebuild(const std::vector<Vec3>& x) const;

    /// Rebuild from positions x; pairs with excluded(i,j) true (same clump) are left out.
    /// Carries the history of touching entries over from the previous list; every other entry is marked
    /// not touching, and its history is left as it is (the pair loop zeroes it when the contact opens).
    void build(const std::vector<Vec3>& x, const std::vector<double>& radius,
               const std::vector<int32_t>& clump);

    // CSR rows over i: partners partner[rowStart[i] .. rowStart[i+1]).
    std::vector<int> rowStart;
    std::vector<int> partner;
    std::vector<ContactHistory> history;   ///< per entry; read only where touching
    std::vector<char> touching;            ///< per entry: in contact at the last force evaluation
    std::vector<int> entryRow;             ///< per entry: its row i (derived from rowStart, not stored)

    std::vector<Vec3> xAtBuild;            ///< positions when last built (restart stores them)
    Partition partition;                   ///< the threads' shares of the particles (not stored)
    Partition buildShares;                 ///< the threads' shares of a dense build (not stored)
    long long builds = 0;

    size_t entries() const { return partner.size(); }

    /// Fills entryRow from rowStart (after a build, or after a restart restored rowStart).
    void deriveEntryRows();

private:
    /// The candidate rows into scratch_ (rowLen, rowOffset, rowThread, buffers). rowsDense declines
    /// (false) when the particles' bounding box needs too many cells.
    bool rowsDense(const std::vector<Vec3>& x, const std::vector<double>& radius, const std::vector<int32_t>& clump,
                   double cell);
    void rowsHashed(const std::vector<Vec3>& x, const std::vector<double>& radius, const std::vector<int32_t>& clump,
                    double cell);

    double skin_ = 0;
    /// Buffers of build(), kept between builds: fresh multi-megabyte vectors every build cost page
    /// faults (perf; docs/performance.md, "Design decisions").
    struct CellItem {
        Vec3 x;
        double radius;
        int index;
        int32_t clump;
    };
    struct BuildScratch {
        std::vector<int64_t> cx, cy, cz;
        std::vector<uint32_t> bucketOf;
        std::vector<int> bucketStart, bucketItems, fill, rowLen, rowOffset, rowThread, rangeTotal;
        std::vector<std::vector<int>> counts;  ///< per thread, per cell: the dense build's counting sort
        std::vector<std::vector<int>> buffers;
        std::vector<CellItem> items;
        std::vector<int> start, partner;
        std::vector<ContactHistory> history;
        std::vector<char> touching;
        /// Sizes the per-row outputs of a candidate pass for n particles.
        void prepareRows(int n) {
            rowLen.resize(size_t(n));
            rowOffset.resize(size_t(n));
            rowThread.resize(size_t(n));
        }
    } scratch_;
};

}  // namespace rasp
