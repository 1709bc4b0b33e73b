#pragma once
// One design of `sandbox compare` as read back from its run folder, the report being written, and the
// formatting both report writers (compare_command.cpp, bed_spread.cpp) share.
#include <sstream>
#include <string>
#include <vector>

#include "sandbox/core/json.h"
#include "sandbox/stats/statistics.h"

namespace rasp::compare {

struct Design {
    std::string label, dir;
    bool results = false;  ///< given as a results folder (a run's or `sandbox track`'s): not run here
    std::vector<double> speed, elevation, azimuth, mass, inCup;
    bool fatesKnown = true;  ///< false for footage (fate "unknown"): no capture from it
    Json metrics;
};

/// The report being written: compare.json and compare.md side by side.
struct CompareReport {
    Json json;
    std::ostringstream md;
    int resamples = 0;
    double confidence = 0.95;
    uint64_t seed = 20261212;  ///< bootstrap seeds are seed + an offset per table and design
};

/// Reads d.dir's metrics.csv (speed, elevation, azimuth, mass, fate) and metrics.json into d; keeps the
/// finite angles only (footage cannot observe every angle).
void readDesign(Design& d);

/// metrics.json member `key` of `j`, or a null Json if absent (tracker results have no loads or capture).
const Json& member(const Json& j, const char* key);

std::string fmt(double v, int prec = 4);
std::string fmtCi(const Interval& ci);
bool excludesZero(const Interval& ci);
Json ciJson(const Interval& ci);
Statistic medianStat();

}  // namespace rasp::compare
