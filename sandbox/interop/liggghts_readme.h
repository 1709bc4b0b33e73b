#pragma once
// The README.md of an export folder: what the deck holds and how to run it (mpirun, Slurm) and import it.
#include <string>

#include "sandbox/engine/world.h"
#include "sandbox/scene/scene.h"

namespace rasp {

std::string liggghtsReadme(const Scene& scene, const World& w, long long steps);

}  // namespace rasp
