#pragma once
#include "sandbox/scene/scene.h"
#include "sandbox/engine/world.h"

namespace rasp {

/// Builds the world from a validated scene: materials and pair table, tools (meshes imported, primitives
/// meshed), clumps, particles (lists, random fills, CSV files). Throws InputError.
World buildWorld(const Scene& scene);

/// Reads a particles CSV with the particles_final.csv header (id,x,y,z,vx,vy,vz,wx,wy,wz,radius).
std::vector<ParticleEntry> readParticleCsv(const std::string& path);

}  // namespace rasp
