// `sandbox sweep`: its options (sandbox/sweep/sweep_command.h).
#include "sandbox/cli/command_options.h"

namespace rasp::cli {

void addSweepCommand(CLI::App& app, SweepOptions& o) {
    CLI::App* cmd = app.add_subcommand("sweep", "sensitivity analysis: run every case of a sweep, then analyse");
    cmd->footer(
        "Runs every case of the sweep into OUT/cases/ (--jobs at once; finished cases are skipped, so a re-run\n"
        "resumes), then writes OUT/sensitivity.md, .json, cases.csv and plots (docs/sensitivity.md). Under\n"
        "mpirun the cases are shared among the ranks. Exit code 3 after --max-cases (run again to continue).");
    cmd->add_option("SWEEP", o.sweepPath, "sweep file")->required();
    addOut(*cmd, o.outDir, "sweep folder")->required();
    addJobs(*cmd, o.jobs, "cases run at once (per MPI rank)");
    addSets(*cmd, o.overrides, "override a key of every case, after the sweep file's set:");
    cmd->add_option("--max-cases", o.maxCases, "stop after N new cases, without the analysis (exit code 3)")
        ->type_name("N")
        ->transform(integerAtLeast(1));
    addNoPlots(*cmd, o.plots);
    cmd->add_flag("--list", o.listOnly, "print the cases (name and --set options) without running them");
    addQuiet(*cmd, o.quiet);
}

}  // namespace rasp::cli
