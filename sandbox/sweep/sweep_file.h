#pragma once
// The sweep file of `sandbox sweep` (docs/sensitivity.md): a base scene, the parameters to vary (any
// scene key path) with their ranges or levels, the method, the metrics and the repeats with other random
// beds. Parsed with the checked YAML reader (sandbox/core/yaml_reader.h), so every error names the file, line,
// key path, what was expected and what was found; unknown keys are errors.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rasp {

enum class SweepMethod { Oat, Morris, Sobol };

struct SweepParameter {
    std::string name;         ///< label in the tables ("pt_friction")
    std::string key;          ///< scene key path ("interactions.1.friction")
    bool hasRange = false;
    double lo = 0, hi = 0;    ///< range [lo, hi] in the key's unit (Morris, Sobol; OAT levels = {lo, hi})
    bool logScale = false;    ///< unit coordinate maps to log(value) (for E spanning decades)
    std::vector<double> levels;  ///< OAT levels (explicit list, or {lo, hi} from the range)
    double base = 0;          ///< OAT base value: `base:` or the base scene's value at `key`
    bool integer = false;     ///< the base scene's value is a YAML integer: cases write integers

    /// Parameter value at unit coordinate u ∈ [0, 1] (Morris, Sobol).
    double atUnit(double u) const;
};

struct SweepMetric {
    std::string name;  ///< label ("velocity")
    std::string path;  ///< dotted path into the case's metrics.json ("metrics.speed.mean")
};

struct SweepDef {
    std::string file;                   ///< the sweep file (for messages)
    std::string baseScene;              ///< resolved relative to the sweep file
    std::vector<std::string> sets;      ///< `set:` as "key.path=value", applied to every case first
    SweepMethod method = SweepMethod::Oat;
    std::vector<SweepParameter> parameters;
    std::vector<SweepMetric> metrics;

    // Repeats: every design point runs once per seed, the seed written to `seedKey` of the base scene,
    // or, with `bedKey`, to `seedKey` of the bed scene that the `file: {scene: ...}` group at `bedKey`
    // names (a variant of it per seed is written into OUT/beds and cached like any bed).
    std::vector<std::uint64_t> seeds;   ///< empty: one run per point, no seed override
    std::string seedKey, bedKey;

    int morrisTrajectories = 0, morrisLevels = 0, morrisCandidates = 0;
    int sobolSamples = 0;
    std::uint64_t designSeed = 0;       ///< Morris / Sobol design seed
    int caseThreads = 1;                ///< OpenMP threads of each case (OMP_NUM_THREADS of the child)

    int repeats() const { return seeds.empty() ? 1 : int(seeds.size()); }
};

/// Reads and validates a sweep file. `extraSets` (--set on the command line) apply after the file's
/// `set:` entries. Throws InputError.
SweepDef loadSweep(const std::string& path, const std::vector<std::string>& extraSets = {});

const char* methodName(SweepMethod m);

}  // namespace rasp
