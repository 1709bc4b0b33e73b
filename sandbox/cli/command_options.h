#pragma once
// Inside sandbox/cli only: the CLI11 definitions of the commands (one file per command, *_options.cpp)
// and the options they share. An option that means the same in several commands is added through the
// one helper below, so that it has one spelling, one value check and one help text everywhere.
#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>
#include <vector>

// The options structs of the commands (not command_line.h, which includes this file's users' header).
#include "render/frames/render_command.h"
#include "sandbox/compare/compare_command.h"
#include "sandbox/diagnose/diagnose_command.h"
#include "sandbox/geometry/part_generator.h"
#include "sandbox/interop/liggghts_commands.h"
#include "sandbox/run/run_command.h"
#include "sandbox/sweep/sweep_command.h"
#include "sandbox/track/track_command.h"

namespace rasp::cli {

// --- the commands (each adds its subcommand to `app`, bound to its struct in `cl`) -----------------------
void addRunCommand(CLI::App& app, RunOptions& o);
void addCheckCommand(CLI::App& app, CheckOptions& o);
void addCompareCommand(CLI::App& app, CompareOptions& o);
void addSweepCommand(CLI::App& app, SweepOptions& o);
void addDiagnoseCommand(CLI::App& app, DiagnoseOptions& o);
void addTrackCommand(CLI::App& app, TrackOptions& o);
void addRenderCommand(CLI::App& app, RenderOptions& o);
void addMakeCutterCommand(CLI::App& app, MakePartOptions& o);
void addExportCommand(CLI::App& app, LiggghtsExportOptions& o);
void addImportCommand(CLI::App& app, LiggghtsImportOptions& o);

// --- value checks: the message names what was expected and what was found (CLI11 puts the option's
// name in front). They check the text before CLI11 converts it, so that "3x", "1e3", "010" or "true"
// are not read as 3, 1, 8 or 1.
CLI::Validator integerAtLeast(long long lo);
CLI::Validator unsignedInteger();
CLI::Validator finiteNumber();
CLI::Validator positiveNumber();
CLI::Validator numberAtLeastZero();

// --- options shared by several commands ------------------------------------------------------------------
CLI::Option* addOut(CLI::App& cmd, std::string& dir, const std::string& what);  ///< -o,--out
CLI::Option* addSets(CLI::App& cmd, std::vector<std::string>& sets, const std::string& what);  ///< --set K=V (repeatable)
CLI::Option* addQuiet(CLI::App& cmd, bool& quiet);                    ///< --quiet
CLI::Option* addJobs(CLI::App& cmd, int& jobs, const std::string& what);   ///< -j,--jobs N >= 1
CLI::Option* addResamples(CLI::App& cmd, int& resamples);             ///< --resamples N >= 100
CLI::Option* addSeed(CLI::App& cmd, std::uint64_t& seed);             ///< --seed S
CLI::Option* addNoPlots(CLI::App& cmd, bool& plots);                  ///< --no-plots

/// A bad combination found after parsing (CLI11's error type, so that it is reported like the others).
[[noreturn]] void badCommandLine(const std::string& message);

}  // namespace rasp::cli
