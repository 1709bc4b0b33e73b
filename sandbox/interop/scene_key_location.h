#pragma once
// Where a key of a loaded scene was written, for errors raised after the scene was validated (the
// Scene struct keeps values, not lines): "FILE:LINE (key.path)" when the key is in the scene file
// itself, "FILE, --set 'k=v' (key.path)" when a --set override wrote it (or a map above it), else
// "FILE (key.path)" (a key of a variant's base file, or a default).
#include <string>
#include <vector>

#include "sandbox/scene/scene.h"

namespace rasp {

std::string sceneKeyWhere(const Scene& scene, const std::string& keyPath, const std::vector<std::string>& overrides = {});

}  // namespace rasp
