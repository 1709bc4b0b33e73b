#pragma once
// Generated tool parts for scenes: a part spec (YAML: `type: cutter|cup|guide` and its parameters, in mm
// and deg as the keys say) becomes a triangle mesh in metres, in the part's own frame. The geometry is
// made by sandbox/geometry/cutter_generator.h; this is the scene-facing entry point (errors name the scene line).
#include <string>

#include "sandbox/geometry/tri_mesh.h"
#include "sandbox/core/yaml_reader.h"

namespace rasp {

struct GeneratedPart {
    TriMesh mesh;             ///< [m], part frame (documented in docs/cutter-geometry.md)
    std::string description;  ///< one line for logs and summary.json
};

/// From a spec map (inline in a scene, or the top level of a spec file).
GeneratedPart generatePartFromSpec(const YamlNode& spec);
/// From a spec file.
GeneratedPart generatePartFromFile(const std::string& path);

}  // namespace rasp
