#pragma once
// `sandbox diagnose` for kind drop_test: tracked drops (drop,t,x,z) against the baseline scene's single
// particle, with the candidate causes none, restitution_offset, velocity_dependent_restitution,
// air_drag and the verdict rule of model_selection.h. Method and equations: docs/diagnose.md.
#include <cstdint>

#include "sandbox/core/json.h"
#include "sandbox/diagnose/measurement.h"

namespace rasp {

struct DiagnoseSettings {
    int resamples = 2000;        ///< bootstrap resamples of the held-out gain
    std::uint64_t seed = 1;      ///< bootstrap seed
    bool quiet = false;
};

/// The diagnosis (the content of diagnosis.json) plus a "plot_data" member for the plot script.
Json diagnoseDropTest(const Measurement& m, const DiagnoseSettings& s);

/// Tracker noise σ [m] estimated from the data alone: second differences of equally spaced samples,
/// z_{k+1} − 2 z_k + z_{k−1} = a h² + noise with variance 6σ², with a robust spread (1.4826 · median
/// absolute deviation from the median) so that the few triples that straddle a bounce do not count.
/// NaN if no series has three equally spaced samples.
double estimateNoiseFromSecondDifferences(const Measurement& m);

}  // namespace rasp
