#pragma once
// Pre-settled beds, made once and reused. A particle group `file: {scene: bed.yaml}` loads the final
// particles of another scene (typically fill + settle). Settling takes minutes, and two designs compared
// on "the same bed" must load bit-identical particles, so the bed scene is run once and its
// particles_final.csv kept in a cache keyed by what the bed scene says (its YAML after extends/set,
// re-emitted) and the program version. Cache directory: $RASP_CACHE_DIR, else $XDG_CACHE_HOME/rasp-dem,
// else ~/.cache/rasp-dem.
#include <functional>
#include <string>

#include "sandbox/scene/scene.h"

namespace rasp {

std::string bedCacheRoot();

/// Runs a bed scene into a folder (resuming from its restart files when `resume`); returns the exit
/// code. The caller passes its scene runner (run_command.cpp's runScene), so that the cache does not
/// depend on the run layer that uses it.
using BedRunner = std::function<int(const std::string& scenePath, const std::string& outDir, bool resume, bool quiet)>;

/// Fills `file` of every group that names a bed scene. When `run` is set a missing bed is made with
/// it (progress on stderr unless quiet); otherwise a missing bed leaves `file` empty. Returns false if
/// a bed was missing and not made.
bool prepareBeds(Scene& scene, const BedRunner& run, bool quiet);

}  // namespace rasp
