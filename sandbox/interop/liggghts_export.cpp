// `sandbox export liggghts` (liggghts_commands.h).
#include <cstdio>
#include <filesystem>

#include "sandbox/engine/simulation.h"
#include "sandbox/interop/liggghts_commands.h"
#include "sandbox/interop/liggghts_deck.h"
#include "sandbox/interop/liggghts_expressible.h"
#include "sandbox/interop/scene_world.h"

namespace rasp {

int exportLiggghts(const LiggghtsExportOptions& o) {
    Scene scene = loadScene(o.scenePath, o.overrides);
    requireLiggghtsExpressible(scene, o.overrides);
    prepareSceneBeds(scene, o.quiet);
    // The world as our run starts it: fills generated, the bed loaded and carved, meshes placed. Its
    // particles become the data file, so both codes start from the same bits.
    const Simulation sim(scene);
    const std::string scenePath = std::filesystem::absolute(o.scenePath).lexically_normal().string();
    writeLiggghtsDeck(scene, sim.world(), scenePath, o.overrides, o.outDir);
    if (!o.quiet)
        std::fprintf(stderr, "[export] %zu particles, %zu tools -> %s (run: cd %s && mpirun -np 2 liggghts -in in.liggghts -log log.liggghts)\n",
                     sim.world().size(), sim.world().tools.size(), o.outDir.c_str(), o.outDir.c_str());
    return 0;
}

}  // namespace rasp
