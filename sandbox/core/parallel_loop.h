#pragma once
// Loops over particles that run on OpenMP threads only when there are enough particles to pay for it.
//
// Why not `#pragma omp parallel for if (n >= kParallelMin)`: a serialised region still enters libgomp,
// and its team barrier costs futex system calls, even with OMP_NUM_THREADS=1 (strace on the
// one-particle drop simulator of `sandbox diagnose`: docs/performance.md, "Design decisions").
// Below kParallelMin these helpers are plain loops. Both
// paths visit every i once with the same arithmetic, so results do not depend on which one ran.
//
// Ownership: every per-particle loop of a step (integration, pair forces, tool forces, gravity) gives
// thread t the same contiguous share [ownedBegin(n, t, T), ownedBegin(n, t + 1, T)), so a particle's
// state is written and read by one thread only (except at the share boundaries). Why: the two vCPUs of
// this machine type exchange a cache line several times slower than cores within one core complex do
// (a ping-pong of one line between two pinned threads: docs/performance.md, "Design decisions"),
// so a loop that hands a particle to another thread than the previous loop did (`schedule(dynamic)`, or
// splits at different indices) pays that for every cache line of it. Two threads of the 40k bed were
// barely faster than one with dynamic rows, while two independent one-thread processes each kept their speed.
#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "sandbox/core/types.h"

namespace rasp {

/// First index of thread t's share of n particles among T threads (ownedBegin(n, T, T) = n): equal
/// counts, used until a Partition is known.
inline int ownedBegin(int n, int t, int T) { return int(int64_t(n) * t / T); }

/// Contiguous shares of the particles, one per thread, balanced by measured time (rebalance). Which
/// share a particle falls in never changes a result, only the time: every loop gives the same bits for
/// any split (force_loop.h), so the split may follow the clock.
struct Partition {
    std::vector<int> cut;       ///< cut[0] = 0 ≤ cut[1] ≤ … ≤ cut[T] = n
    std::vector<double> busy;   ///< per thread: seconds in the force loops since the last rebalance
    int stepsMeasured = 0;
    std::vector<double> rate;   ///< rebalance's scratch (kept: no allocation in the step loop)
    std::vector<int> next;      ///< rebalance's scratch

    /// First index of thread t's share; equal counts if this partition is for another n or T.
    int begin(int n, int t, int T) const {
        return (int(cut.size()) == T + 1 && cut[size_t(T)] == n) ? cut[size_t(t)] : ownedBegin(n, t, T);
    }

    /// Adds thread t's busy time of this step (called by the force loops inside their regions).
    void addBusy(int t, double seconds) { busy[size_t(t)] += seconds; }

    /// Prepares for a step with T threads over n particles (equal counts if new).
    void prepare(int n, int T) {
        if (!(int(cut.size()) == T + 1 && cut[size_t(T)] == n)) {
            cut.resize(size_t(T) + 1);
            for (int t = 0; t <= T; ++t) cut[size_t(t)] = ownedBegin(n, t, T);
            busy.assign(size_t(T), 0.0);
            stepsMeasured = 0;
        }
    }

    /// After a step: every kRebalanceSteps steps, moves the cuts so that each thread's share is
    /// proportional to its measured rate (particles per busy second), half-way (damped). The machine's
    /// cores do not run at the same speed when other tenants load them, and the bed's bottom is denser:
    /// equal counts left one thread of the 40k bed waiting (docs/performance.md, "Design decisions").
    void rebalance() {
        const int T = int(cut.size()) - 1;
        if (T < 2 || ++stepsMeasured < kRebalanceSteps) return;
        stepsMeasured = 0;
        const int n = cut[size_t(T)];
        rate.resize(size_t(T));
        double total = 0;
        for (int t = 0; t < T; ++t) {
            const double count = cut[size_t(t) + 1] - cut[size_t(t)];
            if (busy[size_t(t)] <= 0 || count <= 0) { busy.assign(size_t(T), 0.0); return; }
            rate[size_t(t)] = count / busy[size_t(t)];
            total += rate[size_t(t)];
        }
        double acc = 0;
        next.assign(cut.begin(), cut.end());
        for (int t = 1; t < T; ++t) {
            acc += rate[size_t(t) - 1] / total;
            next[size_t(t)] = int(0.5 * cut[size_t(t)] + 0.5 * acc * n);
        }
        bool moved = false;
        for (int t = 1; t < T; ++t) {
            next[size_t(t)] = std::max(next[size_t(t) - 1], std::min(next[size_t(t)], n));
            // Moving a cut hands particles (and their cache lines) to another thread: only for > 1 %.
            if (std::abs(next[size_t(t)] - cut[size_t(t)]) > n / (100 * T)) moved = true;
        }
        if (moved) cut = next;
        busy.assign(size_t(T), 0.0);
    }

    static constexpr int kRebalanceSteps = 20;
};

/// body(i) for i in [0, n), each thread over its owned share (of `part` if given).
template <class Body>
inline void particleLoop(int n, Body&& body, const Partition* part = nullptr) {
    if (n < kParallelMin) {
        auto local = body;
        for (int i = 0; i < n; ++i) local(i);
        return;
    }
#pragma omp parallel
    {
        // A copy per thread: a closure reached through the region's shared pointer is reloaded after
        // every store (Eigen's packet stores may alias anything), a local one stays in registers.
        auto local = body;
        const int T = omp_get_num_threads(), t = omp_get_thread_num();
        const int hi = part ? part->begin(n, t + 1, T) : ownedBegin(n, t + 1, T);
        for (int i = part ? part->begin(n, t, T) : ownedBegin(n, t, T); i < hi; ++i) local(i);
    }
}

/// True if pred(i) holds for any i in [0, n); every i is evaluated (pred may have side effects).
template <class Pred>
inline bool particleLoopAny(int n, Pred&& pred, const Partition* part = nullptr) {
    int any = 0;
    if (n < kParallelMin) {
        auto local = pred;
        for (int i = 0; i < n; ++i) any |= local(i) ? 1 : 0;
        return any != 0;
    }
#pragma omp parallel reduction(| : any)
    {
        auto local = pred;  // see particleLoop
        const int T = omp_get_num_threads(), t = omp_get_thread_num();
        const int hi = part ? part->begin(n, t + 1, T) : ownedBegin(n, t + 1, T);
        for (int i = part ? part->begin(n, t, T) : ownedBegin(n, t, T); i < hi; ++i) any |= local(i) ? 1 : 0;
    }
    return any != 0;
}

}  // namespace rasp
