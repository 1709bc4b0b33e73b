#pragma once
// Reading LIGGGHTS text outputs: `dump custom` snapshots (dump.html), `fix ave/time` files
// (fix_ave_time.html), the drop-test `fix print` file and the log's summary lines. Every reader checks
// what it reads and throws InputError naming the file and line: a run that was cut off leaves a
// truncated last file, which must not pass as a shorter run.
#include <string>
#include <vector>

#include "sandbox/core/types.h"

namespace rasp {

/// One `dump custom` snapshot with the columns id x y z vx vy vz omegax omegay omegaz radius (others
/// ignored), indexed by atom id − 1.
struct DumpFrame {
    long long step = 0;
    std::vector<Vec3> x, v, omega;
    std::vector<double> radius;
};

/// Reads a snapshot of exactly `atoms` atoms with ids 1..atoms.
DumpFrame readDumpFrame(const std::string& path, size_t atoms);

/// Rows of a `fix ave/time` file: the step, then the values; comment lines skipped. Each row must have
/// `values` numbers after the step.
struct AveTimeRow {
    long long step = 0;
    std::vector<double> values;
};
std::vector<AveTimeRow> readAveTime(const std::string& path, size_t values);

/// What the log says about the run: the "Loop time of T on P procs for N steps with A atoms" lines.
struct LiggghtsLog {
    double loopSeconds = 0;  ///< summed over the runs
    long long steps = 0;     ///< summed over the runs
    int procs = 0;
    int runs = 0;
};
/// Throws InputError naming the log when it is missing, holds an ERROR line, or has fewer complete
/// runs than `expectedRuns`.
LiggghtsLog readLiggghtsLog(const std::string& path, int expectedRuns);

}  // namespace rasp
