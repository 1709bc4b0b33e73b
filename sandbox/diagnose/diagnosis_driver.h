#pragma once
// The diagnosis method shared by every kind (docs/diagnose.md, "Method", steps 4–7): split the series,
// fit the baseline and each candidate on the training series, σ from the curvature of χ², the verdict
// of model_selection.h, the held-out gain, and the report. What differs between kinds (data, noise,
// simulator, candidates, residuals, plots) comes through diagnosis_kind.h.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sandbox/core/json.h"
#include "sandbox/diagnose/diagnosis_kind.h"
#include "sandbox/diagnose/measurement.h"

namespace rasp {

struct DiagnoseSettings {
    int resamples = 2000;        ///< bootstrap resamples of the held-out gain
    std::uint64_t seed = 1;      ///< bootstrap seed
    bool quiet = false;
};

/// The diagnosis of `m` by `kind` (the content of diagnosis.json plus a "plot_data" member for the
/// plot script). Throws InputError for data it cannot judge.
Json diagnose(const DiagnosisKind& kind, const Measurement& m, const DiagnoseSettings& s);

/// The split of drop_test and flow_tracks: series ranked by `key` (stable), even ranks train, odd ranks
/// are held out, so that both halves span the same range of the key.
Split splitByRank(const std::vector<double>& key, const std::string& rule);

/// fn(i, slot) for i in [0, n) on `threads` std::threads, item i on slot i % threads (fixed, so results
/// are the same for any scheduling). std::thread rather than OpenMP: the step loop opens OpenMP regions
/// (serial for one particle), and nested inside an OpenMP team each one costs futex system calls that
/// made a drop 20× slower.
void parallelFor(int n, int threads, const std::function<void(int, int)>& fn);

/// A JSON array of numbers.
Json numberArray(const std::vector<double>& v);

}  // namespace rasp
