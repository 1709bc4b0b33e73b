#include "sandbox/spatial_order.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

namespace rasp {

namespace {
/// Spreads the low 21 bits of v to every third bit (bit b goes to bit 3b).
uint64_t spreadBits3(uint64_t v) {
    v &= 0x1fffffULL;
    v = (v | (v << 32)) & 0x1f00000000ffffULL;
    v = (v | (v << 16)) & 0x1f0000ff0000ffULL;
    v = (v | (v << 8)) & 0x100f00f00f00f00fULL;
    v = (v | (v << 4)) & 0x10c30c30c30c30c3ULL;
    v = (v | (v << 2)) & 0x1249249249249249ULL;
    return v;
}
}  // namespace

std::vector<size_t> mortonOrder(const std::vector<Vec3>& x, size_t begin, size_t end, double cell) {
    std::vector<size_t> order(end - begin);
    std::iota(order.begin(), order.end(), begin);
    if (end - begin < 2 || !(cell > 0)) return order;
    Vec3 lo = x[begin];
    for (size_t i = begin; i < end; ++i) lo = lo.cwiseMin(x[i]);
    std::vector<uint64_t> key(end - begin);
    for (size_t i = begin; i < end; ++i) {
        uint64_t c[3];
        for (int a = 0; a < 3; ++a) {
            // Clamped to 21 bits per axis: beyond 2 million cells the order is still valid, just coarser.
            const double q = std::floor((x[i][a] - lo[a]) / cell);
            c[a] = uint64_t(std::min(q, double((1 << 21) - 1)));
        }
        key[i - begin] = spreadBits3(c[0]) | (spreadBits3(c[1]) << 1) | (spreadBits3(c[2]) << 2);
    }
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return key[a - begin] < key[b - begin]; });
    return order;
}

}  // namespace rasp
