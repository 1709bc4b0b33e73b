#include "sandbox/engine/neighbor_list.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <omp.h>

#include "sandbox/core/parallel_loop.h"

namespace rasp {

bool NeighborList::needsRebuild(const std::vector<Vec3>& x) const {
    if (xAtBuild.size() != x.size()) return true;
    const double lim2 = 0.25 * skin_ * skin_;
    const size_t n = x.size();
    return particleLoopAny(int(n), [&](int i) { return (x[i] - xAtBuild[i]).squaredNorm() > lim2; });
}

namespace {
/// Resizes v to m, reserving a quarter more when it must reallocate: a list that grows by a few entries
/// per build (a cutter compacting the bed) would otherwise reallocate, and fault in every page of a
/// fresh multi-megabyte buffer, at each new maximum.
template <class T>
void growTo(std::vector<T>& v, size_t m) {
    if (v.capacity() < m) v.reserve(m + m / 4);
    v.resize(m);
}

inline uint64_t cellHash(int64_t ix, int64_t iy, int64_t iz) {
    // Large primes (Teschner et al. 2003, "Optimized spatial hashing for collision detection").
    return uint64_t(ix) * 73856093ULL ^ uint64_t(iy) * 19349663ULL ^ uint64_t(iz) * 83492791ULL;
}
}  // namespace

void NeighborList::rowsHashed(const std::vector<Vec3>& x, const std::vector<double>& radius,
                              const std::vector<int32_t>& clump, double cell) {
    const int n = int(x.size());
    const double inv = 1.0 / cell;
    BuildScratch& sc = scratch_;
    // Bucket particles by hashed cell (counting sort); hash collisions only add candidates, and a
    // candidate is accepted only if its true cell is the one being visited, so no pair is seen twice.
    size_t nBuckets = 1;
    while (nBuckets < size_t(2 * n + 1)) nBuckets <<= 1;
    std::vector<int64_t>& cx = sc.cx;
    std::vector<int64_t>& cy = sc.cy;
    std::vector<int64_t>& cz = sc.cz;
    std::vector<uint32_t>& bucketOf = sc.bucketOf;
    std::vector<int>& bucketStart = sc.bucketStart;
    cx.resize(size_t(n));
    cy.resize(size_t(n));
    cz.resize(size_t(n));
    bucketOf.resize(size_t(n));
    bucketStart.assign(nBuckets + 1, 0);
    for (int i = 0; i < n; ++i) {
        cx[i] = int64_t(std::floor(x[i].x() * inv));
        cy[i] = int64_t(std::floor(x[i].y() * inv));
        cz[i] = int64_t(std::floor(x[i].z() * inv));
        bucketOf[i] = uint32_t(cellHash(cx[i], cy[i], cz[i]) & (nBuckets - 1));
        bucketStart[bucketOf[i] + 1]++;
    }
    for (size_t b = 0; b < nBuckets; ++b) bucketStart[b + 1] += bucketStart[b];
    std::vector<int>& bucketItems = sc.bucketItems;
    bucketItems.resize(size_t(n));
    {
        std::vector<int>& fill = sc.fill;
        fill.assign(bucketStart.begin(), bucketStart.end() - 1);
        for (int i = 0; i < n; ++i) bucketItems[fill[bucketOf[i]]++] = i;  // ascending i per bucket
    }

    // Candidate rows in parallel, each row sorted. Every thread appends its rows to its own flat
    // buffer (no allocation per row); the rows are then copied into place in i order, so the list is
    // the same for any thread count.
    sc.prepareRows(n);
    std::vector<int>& rowLen = sc.rowLen;
    std::vector<int>& rowOffset = sc.rowOffset;
    std::vector<int>& rowThread = sc.rowThread;
    std::vector<std::vector<int>>& buffers = sc.buffers;
    auto row = [&](int i, std::vector<int>& buf, int tid) {
        const size_t begin = buf.size();
        for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int64_t ax = cx[i] + dx, ay = cy[i] + dy, az = cz[i] + dz;
                    const uint32_t b = uint32_t(cellHash(ax, ay, az) & (nBuckets - 1));
                    for (int k = bucketStart[b]; k < bucketStart[b + 1]; ++k) {
                        const int j = bucketItems[k];
                        if (j <= i || cx[j] != ax || cy[j] != ay || cz[j] != az) continue;
                        if (clump[i] >= 0 && clump[i] == clump[j]) continue;
                        const double cut = radius[i] + radius[j] + skin_;
                        if ((x[i] - x[j]).squaredNorm() < cut * cut) buf.push_back(j);
                    }
                }
        std::sort(buf.begin() + long(begin), buf.end());
        rowLen[i] = int(buf.size() - begin);
        rowOffset[i] = int(begin);
        rowThread[i] = tid;
    };
    // Below kParallelMin no OpenMP construct is entered (a serialised region's barriers still cost
    // futex system calls, see force_loop.h).
    if (n < kParallelMin) {
        buffers.resize(1);
        buffers[0].clear();
        for (int i = 0; i < n; ++i) row(i, buffers[0], 0);
    } else {
#pragma omp parallel
        {
#pragma omp single
            buffers.resize(size_t(omp_get_num_threads()));
            const int tid = omp_get_thread_num();
            std::vector<int>& buf = buffers[size_t(tid)];
            buf.clear();
#pragma omp for schedule(dynamic, 256)
            for (int i = 0; i < n; ++i) row(i, buf, tid);
        }
    }

}

namespace {
/// The dense build's grid: cells of size 1/inv from lo over the particles' bounding box, cell
/// (ix, iy, iz) numbered ix + nx * (iy + ny * iz).
struct DenseGrid {
    Vec3 lo;
    double inv;
    int nx, ny, nz;
    size_t nCells;
};

/// The grid over the particles' bounding box with cells of size cell, or false when there are no
/// particles, one is not finite, or the box needs too many cells.
static inline bool denseGrid(const std::vector<Vec3>& x, double cell, DenseGrid& g) {
    const int n = int(x.size());
    if (n == 0) return false;
    Vec3 lo = x[0], hi = x[0];
    for (int i = 1; i < n; ++i) {
        lo = lo.cwiseMin(x[size_t(i)]);
        hi = hi.cwiseMax(x[size_t(i)]);
    }
    if (!lo.allFinite() || !hi.allFinite()) return false;
    const double inv = 1.0 / cell;
    const Vec3 span = (hi - lo) * inv;
    // At most 16 cells per particle (plus a floor for small scenes): the counting sort visits every cell.
    const double maxCells = 16.0 * double(n) + 4096.0;
    if (!((span.x() + 1) * (span.y() + 1) * (span.z() + 1) <= maxCells)) return false;
    const int nx = int(span.x()) + 1, ny = int(span.y()) + 1, nz = int(span.z()) + 1;
    g = {lo, inv, nx, ny, nz, size_t(nx) * size_t(ny) * size_t(nz)};
    return true;
}

// The two passes below are templates over the scratch type only because NeighborList::BuildScratch is
// private: deduction lets them take it without naming it. They were lambdas of rowsDense; the same code.

/// Thread t of T's part of the counting sort of the particles into cell order (see rowsDense).
template <class Scratch>
static inline void denseCellSort(Scratch& sc, const DenseGrid& g, const std::vector<Vec3>& x,
                                 const std::vector<double>& radius, const std::vector<int32_t>& clump, int t,
                                 int T) {
    const int n = int(x.size());
    const Vec3 lo = g.lo;
    const double inv = g.inv;
    const int nx = g.nx, ny = g.ny, nz = g.nz;
    const size_t nCells = g.nCells;
    std::vector<int>& cellOf = sc.bucketItems;  // reused: cell of each particle
    std::vector<int>& cellStart = sc.bucketStart;
    auto& items = sc.items;
    auto coord = [](double v, int m) { return std::min(m - 1, std::max(0, int(v))); };
    std::vector<int>& count = sc.counts[size_t(t)];  // this thread's count, then its next slot, per cell
    count.assign(nCells, 0);
    const int a = ownedBegin(n, t, T), b = ownedBegin(n, t + 1, T);
    for (int i = a; i < b; ++i) {
        const Vec3 c = (x[size_t(i)] - lo) * inv;
        const int ix = coord(c.x(), nx), iy = coord(c.y(), ny), iz = coord(c.z(), nz);
        cellOf[size_t(i)] = ix + nx * (iy + ny * iz);
        count[size_t(cellOf[size_t(i)])]++;
    }
#pragma omp barrier
    // Prefix sum over the cells in T ranges: first each range's total, then its running sums.
    const size_t c0 = size_t(ownedBegin(int(nCells), t, T)), c1 = size_t(ownedBegin(int(nCells), t + 1, T));
    int total = 0;
    for (int u = 0; u < T; ++u)
        for (size_t c = c0; c < c1; ++c) total += sc.counts[size_t(u)][c];
    sc.rangeTotal[size_t(t)] = total;
#pragma omp barrier
    int run = 0;
    for (int u = 0; u < t; ++u) run += sc.rangeTotal[size_t(u)];
    for (size_t c = c0; c < c1; ++c) {
        cellStart[c] = run;
        for (int u = 0; u < T; ++u) {
            const int k = sc.counts[size_t(u)][c];
            sc.counts[size_t(u)][c] = run;
            run += k;
        }
    }
#pragma omp barrier
    for (int i = a; i < b; ++i)
        items[size_t(count[size_t(cellOf[size_t(i)])]++)] = {x[size_t(i)], radius[size_t(i)], i, clump[size_t(i)]};
}

/// Ascending partners: insertion sort (rows hold a few entries).
static inline void sortRow(int* row, int m) {
    for (int a = 1; a < m; ++a) {
        const int v = row[a];
        int b = a - 1;
        while (b >= 0 && row[b] > v) {
            row[b + 1] = row[b];
            --b;
        }
        row[b + 1] = v;
    }
}

/// The candidate rows first .. last-1 from the particles in cell order, appended to buf (thread tid's).
/// buf's size is its allocated extent, len the part in use: growing it only when a cell row might
/// not fit (value-initialising the new tail), never shrinking it per row.
template <class Scratch>
static inline void denseRows(Scratch& sc, const DenseGrid& g, const std::vector<Vec3>& x,
                             const std::vector<double>& radius, const std::vector<int32_t>& clump, double skin,
                             int first, int last, std::vector<int>& buf, int tid) {
    const int nx = g.nx, ny = g.ny, nz = g.nz;
    const std::vector<int>& cellOf = sc.bucketItems;
    const auto* it = sc.items.data();
    const int* start = sc.bucketStart.data();
    std::vector<int>& rowLen = sc.rowLen;
    std::vector<int>& rowOffset = sc.rowOffset;
    std::vector<int>& rowThread = sc.rowThread;
    size_t len = 0;
    for (int i = first; i < last; ++i) {
        const Vec3 xi = x[size_t(i)];
        const double ri = radius[size_t(i)];
        const int32_t ci = clump[size_t(i)];
        const int c = cellOf[size_t(i)];
        const int ix = c % nx, iy = (c / nx) % ny, iz = c / (nx * ny);
        const int x0 = std::max(ix - 1, 0), x1 = std::min(ix + 1, nx - 1);
        const size_t begin = len;
        for (int z = std::max(iz - 1, 0); z <= std::min(iz + 1, nz - 1); ++z)
            for (int y = std::max(iy - 1, 0); y <= std::min(iy + 1, ny - 1); ++y) {
                const int base = nx * (y + ny * z);
                const int k0 = start[base + x0], k1 = start[base + x1 + 1];
                if (buf.size() < len + size_t(k1 - k0)) buf.resize(2 * (len + size_t(k1 - k0)) + 64);
                int* out = buf.data();
                for (int k = k0; k < k1; ++k) {
                    const auto& b = it[k];
                    const double cut = ri + b.radius + skin;
                    // The same test as the hashed path, without a branch: the candidate is written
                    // and kept only if it passes.
                    const bool keep = (b.index > i) & ((xi - b.x).squaredNorm() < cut * cut) &
                                      !(ci >= 0 && ci == b.clump);
                    out[len] = b.index;
                    len += keep ? 1 : 0;
                }
            }
        const int m = int(len - begin);
        sortRow(buf.data() + begin, m);
        rowLen[size_t(i)] = m;
        rowOffset[size_t(i)] = int(begin);
        rowThread[size_t(i)] = tid;
    }
    buf.resize(len);
}
}  // namespace

bool NeighborList::rowsDense(const std::vector<Vec3>& x, const std::vector<double>& radius,
                             const std::vector<int32_t>& clump, double cell) {
    const int n = int(x.size());
    DenseGrid g;
    if (!denseGrid(x, cell, g)) return false;
    const size_t nCells = g.nCells;
    BuildScratch& sc = scratch_;
    std::vector<int>& cellOf = sc.bucketItems;  // reused: cell of each particle
    std::vector<int>& cellStart = sc.bucketStart;
    std::vector<CellItem>& items = sc.items;
    cellOf.resize(size_t(n));
    cellStart.resize(nCells + 1);
    items.resize(size_t(n));
    // The particles in cell order (ascending i within a cell), with what the distance test reads, so
    // that the candidates of a row of three cells are one contiguous run of memory: a counting sort,
    // thread t over its equal share of the particles with its own counts (denseCellSort). The cells'
    // starts are the prefix sum over (cell, thread), so within a cell thread 0's particles come first,
    // then thread 1's, each ascending: the same order as one thread, for any thread count. The scatter
    // was the build's largest serial part (cutter scene; docs/performance.md, "Design decisions").
    cellStart[nCells] = n;
    // Below kParallelMin no OpenMP construct is entered (see below); the pass's barriers are then
    // orphaned ones outside any region, which return at once.
    const int sortThreads = n < kParallelMin ? 1 : std::max(1, omp_get_max_threads());
    if (sc.counts.size() < size_t(sortThreads)) sc.counts.resize(size_t(sortThreads));
    sc.rangeTotal.resize(size_t(sortThreads));
    if (sortThreads == 1) {
        denseCellSort(sc, g, x, radius, clump, 0, 1);
    } else {
#pragma omp parallel num_threads(sortThreads)
        denseCellSort(sc, g, x, radius, clump, omp_get_thread_num(), omp_get_num_threads());
    }
    sc.prepareRows(n);
    std::vector<std::vector<int>>& buffers = sc.buffers;
    const double skin = skin_;
    // Below kParallelMin no OpenMP construct is entered (a serialised region's barriers still cost
    // futex system calls, see force_loop.h). Threads take contiguous shares, balanced by their measured
    // time (buildShares): the two vCPUs of this machine type often do not run at the same speed (two
    // one-thread runs side by side: docs/performance.md, "Design decisions"), and with equal counts
    // the faster one waited for the slower at every build.
    if (n < kParallelMin) {
        buffers.resize(1);
        denseRows(sc, g, x, radius, clump, skin, 0, n, buffers[0], 0);
    } else {
        const int maxThreads = std::max(1, omp_get_max_threads());
        buildShares.prepare(n, maxThreads);
#pragma omp parallel num_threads(maxThreads)
        {
            const int T = omp_get_num_threads(), t = omp_get_thread_num();
#pragma omp single
            buffers.resize(size_t(T));
            const double t0 = omp_get_wtime();
            denseRows(sc, g, x, radius, clump, skin, buildShares.begin(n, t, T), buildShares.begin(n, t + 1, T),
                      buffers[size_t(t)], t);
            if (T == maxThreads) buildShares.addBusy(t, omp_get_wtime() - t0);
        }
        buildShares.rebalance();
    }
    return true;
}

void NeighborList::build(const std::vector<Vec3>& x, const std::vector<double>& radius,
                         const std::vector<int32_t>& clump) {
    const int n = int(x.size());
    double rMax = 0;
    for (double r : radius) rMax = std::max(rMax, r);
    const double cell = 2.0 * rMax + skin_;
    BuildScratch& sc = scratch_;
    // Candidate rows, each sorted, into per-thread buffers (rowLen, rowOffset, rowThread). A dense
    // grid over the particles' bounding box when it has few enough cells (beds, the Dual-Rasp box);
    // hashed cells otherwise (a particle thrown far away). Both list exactly the pairs closer than
    // r_i + r_j + skin, with the same test, so the list does not depend on which one ran.
    if (!rowsDense(x, radius, clump, cell)) rowsHashed(x, radius, clump, cell);
    std::vector<int>& rowLen = sc.rowLen;
    std::vector<int>& rowOffset = sc.rowOffset;
    std::vector<int>& rowThread = sc.rowThread;
    std::vector<std::vector<int>>& buffers = sc.buffers;

    std::vector<int>& newStart = sc.start;
    newStart.assign(size_t(n) + 1, 0);
    for (int i = 0; i < n; ++i) newStart[i + 1] = newStart[i] + rowLen[i];
    std::vector<int>& newPartner = sc.partner;
    std::vector<ContactHistory>& newHistory = sc.history;
    std::vector<char>& newTouching = sc.touching;
    // Partner, touching flag and row are written once per entry and the history only where it is
    // carried over, so no zero-fill first.
    const size_t m = size_t(newStart[n]);
    growTo(newPartner, m);
    growTo(newHistory, m);
    growTo(newTouching, m);
    growTo(entryRow, m);
    const bool haveOld = rowStart.size() == size_t(n + 1);
    xAtBuild.resize(size_t(n));
    // The same shares as the candidate rows: each thread copies the rows it found, from its own buffer.
    particleLoop(n, [&](int i) {
        xAtBuild[size_t(i)] = x[size_t(i)];
        const int* src = buffers[size_t(rowThread[i])].data() + rowOffset[i];
        std::copy(src, src + rowLen[i], newPartner.begin() + newStart[i]);
        // Carry history over: both rows are sorted, merge them.
        int ko = haveOld ? rowStart[i] : 0;
        const int koEnd = haveOld ? rowStart[i + 1] : 0;
        for (int k = newStart[i]; k < newStart[i + 1]; ++k) {
            entryRow[size_t(k)] = i;
            while (ko < koEnd && partner[ko] < newPartner[k]) ++ko;
            // A non-touching entry's history is never read: the pair loop zeroes it when the contact
            // opens (force_loop.h), so only touching entries are copied.
            const bool carry = ko < koEnd && partner[ko] == newPartner[k] && touching[ko];
            if (carry) newHistory[k] = history[ko];
            newTouching[k] = carry ? 1 : 0;
        }
    }, &buildShares);
    rowStart.swap(newStart);
    partner.swap(newPartner);
    history.swap(newHistory);
    touching.swap(newTouching);
    // The next build writes the scratch arrays (now the old list) up to its own size: grow them to this
    // list's size now, so that their first-touch page faults are paid here, in the first build (before a
    // run's step loop), not in a build of the loop. Measured on the cutter scene (300 steps, 145 builds):
    // ~10 000 faults in the loop's second build, serial; the build's serial set-up fell from 0.14 to
    // 0.08 s of a 2.6 s two-thread run.
    if (sc.partner.size() < partner.size()) growTo(sc.partner, partner.size());
    if (sc.history.size() < history.size()) growTo(sc.history, history.size());
    if (sc.touching.size() < touching.size()) growTo(sc.touching, touching.size());
    ++builds;
}

void NeighborList::deriveEntryRows() {
    const int n = int(rowStart.size()) - 1;
    entryRow.resize(partner.size());
    for (int i = 0; i < n; ++i)
        for (int k = rowStart[size_t(i)]; k < rowStart[size_t(i) + 1]; ++k) entryRow[size_t(k)] = i;
}

}  // namespace rasp
