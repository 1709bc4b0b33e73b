// `sandbox run` and `sandbox check`: their options (sandbox/run/run_command.h).
#include "sandbox/cli/command_options.h"

namespace rasp::cli {

void addRunCommand(CLI::App& app, RunOptions& o) {
    CLI::App* cmd = app.add_subcommand("run", "run a scene into a results folder");
    cmd->footer(
        "Writes summary.json, particles_final.csv, VTK series (particles.pvd, tool_NAME.pvd), tool_loads.csv\n"
        "and restart files into OUT. Exit code 130 if interrupted (a restart file is saved: --resume).");
    cmd->add_option("SCENE", o.scenePath, "scene file (docs/scene-format.md)")->required();
    addOut(*cmd, o.outDir, "results folder")->required();
    addSets(*cmd, o.overrides, "override a scene key, e.g. --set time.duration=0.1 --set tools.0.motion.rotation.rpm=1000");
    cmd->add_flag("--resume", o.resume,
                  "continue from the newest restart file in OUT/restart (same scene and --set options)");
    addQuiet(*cmd, o.quiet);
}

void addCheckCommand(CLI::App& app, CheckOptions& o) {
    CLI::App* cmd = app.add_subcommand("check", "validate a scene and print its particle count and time-step limits");
    cmd->footer("Builds the scene's world (without running it) and checks its time step.");
    cmd->add_option("SCENE", o.scenePath, "scene file (docs/scene-format.md)")->required();
    addSets(*cmd, o.overrides, "override a scene key, as for run");
}

}  // namespace rasp::cli
