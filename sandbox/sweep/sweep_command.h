#pragma once
#include <string>
#include <vector>

namespace rasp {

struct SweepOptions {
    std::string sweepPath;
    std::string outDir;
    std::vector<std::string> overrides;  ///< --set, applied to every case after the sweep file's `set:`
    int jobs = 1;                        ///< cases run at once on this machine (per MPI rank)
    /// Run at most this many cases that are not finished yet, then stop without the analysis (exit 3):
    /// batch chunks on a queue with a wall-time limit, and the resume test. 0 = all.
    int maxCases = 0;
    std::string sandboxExe;              ///< the `sandbox` binary the cases run; "" = /proc/self/exe
    bool listOnly = false;               ///< print the cases (name and overrides) and run nothing
    bool plots = true;
    bool quiet = false;
};

/// `sandbox sweep SWEEP.yaml -o OUT`: runs every case of the sweep into OUT/cases/NNNN (skipping the
/// finished ones), then writes OUT/cases.csv, OUT/sensitivity.json, OUT/sensitivity.md and plots.
/// Under mpirun the cases are shared among the ranks and rank 0 writes the analysis.
/// Returns 0, 3 (stopped by maxCases: run again to continue), 130 (interrupted) or 1.
int sweepCommand(const SweepOptions& opt);

}  // namespace rasp
