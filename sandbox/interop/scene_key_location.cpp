#include "sandbox/interop/scene_key_location.h"

#include <cstdlib>
#include <optional>
#include <sstream>
#include <vector>

#include "sandbox/core/errors.h"
#include "sandbox/core/yaml_reader.h"

namespace rasp {

namespace {

std::vector<std::string> splitPath(const std::string& path) {
    std::vector<std::string> parts;
    std::stringstream ss(path);
    for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
    return parts;
}

bool isIndex(const std::string& s) {
    if (s.empty()) return false;
    for (char c : s)
        if (c < '0' || c > '9') return false;
    return true;
}

}  // namespace

std::string sceneKeyWhere(const Scene& scene, const std::string& keyPath, const std::vector<std::string>& overrides) {
    // the last override that wrote the key or a map above it decides the value (they apply in order)
    for (auto it = overrides.rbegin(); it != overrides.rend(); ++it) {
        const std::string path = it->substr(0, it->find('='));
        if (keyPath == path || keyPath.rfind(path + ".", 0) == 0) return scene.file + ", --set '" + *it + "' (" + keyPath + ")";
    }
    const std::string fallback = scene.file + " (" + keyPath + ")";
    try {
        const YamlDocument doc = YamlDocument::fromFile(scene.file);
        std::optional<YamlNode> node = doc.root();
        for (const std::string& part : splitPath(keyPath)) {
            if (node->isMap()) {
                node = node->find(part);
            } else if (node->isSequence() && isIndex(part)) {
                const std::vector<YamlNode> items = node->items();
                const size_t i = std::strtoul(part.c_str(), nullptr, 10);
                if (i >= items.size()) return fallback;
                node = items[i];
            } else {
                return fallback;
            }
            if (!node) return fallback;
        }
        return node->where();
    } catch (const InputError&) {
        // The file was readable when the scene was loaded; if it changed since, the path alone is
        // still a correct (if less precise) location.
        return fallback;
    }
}

}  // namespace rasp
