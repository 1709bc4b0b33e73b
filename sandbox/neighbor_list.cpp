#include "sandbox/neighbor_list.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <omp.h>

#include "sandbox/parallel_loop.h"

namespace rasp {

bool NeighborList::needsRebuild(const std::vector<Vec3>& x) const {
    if (xAtBuild.size() != x.size()) return true;
    const double lim2 = 0.25 * skin_ * skin_;
    const size_t n = x.size();
    return particleLoopAny(int(n), [&](int i) { return (x[i] - xAtBuild[i]).squaredNorm() > lim2; });
}

namespace {
inline uint64_t cellHash(int64_t ix, int64_t iy, int64_t iz) {
    // Large primes (Teschner et al. 2003, "Optimized spatial hashing for collision detection").
    return uint64_t(ix) * 73856093ULL ^ uint64_t(iy) * 19349663ULL ^ uint64_t(iz) * 83492791ULL;
}
}  // namespace

void NeighborList::build(const std::vector<Vec3>& x, const std::vector<double>& radius,
                         const std::vector<int32_t>& clump) {
    const int n = int(x.size());
    double rMax = 0;
    for (double r : radius) rMax = std::max(rMax, r);
    const double cell = 2.0 * rMax + skin_;
    const double inv = 1.0 / cell;

    // Bucket particles by hashed cell (counting sort); hash collisions only add candidates, and a
    // candidate is accepted only if its true cell is the one being visited, so no pair is seen twice.
    size_t nBuckets = 1;
    while (nBuckets < size_t(2 * n + 1)) nBuckets <<= 1;
    BuildScratch& sc = scratch_;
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
    std::vector<int>& rowLen = sc.rowLen;
    std::vector<int>& rowOffset = sc.rowOffset;
    std::vector<int>& rowThread = sc.rowThread;
    rowLen.resize(size_t(n));
    rowOffset.resize(size_t(n));
    rowThread.resize(size_t(n));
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

    std::vector<int>& newStart = sc.start;
    newStart.assign(size_t(n) + 1, 0);
    for (int i = 0; i < n; ++i) newStart[i + 1] = newStart[i] + rowLen[i];
    std::vector<int>& newPartner = sc.partner;
    std::vector<ContactHistory>& newHistory = sc.history;
    std::vector<char>& newTouching = sc.touching;
    newPartner.resize(size_t(newStart[n]));
    newHistory.assign(size_t(newStart[n]), ContactHistory{});
    newTouching.assign(size_t(newStart[n]), 0);
    const bool haveOld = rowStart.size() == size_t(n + 1);
    particleLoop(n, [&](int i) {
        const int* src = buffers[size_t(rowThread[i])].data() + rowOffset[i];
        std::copy(src, src + rowLen[i], newPartner.begin() + newStart[i]);
        if (!haveOld) return;
        // Carry history over: both rows are sorted, merge them.
        int ko = rowStart[i];
        const int koEnd = rowStart[i + 1];
        for (int k = newStart[i]; k < newStart[i + 1]; ++k) {
            while (ko < koEnd && partner[ko] < newPartner[k]) ++ko;
            if (ko < koEnd && partner[ko] == newPartner[k] && touching[ko]) {
                newHistory[k] = history[ko];
                newTouching[k] = 1;
            }
        }
    });
    rowStart.swap(newStart);
    partner.swap(newPartner);
    history.swap(newHistory);
    touching.swap(newTouching);

    deriveEntryRows();
    xAtBuild = x;
    ++builds;
}

void NeighborList::deriveEntryRows() {
    const int n = int(rowStart.size()) - 1;
    entryRow.resize(partner.size());
    for (int i = 0; i < n; ++i)
        for (int k = rowStart[size_t(i)]; k < rowStart[size_t(i) + 1]; ++k) entryRow[size_t(k)] = i;
}

}  // namespace rasp
