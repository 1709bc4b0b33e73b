#pragma once
// `sandbox diagnose` for kind incline: incipient-motion angles (trial,angle_deg[,sled_mass_kg]) or the
// slide s(t) of a body on the tilting plate (trial,t,s) against the baseline inclined-plane scene run
// in-process (incline_simulator.h), with the candidate causes friction_offset, kinetic_friction,
// cohesion, rolling_resistance (single-sphere bodies only) and the verdict rule of model_selection.h.
// Method, what each data layout can identify, and equations: docs/diagnose.md.
#include "sandbox/diagnose/drop_diagnosis.h"  // DiagnoseSettings
#include "sandbox/core/json.h"
#include "sandbox/diagnose/measurement.h"

namespace rasp {

/// The diagnosis (the content of diagnosis.json) plus a "plot_data" member for the plot script.
Json diagnoseIncline(const Measurement& m, const DiagnoseSettings& s);

}  // namespace rasp
