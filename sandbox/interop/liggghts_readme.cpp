#include "sandbox/interop/liggghts_readme.h"

#include <cstdio>

#include "sandbox/interop/liggghts_restitution.h"

namespace rasp {

std::string liggghtsReadme(const Scene& s, const World& w, long long steps) {
    char head[512];
    std::snprintf(head, sizeof head,
                  "# LIGGGHTS deck of scene `%s`\n\n"
                  "Written by `sandbox export liggghts %s`: %zu particles, %zu tools, %lld steps of %.6g s "
                  "(%.6g s simulated).\n\n",
                  s.name.c_str(), s.file.c_str(), w.size(), w.tools.size(), steps, s.time.dt, s.time.duration);
    std::string r = head;
    r += "| file | what |\n|---|---|\n"
         "| `in.liggghts` | the deck (LIGGGHTS 3.8 syntax) |\n"
         "| `particles.data` | the particles at t = 0 (atom type = material), with velocities |\n"
         "| `meshes/TOOL.stl` | each tool at t = 0, ASCII STL in metres, placed (planes as square patches) |\n"
         "| `rasp_export.json` | what `sandbox import liggghts` needs: the scene, steps, files, restitution mapping |\n\n"
         "The run writes `log.liggghts`, `dump/particles_STEP.dump` (every output step), `dump/final.dump`,\n"
         "`loads/TOOL.txt` (force and torque on each tool, means over each load interval), `restart/` and,\n"
         "for a drop test, `experiment/drop_particle.txt`.\n\n"
         "## Run\n\n"
         "On a workstation, in this folder (as root, Open MPI also wants `--allow-run-as-root`):\n\n"
         "```bash\nmpirun -np 2 liggghts -in in.liggghts -log log.liggghts\n```\n\n"
         "On a cluster with Slurm (one MPI rank per core; LIGGGHTS splits the box into one domain per rank,\n"
         "so give each rank a few thousand particles or more):\n\n"
         "```bash\n#!/bin/bash\n#SBATCH --job-name=" + s.name + "\n#SBATCH --ntasks=32\n#SBATCH --time=04:00:00\n"
         "cd \"$SLURM_SUBMIT_DIR\"\nsrun liggghts -in in.liggghts -log log.liggghts\n```\n\n"
         "## Back into rasp-dem\n\n"
         "```bash\nsandbox import liggghts THIS_FOLDER -o OUT\n```\n\n"
         "OUT is then a run folder like one of `sandbox run` (particles_final.csv, VTK series, tool_loads.csv,\n"
         "summary.json with the experiment, metrics.json when the scene has metrics), for `compare`,\n"
         "`render`, `track` and `diagnose`.\n\n"
         "## Restitution\n\n"
         "LIGGGHTS gets a smaller coefficient of restitution than the scene says, so that with `limitForce on`\n"
         "(no pulling normal force, as ours) its damping, and so the rebound, equals ours (docs/scale-out.md):\n\n"
         "| pair | scene e | LIGGGHTS coefficientRestitution |\n|---|---|---|\n";
    for (const PairDef& p : s.pairs) {
        char line[256];
        std::snprintf(line, sizeof line, "| %s, %s | %.6g | %.6g |\n", p.materialA.c_str(), p.materialB.c_str(), p.restitution,
                      liggghtsRestitutionFor(p.restitution));
        r += line;
    }
    return r;
}

}  // namespace rasp
