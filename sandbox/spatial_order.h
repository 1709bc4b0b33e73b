#pragma once
// Spatial (Morton, Z-curve) order of particles, applied once when a fill or a file group is created.
//
// Why: the contact loop reads x, v, ω, r of both partners of every neighbour entry. In input order a
// settled bed is stored layer by layer (measured on bench/cache/bed40k.csv: the median index distance
// between touching spheres is 1 951, so partners are ~50–100 kB apart in each array); in Morton order of
// diameter-sized cells the median is 10, and the force loop's fixed blocks (force_loop.h) keep most
// partner writes inside their block. LIGGGHTS sorts atoms for the same reason (`atom_modify sort`).
// The order is a pure function of the positions (ties keep input order), so it is deterministic.
#include <cstddef>
#include <vector>

#include "sandbox/types.h"

namespace rasp {

/// Permutation of the points x[begin..end): result[k] is the index (in [begin, end)) of the point that
/// goes to position begin + k, in ascending 63-bit Morton key of the cell floor((x − min)/cell).
std::vector<size_t> mortonOrder(const std::vector<Vec3>& x, size_t begin, size_t end, double cell);

}  // namespace rasp
