#pragma once
// Parametric rasp cutter: a toothed ring generated from a few numbers, for the Dual-Rasp sampler whose
// study CAD is not public. docs/cutter-geometry.md has the figure of the tooth profile and the defaults.
//
// Local frame: the cutter axis is +z, the cutter is centred at the origin and spans z ∈ [−W/2, W/2].
// Rotation sense: the teeth cut when the cutter turns POSITIVELY (right-handed) about +z, i.e.
// counter-clockwise seen from +z. A point at polar angle θ then moves along t̂ = ẑ × r̂ =
// (−sin θ, cos θ, 0); the rake (cutting) face of every tooth faces t̂.
//
// Shape, in a cross-section ⟂ z:
// - body: a ring from the bore radius R_bore = hub_diameter/2 to the root radius
//   R_root = outer_diameter/2 − tooth_height, over the full width;
// - `rows` tooth rows: equally spaced axial bands of tooth_width, separated (and bounded at both ends) by
//   equal plain bands; row k (k = 0 at z = −W/2) is turned by k·stagger about +z; its teeth are
//   360°/teeth_per_row apart, the tip of tooth j of row k at θ = k·stagger + j·360°/teeth_per_row;
// - one tooth (tooth frame: tip T on the tip circle at angle 0):
//   rake (front) face: straight, from T inwards at rake_angle from the radial line; positive rake leans
//     the tip forward in the rotation sense, so the face's root point F lies behind T;
//   tip: a sharp edge (no land) on the tip circle R_tip = outer_diameter/2;
//   clearance (back) face: leaves T at clearance_angle from the tangent of the tip circle and keeps that
//     angle against the local circle at every radius (constant relief, a logarithmic spiral
//     r(ψ) = R_tip·exp(ψ·tan(clearance)) for ψ ≤ 0, as on relieved milling cutters) down to the root
//     circle at B, ψ_B = −ln(R_tip/R_root)/tan(clearance).
//   A straight back face at the default 20° would never reach the root circle (its nearest approach to
//   the axis is R_tip·cos 20° = 20.7 mm > R_root = 19 mm), hence the spiral.
//
// Mesh: one watertight, consistently outward-oriented closed 2-manifold (TriMesh::isWatertight()).
// Every ring of the root surface (one per band boundary) uses the same angular samples: the `segments`
// regular ones plus the base angles B and F of every tooth of every row (a regular sample closer than
// 0.1·360°/segments to a tooth base angle is dropped, to avoid sliver facets), so tooth prisms, plain
// bands and end caps meet without T-junctions. Adjacent root samples are at most 1.2·360°/segments apart
// (at most two dropped samples lie between kept ones, each within 0.1 step of one end). The bore is
// a regular `segments`-gon. The spiral is sampled in steps of at most min(360°/segments, clearance).
// All vertices lie exactly on their analytic curves (root/bore circles, tip circle, spiral, rake line).
#include <string>

// The other generated parts (cup, guide), generatePart (dispatch on `type:`) and makePartCommand (the
// `make-cutter` command) are declared in part_generator.h, which builds on this header.
#include "sandbox/geometry/tri_mesh.h"
#include "sandbox/core/yaml_reader.h"

namespace rasp {

/// Parameters of a rasp cutter. Field names are the YAML keys; lengths in mm, angles in degrees.
struct CutterSpec {
    double outer_diameter_mm = 44.0;   ///< tooth tip circle diameter [mm] (> 0)
    double width_mm = 12.0;            ///< axial width W [mm] (> 0)
    double hub_diameter_mm = 8.0;      ///< diameter of the central shaft bore, a hole through the cutter [mm]; 0 = solid (≥ 0)
    double tooth_height_mm = 3.0;      ///< tip radius − root radius [mm] (> 0, less than the ring wall R_root − R_bore)
    int rows = 3;                      ///< tooth rows along the axis (≥ 1); rows·tooth_width < width
    int teeth_per_row = 12;            ///< teeth in one row (≥ 1); they must not overlap
    double tooth_width_mm = 3.0;       ///< axial width of one tooth (one row band) [mm] (> 0)
    double rake_angle_deg = 10.0;      ///< front face from the radial line [deg] in (−45, 45); + leans the tip forward (rotation sense)
    double clearance_angle_deg = 20.0; ///< back face from the tangent of the tip circle at the tip [deg] in (0, 60)
    double stagger_deg = 15.0;         ///< rotation of each row about +z relative to the previous one (helix) [deg] in [−360, 360]
    int segments = 96;                 ///< facets of the bore / regular samples of the root circle (≥ 8)
};

/// Reads a cutter spec map: every key of CutterSpec is optional (the defaults above), plus an optional
/// `type: cutter`. Unknown keys, values out of range and inconsistent combinations (see
/// validateCutterSpec) are InputError located at the file, line and key.
CutterSpec parseCutterSpec(const YamlNode& node);

/// Reads a YAML file whose top-level map IS the spec (no wrapper key), e.g. assets/cutter_default.yaml.
CutterSpec loadCutterSpec(const std::string& yamlPath);

/// Throws InputError "cutter spec (KEY): expected …, found …" for the first violated rule: each value in
/// the range given above; tooth_height < outer_diameter/2; hub_diameter < the root diameter;
/// tooth_height < the ring wall R_root − R_bore;
/// rows·tooth_width < width; the rake face reaches the root circle (R_tip·|sin rake| < R_root); the tooth
/// wedge angle 90° − rake − clearance ≥ 10°; teeth_per_row · (angular footprint of one tooth) < 360°.
void validateCutterSpec(const CutterSpec& spec);

/// The cutter mesh in the local frame described at the top of this file, in metres.
/// Throws InputError (validateCutterSpec) for an invalid spec.
TriMesh generateCutter(const CutterSpec& spec);

/// Tip circle radius outer_diameter/2 [m].
double cutterTipRadius(const CutterSpec& spec);

/// Exact area of one tooth cross-section above the root CIRCLE [m²] (closed form for the spiral back
/// face, the straight rake face and the root arc; docs/cutter-geometry.md). Does not look at a mesh.
double cutterToothProfileArea(const CutterSpec& spec);

/// Exact volume of the ideal (non-faceted) cutter [m³]: π(R_root² − R_bore²)·W
/// + rows·teeth_per_row·cutterToothProfileArea·tooth_width.
/// The mesh is inscribed in the curved surfaces, so its volume differs by the facet error: with facet
/// angles Δ ≤ 1.2·2π/segments a polygon inscribed in a circle misses ≤ Δ²/6 of its area (1.1e-3 at 96
/// segments), the sampled back spiral ≤ Δ²(1 + tan² clearance)/6 of its sector. Summed over root circle,
/// bore and spirals this bounds |mesh − formula| by 1.8e-3 of the volume for the default spec; the
/// measured difference is −6.0e-4 (−8.5 mm³ of 14 193 mm³) and falls as 1/segments² (−1.2e-5 at 768).
double cutterVolumeFormula(const CutterSpec& spec);

}  // namespace rasp
