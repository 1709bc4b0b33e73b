#pragma once
// `sandbox diagnose MEASUREMENT.yaml -o OUT`: measured data vs the simulation (docs/diagnose.md).
#include <cstdint>
#include <string>

#include "sandbox/core/json_fwd.h"

namespace rasp {

struct DiagnoseOptions {
    std::string measurementPath;
    std::string outDir;          ///< empty: no files (tests)
    int resamples = 2000;        ///< bootstrap resamples of the held-out gain
    std::uint64_t seed = 1;      ///< bootstrap seed
    bool quiet = false;
    bool plots = true;           ///< PNG plots (tools/plot_diagnose.py)
};

/// Runs the diagnosis; returns diagnosis.json's content. With outDir set, writes OUT/diagnosis.json,
/// OUT/diagnosis_plot_data.json, OUT/diagnosis.md and the plots (atomically).
Json runDiagnosis(const DiagnoseOptions& opt);

/// The command: runDiagnosis plus a one-line verdict on stdout. Returns the exit code.
int diagnoseCommand(const DiagnoseOptions& opt);

}  // namespace rasp
