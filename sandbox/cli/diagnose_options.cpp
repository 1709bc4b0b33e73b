// `sandbox diagnose`: its options (sandbox/diagnose/diagnose_command.h).
#include "sandbox/cli/command_options.h"

namespace rasp::cli {

void addDiagnoseCommand(CLI::App& app, DiagnoseOptions& o) {
    CLI::App* cmd = app.add_subcommand("diagnose", "measured data vs the simulation: where they disagree and why");
    cmd->footer(
        "Names the likely physical cause (none, restitution_offset, velocity_dependent_restitution, air_drag or\n"
        "unexplained), the fitted extension and its held-out gain; writes OUT/diagnosis.json, diagnosis.md and\n"
        "plots (docs/diagnose.md). Takes no --set: the measurement file names the scene.");
    cmd->add_option("MEASUREMENT", o.measurementPath, "measurement file")->required();
    addOut(*cmd, o.outDir, "diagnosis folder")->required();
    addResamples(*cmd, o.resamples);
    addSeed(*cmd, o.seed);
    addNoPlots(*cmd, o.plots);
    addQuiet(*cmd, o.quiet);
}

}  // namespace rasp::cli
