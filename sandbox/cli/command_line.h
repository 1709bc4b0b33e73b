#pragma once
// The `sandbox` command line: every command's options, parsed with CLI11 into the plain options structs
// of the layers below (which know nothing of CLI11), then the command run. The program's main() is
// runCommandLine; the tests parse without spawning through parseCommandLine.
#include <string>
#include <vector>

#include "render/frames/render_command.h"
#include "sandbox/compare/compare_command.h"
#include "sandbox/diagnose/diagnose_command.h"
#include "sandbox/geometry/part_generator.h"
#include "sandbox/interop/liggghts_commands.h"
#include "sandbox/run/run_command.h"
#include "sandbox/sweep/sweep_command.h"
#include "sandbox/track/track_command.h"

namespace rasp::cli {

/// What a command line asks for: the command's name and its options. Only the struct of that command
/// is filled; the others keep their defaults.
struct CommandLine {
    std::string command;  ///< "run", "check", "compare", "sweep", "diagnose", "track", "render", "make-cutter", "export", "import", "version"
    RunOptions run;
    CheckOptions check;
    CompareOptions compare;
    SweepOptions sweep;
    DiagnoseOptions diagnose;
    TrackOptions track;
    RenderOptions render;
    MakePartOptions makeCutter;
    LiggghtsExportOptions exportLiggghts;  ///< `export liggghts`
    LiggghtsImportOptions importLiggghts;  ///< `import liggghts`
};

/// The end of parsing: either run `CommandLine::command`, or stop with `exitCode` (0 after --help or
/// --version, 2 for a bad command line) after printing `output` to stdout and `error` to stderr.
struct ParseOutcome {
    bool run = false;
    int exitCode = 0;
    std::string output;  ///< help or version text
    std::string error;   ///< what is wrong, naming the option and what was found
};

/// Parses `sandbox ARGS...` (`args` without the program name) into `cl`.
ParseOutcome parseCommandLine(const std::vector<std::string>& args, CommandLine& cl);

/// Runs a parsed command (after the Bullet precision self-check). Returns the process exit code: the
/// command's own (0 ok, 3 sweep stopped by --max-cases, 130 interrupted), 2 for bad input
/// (InputError, printed), 1 for any other error, 3 if the self-check fails.
int runCommand(const CommandLine& cl);

/// The whole program: parse argv, print help, version or errors, run the command. Returns the exit code.
int runCommandLine(int argc, const char* const* argv);

}  // namespace rasp::cli
