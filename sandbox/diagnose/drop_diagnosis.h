#pragma once
// `sandbox diagnose` kind drop_test (drop_diagnosis.cpp, registered in diagnosis_kinds.cpp): tracked
// drops (drop,t,x,z) against the baseline scene's single particle, with the candidate causes
// restitution_offset, velocity_dependent_restitution and air_drag, judged by the shared method of
// diagnosis_driver.h. Method and equations: docs/diagnose.md.
#include "sandbox/diagnose/measurement.h"

namespace rasp {

/// Tracker noise σ [m] estimated from the data alone: second differences of equally spaced samples,
/// z_{k+1} − 2 z_k + z_{k−1} = a h² + noise with variance 6σ², with a robust spread (1.4826 · median
/// absolute deviation from the median) so that the few triples that straddle a bounce do not count.
/// NaN if no series has three equally spaced samples.
double estimateNoiseFromSecondDifferences(const Measurement& m);

}  // namespace rasp
