// `sandbox compare`: its options (sandbox/compare/compare_command.h).
#include "sandbox/cli/command_options.h"

namespace rasp::cli {

void addCompareCommand(CLI::App& app, CompareOptions& o) {
    CLI::App* cmd = app.add_subcommand("compare", "run two or more designs and compare their metrics");
    cmd->footer(
        "Runs the designs (the first is the baseline) into OUT/NAME and writes OUT/compare.md, compare.json and\n"
        "plots: metric deltas with bootstrap confidence intervals, capture, loads. A results folder (a run's\n"
        "output, or sandbox track's) is compared as it is, not run. With --beds N each design runs on N bed\n"
        "realisations (OUT/NAME/bed_K; beds made once each and cached) and each change gets an interval that\n"
        "holds the spread between beds.");
    cmd->add_option("DESIGNS", o.scenes, "scene files or results folders; the first is the baseline")
        ->required()
        ->expected(2, CLI::detail::expected_max_vector_size)
        ->multi_option_policy(CLI::MultiOptionPolicy::Throw);  // the policy that checks the minimum of 2
    addOut(*cmd, o.outDir, "comparison folder")->required();
    addSets(*cmd, o.overrides, "override a key of every scene");
    cmd->add_flag("--reuse", o.reuse, "keep designs that already have OUT/NAME/metrics.json");
    cmd->add_option("--beds", o.beds,
                    "run every design on N bed realisations (N = 1, or N >= 3) and report changes with intervals "
                    "over the beds")
        ->type_name("N")
        ->transform(integerAtLeast(1))
        ->capture_default_str();
    addJobs(*cmd, o.jobs, "runs at once, as child processes sharing the cores");
    addResamples(*cmd, o.resamples);
    addQuiet(*cmd, o.quiet);
}

}  // namespace rasp::cli
