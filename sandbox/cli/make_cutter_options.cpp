// `sandbox make-cutter`: its options (sandbox/geometry/part_generator.h).
#include "sandbox/cli/command_options.h"

namespace rasp::cli {

void addMakeCutterCommand(CLI::App& app, MakePartOptions& o) {
    CLI::App* cmd = app.add_subcommand("make-cutter", "generate a part (cutter, cup or guide) as a binary STL in mm");
    cmd->footer("The spec file's type: key names the part (docs/cutter-geometry.md).");
    cmd->add_option("SPEC", o.specPath, "part spec file (YAML, lengths in mm)")->required();
    addOut(*cmd, o.outPath, "the STL file to write")->type_name("OUT.stl")->required();
    addSets(*cmd, o.overrides, "override a spec key, e.g. --set teeth_per_row=10");
}

}  // namespace rasp::cli
