#pragma once
// The cached beds of a scene, made when missing (by `sandbox run`, as our own runs do), for the export
// and the import, which both build the world the scene starts with.
#include "sandbox/scene/scene.h"

namespace rasp {

void prepareSceneBeds(Scene& scene, bool quiet);

}  // namespace rasp
