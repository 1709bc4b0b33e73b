#include "sandbox/interop/scene_world.h"

#include "sandbox/run/bed_cache.h"
#include "sandbox/run/run_command.h"

namespace rasp {

void prepareSceneBeds(Scene& scene, bool quiet) { prepareBeds(scene, runBedScene, quiet); }

}  // namespace rasp
