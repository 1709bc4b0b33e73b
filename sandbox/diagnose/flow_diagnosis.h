#pragma once
// `sandbox diagnose` kind flow_tracks (flow_diagnosis.cpp, registered in diagnosis_kinds.cpp): tracked
// flight segments (track,t,x,y,z or track,t,x,z) of particles after they left the cutters, against the
// baseline scene's particle flown through Simulation (sandbox/diagnose/flight_simulator.h), with the
// candidate cause air_drag, judged by the shared method of diagnosis_driver.h. Method and equations:
// docs/diagnose.md, section "Kind flow_tracks".
#include "sandbox/diagnose/measurement.h"

namespace rasp {

/// Tracker noise σ [m] from the data alone: third differences of equally spaced samples of every
/// measured coordinate, q_{k+3} − 3 q_{k+2} + 3 q_{k+1} − q_k = (jerk) h³ + noise with variance 20 σ²;
/// the smooth part (drag changes the acceleration slowly) is negligible at tracker frame rates, and the
/// spread is robust (1.4826 · MAD). NaN if no track has four equally spaced samples.
double estimateNoiseFromThirdDifferences(const Measurement& m);

}  // namespace rasp
