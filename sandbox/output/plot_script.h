#pragma once
// The matplotlib scripts of tools/ that draw a run's, a comparison's, a sweep's or a diagnosis's plots
// from the files the C++ side wrote.
#include <string>
#include <vector>

namespace rasp {

/// Runs tools/SCRIPT (a matplotlib plotting script of the source tree) with Debian's python3 and the
/// given arguments (no shell: an argument is passed as it is); its output goes to stderr, or nowhere
/// when quiet. Returns "" on success, else the command line followed by what failed ("  # python3: not
/// found on PATH"), for a warning: plots are never the only copy of the numbers.
std::string runPlotScript(const std::string& script, const std::vector<std::string>& args, bool quiet);

}  // namespace rasp
