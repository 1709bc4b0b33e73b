#pragma once
// Static parts of the Dual-Rasp sampler generated from parameters (collection cup, guide chute), the
// `type:` dispatch over all generated parts (cutter, cup, guide) and the `make-cutter` command.
//
// Spec files: a YAML map whose top level IS the spec, with `type: cutter|cup|guide` (the type is
// required by generatePart / make-cutter, optional for the type-specific parsers). Lengths in mm.
// Every generated mesh is returned in metres, watertight with outward normals.
//
// World placement used by assets/*.yaml (two 44 mm cutters, axes along world y at x = ±24 mm, z = 0,
// tip circles 4 mm apart): the cup's local origin goes to (0, 0, 30 mm), the guide's to (0, 0, 15 mm).
#include <array>
#include <string>
#include <vector>

#include "sandbox/geometry/tri_mesh.h"
#include "sandbox/core/yaml_reader.h"

namespace rasp {

/// Collection cup: a closed rectangular box shell with an inlet slot through its bottom wall.
/// Local frame: the inner cavity is centred on x = y = 0, its floor (the bottom wall's inner surface, where
/// the slot opens) at z = 0, its ceiling at z = inner_size_mm[2]; the walls have thickness wall_mm on all
/// six sides, so the outer box spans z ∈ [−wall, inner z + wall]. The slot, centred in the bottom face,
/// runs through the bottom wall (z ∈ [−wall, 0]). The surface is ONE closed 2-manifold of genus 0 (the
/// cavity is connected to the outside through the slot). Volume = (X+2t)(Y+2t)(Z+2t) − XYZ − s_x·s_y·t.
struct CupSpec {
    std::array<double, 3> inner_size_mm = {60.0, 30.0, 40.0};  ///< cavity [x, y, z] [mm], each > 0
    double wall_mm = 2.0;                                       ///< wall thickness t [mm] (> 0)
    std::array<double, 2> inlet_size_mm = {20.0, 14.0};         ///< slot [x, y] [mm], each > 0 and < the cavity's
};

/// Guide chute: two inclined flat plates, mirror images about x = 0, forming a funnel that widens upwards.
/// Local frame: z ∈ [0, height] (bottom edge at z = 0), plates extend along y ∈ [−length/2, length/2]
/// (the cutter axis direction in the world). The plates' INNER faces are at x = ±bottom_gap/2 at z = 0
/// and x = ±top_gap/2 at z = height; the top and bottom of each plate are horizontal cuts, and the plate
/// is thickness_mm thick perpendicular to its faces (its horizontal width is thickness/cos β, with
/// β = atan((top_gap − bottom_gap)/(2·height)) the tilt from vertical). Two disjoint closed shells.
/// Volume = 2·thickness·height·length/cos β.
struct GuideSpec {
    double length_mm = 14.0;      ///< extent along y [mm] (> 0)
    double height_mm = 13.0;      ///< vertical extent [mm] (> 0)
    double thickness_mm = 1.5;    ///< plate thickness, normal to the plate [mm] (> 0)
    double bottom_gap_mm = 6.0;   ///< distance between the inner faces at z = 0 [mm] (> 0)
    double top_gap_mm = 20.0;     ///< distance between the inner faces at z = height [mm] (> 0); |β| < 75°
};

/// Type-specific readers: all keys optional (defaults above), plus an optional `type: cup|guide`; unknown
/// keys and bad values are located InputErrors.
CupSpec parseCupSpec(const YamlNode& node);
GuideSpec parseGuideSpec(const YamlNode& node);

/// Meshes in metres; an invalid spec throws InputError "cup spec (KEY): expected …, found …".
TriMesh generateCup(const CupSpec& spec);
TriMesh generateGuide(const GuideSpec& spec);

/// Reads `type: cutter|cup|guide` (required) and generates that part from the same map [m].
TriMesh generatePart(const YamlNode& spec);

/// What `sandbox make-cutter SPEC.yaml -o OUT.stl [--set key=value]...` asks for.
struct MakePartOptions {
    std::string specPath;
    std::string outPath;                 ///< the STL to write
    std::vector<std::string> overrides;  ///< --set key=value, applied to the spec
};

/// The command `sandbox make-cutter`. Works for every part type. Writes a binary STL in MILLIMETRES (the mesh scaled
/// by 1e3; the 80-byte header says "units mm"), and prints one line:
///   assets/cutter_default.stl: cutter, 3696 triangles, watertight yes, volume 14184.2 mm^3,
///   bbox [-22, 22] x [-22, 22] x [-6, 6] mm, tip radius 22 mm
/// (the tip radius only for cutters). Returns 0; bad specs throw InputError.
int makePartCommand(const MakePartOptions& opt);

}  // namespace rasp
