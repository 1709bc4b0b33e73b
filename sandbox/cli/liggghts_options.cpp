// `sandbox export liggghts` and `sandbox import liggghts`: their options (sandbox/interop/liggghts_commands.h).
// `export` and `import` name the direction and take the other code as a subcommand, so that a second
// format would be a second subcommand, not a new verb.
#include "sandbox/cli/command_options.h"

namespace rasp::cli {

void addExportCommand(CLI::App& app, LiggghtsExportOptions& o) {
    CLI::App* cmd = app.add_subcommand("export", "write a scene as another code's input (liggghts)");
    cmd->require_subcommand(1, 1);
    CLI::App* lg = cmd->add_subcommand("liggghts", "a LIGGGHTS 3.8 input deck for MPI runs (docs/scale-out.md)");
    lg->footer(
        "Writes in.liggghts, particles.data, meshes/*.stl, rasp_export.json and README.md (the mpirun and Slurm\n"
        "commands) into OUT. A scene key LIGGGHTS cannot express is an error naming the key.");
    lg->add_option("SCENE", o.scenePath, "scene file (docs/scene-format.md)")->required();
    addOut(*lg, o.outDir, "deck folder")->required();
    addSets(*lg, o.overrides, "override a scene key, as for run");
    addQuiet(*lg, o.quiet);
}

void addImportCommand(CLI::App& app, LiggghtsImportOptions& o) {
    CLI::App* cmd = app.add_subcommand("import", "turn another code's run into a run folder (liggghts)");
    cmd->require_subcommand(1, 1);
    CLI::App* lg = cmd->add_subcommand("liggghts", "a finished run of an exported LIGGGHTS deck (docs/scale-out.md)");
    lg->footer(
        "Writes particles_final.csv, the VTK series, tool_loads.csv, summary.json (with the scene's experiment)\n"
        "and, for a scene with metrics, metrics.json into OUT. An unfinished run is an error naming the file.");
    lg->add_option("DIR", o.exportDir, "the export folder LIGGGHTS ran in")->required()->check(CLI::ExistingDirectory);
    addOut(*lg, o.outDir, "run folder")->required();
    addNoPlots(*lg, o.plots);
    addQuiet(*lg, o.quiet);
}

}  // namespace rasp::cli
