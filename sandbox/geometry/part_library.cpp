#include "sandbox/geometry/part_library.h"

#include <cstdio>

#include "sandbox/geometry/cutter_generator.h"
#include "sandbox/geometry/part_generator.h"

namespace rasp {

GeneratedPart generatePartFromSpec(const YamlNode& spec) {
    GeneratedPart p;
    p.mesh = generatePart(spec);  // validates the spec, errors located at its lines
    const std::string type = spec.requireString("type", "part type: cutter, cup or guide");
    char b[256];
    if (type == "cutter") {
        const CutterSpec c = parseCutterSpec(spec);
        std::snprintf(b, sizeof b, "cutter, %d rows x %d teeth, tip radius %.4g mm, width %.4g mm, %zu triangles",
                      c.rows, c.teeth_per_row, cutterTipRadius(c) * 1e3, c.width_mm, p.mesh.triangles.size());
    } else {
        std::snprintf(b, sizeof b, "%s, %zu triangles", type.c_str(), p.mesh.triangles.size());
    }
    p.description = b;
    return p;
}

GeneratedPart generatePartFromFile(const std::string& path) {
    const YamlDocument doc = YamlDocument::fromFile(path);
    return generatePartFromSpec(doc.root());
}

}  // namespace rasp
