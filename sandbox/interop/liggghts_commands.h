#pragma once
// `sandbox export liggghts` and `sandbox import liggghts`: a scene as a LIGGGHTS 3.8 deck for MPI runs
// on a cluster, and that run's outputs back as one of our run folders (docs/scale-out.md).
#include <string>
#include <vector>

namespace rasp {

struct LiggghtsExportOptions {
    std::string scenePath;
    std::string outDir;
    std::vector<std::string> overrides;  ///< --set key.path=value
    bool quiet = false;
};

struct LiggghtsImportOptions {
    std::string exportDir;  ///< the export folder after LIGGGHTS ran in it
    std::string outDir;     ///< the run folder to write
    bool plots = true;      ///< metrics plots (tools/plot_metrics.py), as `sandbox run`
    bool quiet = false;
};

/// Writes the deck folder. Throws InputError naming the key for a scene LIGGGHTS cannot express.
int exportLiggghts(const LiggghtsExportOptions& o);

/// Reads a finished export run and writes the run folder. Throws InputError naming the file when the
/// folder is not one (no manifest, a missing or truncated dump, a log that ends in an error).
int importLiggghts(const LiggghtsImportOptions& o);

}  // namespace rasp
