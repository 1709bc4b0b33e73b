#pragma once
// Where a key of a loaded scene was written, for errors raised after the scene was validated (the
// Scene struct keeps values, not lines): "FILE:LINE (key.path)" when the key is in the scene file
// itself, else "FILE (key.path)" (a key set by a variant's base file, by --set, or a default).
#include <string>

#include "sandbox/scene/scene.h"

namespace rasp {

std::string sceneKeyWhere(const Scene& scene, const std::string& keyPath);

}  // namespace rasp
