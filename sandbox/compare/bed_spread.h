#pragma once
// `sandbox compare --beds N`: design changes with intervals that hold the bed-to-bed spread.
//
// A bootstrap over one run's cuttings says how well that run pins its own metrics, not how far another
// bed realisation (same statistics, other random fill) would move them; with the chaotic paths of a
// granular flow the second is often larger (docs/compare.md). Every design therefore runs on the same N
// beds (realisation k of the bed scene, bed_cache.h), and each change is the mean of the N paired
// differences (design − baseline on bed k) with a Student-t interval over them (N − 1 degrees of
// freedom): it holds the bed-to-bed spread and each run's own sampling noise.
#include <vector>

#include "sandbox/compare/compare_design.h"

namespace rasp::compare {

/// beds[d][k]: design d on bed realisation k (every design on the same realisations, in the same order;
/// azimuths already unwrapped about one centre). Appends the "Across N beds" section to rep.md and
/// rep.json["beds"].
void writeBedSpreadTables(const std::vector<std::vector<Design>>& beds, CompareReport& rep);

/// The ratio of the baseline's standard deviation between beds to one run's bootstrap standard error
/// above which compare.md says the spread between beds dominates.
constexpr double kBedSpreadDominates = 1.5;

}  // namespace rasp::compare
