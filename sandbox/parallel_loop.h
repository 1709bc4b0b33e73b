#pragma once
// Loops over particles that run on OpenMP threads only when there are enough particles to pay for it.
//
// Why not `#pragma omp parallel for if (n >= kParallelMin)`: a serialised region still enters libgomp,
// and its team barrier costs futex system calls — ≈ 8 µs per step for a one-particle scene (measured
// with strace on the drop simulator of `sandbox diagnose`: 12 000 futex calls per second with
// OMP_NUM_THREADS=1, five regions per step). Below kParallelMin these helpers are plain loops. Both
// paths visit every i once with the same arithmetic, so results do not depend on which one ran.
//
// Ownership: every per-particle loop of a step (integration, pair forces, tool forces, gravity) gives
// thread t the same contiguous share [ownedBegin(n, t, T), ownedBegin(n, t + 1, T)), so a particle's
// state is written and read by one thread only (except at the share boundaries). Why: the two vCPUs of
// this machine type exchange a cache line in ≈ 225 ns (a ping-pong of one line between two pinned
// threads: 450 ns per round trip, measured 2026-12-17; ≈ 50–80 ns is typical within one core complex),
// so a loop that hands a particle to another thread than the previous loop did (`schedule(dynamic)`, or
// splits at different indices) pays that for every cache line of it. Two threads of the 40k bed ran at
// 1.1× one thread with dynamic rows, while two independent one-thread processes each kept their speed.
#include <omp.h>

#include <cstdint>

#include "sandbox/types.h"

namespace rasp {

/// First index of thread t's share of n particles among T threads (ownedBegin(n, T, T) = n).
inline int ownedBegin(int n, int t, int T) { return int(int64_t(n) * t / T); }

/// body(i) for i in [0, n), each thread over its owned share.
template <class Body>
inline void particleLoop(int n, Body&& body) {
    if (n < kParallelMin) {
        for (int i = 0; i < n; ++i) body(i);
        return;
    }
#pragma omp parallel
    {
        const int T = omp_get_num_threads(), t = omp_get_thread_num();
        const int hi = ownedBegin(n, t + 1, T);
        for (int i = ownedBegin(n, t, T); i < hi; ++i) body(i);
    }
}

/// True if pred(i) holds for any i in [0, n); every i is evaluated (pred may have side effects).
template <class Pred>
inline bool particleLoopAny(int n, Pred&& pred) {
    int any = 0;
    if (n < kParallelMin) {
        for (int i = 0; i < n; ++i) any |= pred(i) ? 1 : 0;
        return any != 0;
    }
#pragma omp parallel reduction(| : any)
    {
        const int T = omp_get_num_threads(), t = omp_get_thread_num();
        const int hi = ownedBegin(n, t + 1, T);
        for (int i = ownedBegin(n, t, T); i < hi; ++i) any |= pred(i) ? 1 : 0;
    }
    return any != 0;
}

}  // namespace rasp
