#include "sandbox/engine/contact_model_registry.h"

#include "contact_models/hertz_mindlin_epsd2.h"
#include "contact_models/hertz_mindlin_model.h"
#include "sandbox/engine/force_loop.h"

namespace rasp {

namespace {
template <class Model>
constexpr ContactModelEntry entry() {
    return {Model::name, &computeForces<Model>};
}

// One line per model.
const ContactModelEntry kModels[] = {
    entry<HertzMindlinEpsd2>(),
    entry<HertzMindlin>(),
};
}  // namespace

const ContactModelEntry* findContactModel(const std::string& name) {
    for (const auto& m : kModels)
        if (name == m.name) return &m;
    return nullptr;
}

std::vector<std::string> contactModelNames() {
    std::vector<std::string> out;
    for (const auto& m : kModels) out.push_back(m.name);
    return out;
}

}  // namespace rasp
