#include "sandbox/interop/scene_world.h"

#include "sandbox/run/bed_cache.h"
#include "sandbox/run/run_command.h"

namespace rasp {

void prepareSceneBeds(Scene& scene, bool quiet) {
    prepareBeds(
        scene,
        [](const std::string& scenePath, const std::string& outDir, bool resume, bool q) {
            RunOptions r;
            r.scenePath = scenePath;
            r.outDir = outDir;
            r.resume = resume;
            r.quiet = q;
            return runScene(r);
        },
        quiet);
}

}  // namespace rasp
