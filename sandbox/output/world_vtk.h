#pragma once
// What a run folder's VTK series shows of a world's current state: the particles and each tool in its
// pose. Shared by `sandbox run` (run_command.cpp) and `sandbox import liggghts` (liggghts_import.cpp),
// so that an imported run's files are ours byte for byte in layout.
#include <string>

#include "sandbox/engine/world.h"
#include "sandbox/output/vtk_writer.h"

namespace rasp {

/// The zero-padded step of file names (vtk/particles_000012500.vtp, restart_000012500.bin).
std::string stepName(long long step);

/// Positions, velocities, spins, radii, ids, material and clump of every particle.
ParticleSnapshot particleSnapshot(const World& w);

/// Half size of the square patch an infinite plane tool is drawn as: around the particles [m].
double planePatchHalfSize(const World& w);

/// A tool's mesh (or a plane's patch of half size `planeHalf`) in its pose, with its surface velocity.
MeshSnapshot toolSnapshot(const World& w, const Tool& tool, double planeHalf);

}  // namespace rasp
