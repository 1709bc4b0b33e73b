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
};

/// `sandbox compare`: runs the designs and writes OUT/compare.md, compare.json and compare_*.png.
int compareCommand(const CompareOptions& opt);

}  // namespace rasp
