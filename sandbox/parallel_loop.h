#pragma once
// Loops over particles that run on OpenMP threads only when there are enough particles to pay for it.
//
// Why not `#pragma omp parallel for if (n >= kParallelMin)`: a serialised region still enters libgomp,
// and its team barrier costs futex system calls — ≈ 8 µs per step for a one-particle scene (measured
// with strace on the drop simulator of `sandbox diagnose`: 12 000 futex calls per second with
// OMP_NUM_THREADS=1, five regions per step). Below kParallelMin these helpers are plain loops. Both
// paths visit every i once with the same arithmetic, so results do not depend on which one ran.
#include "sandbox/types.h"

namespace rasp {

/// body(i) for i in [0, n), static schedule.
template <class Body>
inline void particleLoop(int n, Body&& body) {
    if (n < kParallelMin) {
        for (int i = 0; i < n; ++i) body(i);
        return;
    }
#pragma omp parallel for schedule(static)
    for (int i = 0; i < n; ++i) body(i);
}

/// True if pred(i) holds for any i in [0, n); every i is evaluated (pred may have side effects).
template <class Pred>
inline bool particleLoopAny(int n, Pred&& pred) {
    int any = 0;
    if (n < kParallelMin) {
        for (int i = 0; i < n; ++i) any |= pred(i) ? 1 : 0;
        return any != 0;
    }
#pragma omp parallel for schedule(static) reduction(| : any)
    for (int i = 0; i < n; ++i) any |= pred(i) ? 1 : 0;
    return any != 0;
}

}  // namespace rasp
