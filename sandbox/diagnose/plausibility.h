#pragma once
// Physical plausibility of fitted candidate values (diagnosis.json "ambiguous"): when the data cannot
// separate two causes, which of them is possible for the stated particles and materials. Each test
// states its bound and source; they are coarse on purpose (a factor-of-a-few bound, not a calibration),
// because they only rule out values no such surfaces can have.
#include "sandbox/diagnose/diagnosis_kind.h"

namespace rasp {

/// Cohesion: the Bond number Bo = F_c / W of one contact (pull at the rest overlap over the weight it
/// carries) against the largest adhesion between dry or humid lab surfaces of that radius R: the larger
/// of smooth-sphere van der Waals F = A R / (6 D_0²) (Hamaker constant A = 1e-19 J for oxides and metals,
/// D_0 = 0.165 nm; Israelachvili 2011, Intermolecular and Surface Forces, 3rd ed., §13.6–13.7) and a
/// water meniscus F = 4π γ R (γ = 0.072 N/m, zero contact angle; Israelachvili 2011, §17.7).
/// pullN: the fitted cohesive pull per contact [N]; weightN: the weight per contact [N]; radius [m].
Plausibility cohesionPlausibility(double pullN, double weightN, double radius);

/// Static (or kinetic) friction coefficient between dry engineering solids in air: 0.05–1.0 (Bowden &
/// Tabor 1950, The Friction and Lubrication of Solids, Table XXV ranges; clean metals in vacuum exceed 1).
Plausibility frictionPlausibility(double mu);

/// EPSD2 rolling-friction coefficient of millimetre spheres on a flat: 0–0.1 (Ai et al. 2011, Powder
/// Technol. 206, 269: values used for glass beads, sand and rock particles up to ≈ 0.1).
Plausibility rollingPlausibility(double muR);

/// Coefficient of restitution: (0, 1] (energy cannot be gained in a passive impact).
Plausibility restitutionPlausibility(double e);

/// Mindlin's tangential-to-normal stiffness ratio k_t/k_n = 2(1−ν)/(2−ν) lies in [2/3, 1] for
/// 0 ≤ ν ≤ 0.5 (Mindlin 1949, J. Appl. Mech. 16, 259); dissimilar materials and roughness widen that,
/// so plausible is [0.5, 1.2] (Thornton, Cummins & Cleary 2013, Powder Technol. 233, 30, use the
/// ratio as a material input in that range).
Plausibility stiffnessRatioPlausibility(double ratio);

/// Drag scale: the effective air density ρ_f·scale of a lab between sea level and 3000 m, hot or
/// cold: 0.7–1.4 kg/m³ (U.S. Standard Atmosphere 1976, ±15 K); `airDensity` is the assumed ρ_f.
Plausibility dragPlausibility(double scale, double airDensity);

/// The test above that fits `cause`, applied to its reported value of that name (friction_offset:
/// friction, kinetic_friction, rolling_resistance: rolling_friction, restitution_offset and
/// velocity_dependent_restitution: restitution, air_drag: drag_coefficient_scale with fluid_density,
/// tangential_stiffness: tangential_stiffness_ratio). A cause without a test here (cohesion needs the
/// kind's contact geometry) gets NoCriterion, saying so.
Plausibility standardPlausibility(const std::string& cause, const std::vector<ReportedValue>& values);

}  // namespace rasp
