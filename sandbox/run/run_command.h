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

struct CheckOptions {
    std::string scenePath;
    std::vector<std::string> overrides;  ///< --set key.path=value
};

/// `sandbox run`: runs a scene and writes summary.json, particles_final.csv, VTK series, tool_loads.csv
/// and restart files into outDir. Returns the process exit code (0 ok, 130 interrupted).
int runScene(const RunOptions& opt);

/// The bed cache's runner (bed_cache.h, BedRunner): a bed scene is run like any other scene.
int runBedScene(const std::string& scenePath, const std::string& outDir, bool resume, bool quiet);

/// `sandbox check`: validates the scene, builds the world (dt checked) and prints a short report.
int checkScene(const CheckOptions& opt);

}  // namespace rasp
