#pragma once
#include <string>
#include <vector>

namespace rasp {

struct CompareOptions {
    std::vector<std::string> scenes;     ///< two or more scene files or results folders (a run's output, or
                                         ///< `sandbox track`'s: used as they are); the first is the baseline
    std::string outDir;
    std::vector<std::string> overrides;  ///< --set, applied to every scene
    int resamples = 2000;                ///< bootstrap resamples
    bool reuse = false;                  ///< keep designs whose OUT/NAME/metrics.json exists
    bool quiet = false;
    /// Bed realisations each design runs on (bed_spread.h): 1 = the scene's own bed; N > 1 runs design d
    /// on realisations 0..N−1 into OUT/NAME/bed_K and reports changes with intervals over the beds.
    int beds = 1;
    int jobs = 1;                        ///< runs at once (child processes), each with threads/jobs threads
    std::string sandboxExe;              ///< the program the child runs start (default: this process's own)
};

/// `sandbox compare`: runs the designs and writes OUT/compare.md, compare.json and compare_*.png.
int compareCommand(const CompareOptions& opt);

}  // namespace rasp
