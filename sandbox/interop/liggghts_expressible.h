#pragma once
// What of a scene a LIGGGHTS 3.8 (LIGGGHTS-PUBLIC) input deck cannot say. The export refuses such a
// scene with an error naming the key, rather than writing a deck that silently simulates something else.
#include <string>
#include <vector>

#include "sandbox/scene/scene.h"

namespace rasp {

/// Throws InputError "FILE:LINE (key.path): ..." for the first key LIGGGHTS cannot express: a contact
/// model other than hertz_mindlin(_epsd2), Thornton's restitution law, slip-weakening friction, cohesion,
/// fluid drag, clumps (LIGGGHTS-PUBLIC has no multisphere) and the settling phase (an open-ended run
/// until a kinetic-energy threshold; a settled bed is exported through `file: {scene: ...}` instead).
/// Also a drop test onto a mesh tool: the import measures the bounce against a plane only.
/// `overrides` are the --set options the scene was loaded with (an error names the one that set the key).
void requireLiggghtsExpressible(const Scene& scene, const std::vector<std::string>& overrides = {});

}  // namespace rasp
