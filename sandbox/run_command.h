#pragma once
#include <string>
#include <vector>

namespace rasp {

struct RunOptions {
    std::string scenePath;
    std::string outDir;
    std::vector<std::string> overrides;  ///< --set key.path=value
    bool resume = false;
    bool quiet = false;                  ///< no progress lines
};

/// `sandbox run`: runs a scene and writes summary.json, particles_final.csv, VTK series, tool_loads.csv
/// and restart files into outDir. Returns the process exit code (0 ok, 130 interrupted).
int runScene(const RunOptions& opt);

/// Runs tools/SCRIPT (a matplotlib plotting script of the source tree) with Debian's python3 and the
/// given arguments; its output goes to stderr, or nowhere when quiet. Returns "" on success, else the
/// command line (for a warning: plots are never the only copy of the numbers).
std::string runPlotScript(const std::string& script, const std::vector<std::string>& args, bool quiet);

/// "H:MM:SS" for a duration in seconds (progress lines' ETA); "--:--:--" if unknown.
std::string hms(double seconds);

/// `sandbox check`: validates the scene, builds the world (dt checked) and prints a short report.
int checkScene(const std::string& scenePath, const std::vector<std::string>& overrides);

}  // namespace rasp
