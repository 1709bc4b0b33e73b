#pragma once
// The design points of a sweep and the analysis of its results: cases.csv, sensitivity.json and
// sensitivity.md (docs/sensitivity.md). No DEM and no processes here; sandbox/sweep/sweep_command.cpp runs the
// cases and hands their metric values over.
#include <string>
#include <utility>
#include <vector>

#include "sandbox/stats/sensitivity.h"
#include "sandbox/sweep/sweep_file.h"

namespace rasp {

struct SweepDesign {
    std::vector<std::vector<double>> values;  ///< parameter values of every design point (key units)
    std::vector<std::vector<int>> oatPoint;   ///< OAT: [parameter][level] → design point (0 = base)
    sensitivity::MorrisDesign morris;         ///< method morris: the unit-cube design
    sensitivity::SobolDesign sobol;           ///< method sobol: the unit-cube design
};

/// The design points of the sweep's method (deterministic: the Morris/Sobol designs are seeded).
SweepDesign makeSweepDesign(const SweepDef& def);

/// One case as the analysis sees it. Cases are in sweep order (point-major, then repeat).
struct SweepCaseOutcome {
    std::string name;
    int point = 0, repeat = 0;
    bool ok = false;             ///< finished and every metric read
    int exitCode = 0;
    std::string message;         ///< why it failed (last log line)
    std::vector<double> values;  ///< one per metric (ok cases; NaN for a null metric)
};

/// Writes OUT/cases.csv, sensitivity.json and sensitivity.md; returns the ranking, most sensitive first
/// (parameter name, score).
std::vector<std::pair<std::string, double>> writeSweepReport(const SweepDef& def, const SweepDesign& design,
                                                             const std::vector<SweepCaseOutcome>& cases,
                                                             const std::string& outDir);

}  // namespace rasp
