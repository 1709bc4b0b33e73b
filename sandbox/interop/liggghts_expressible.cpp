#include "sandbox/interop/liggghts_expressible.h"

#include <string>

#include "sandbox/core/errors.h"
#include "sandbox/interop/liggghts_restitution.h"
#include "sandbox/interop/scene_key_location.h"

namespace rasp {

void requireLiggghtsExpressible(const Scene& s, const std::vector<std::string>& overrides) {
    auto refuse = [&](const std::string& key, const std::string& why) {
        throw InputError(sceneKeyWhere(s, key, overrides) + ": cannot be exported to LIGGGHTS 3.8: " + why);
    };
    if (s.contactModel != "hertz_mindlin_epsd2" && s.contactModel != "hertz_mindlin")
        refuse("contact_model",
               "expected hertz_mindlin_epsd2 or hertz_mindlin (LIGGGHTS `model hertz tangential history`, "
               "with or without `rolling_friction epsd2`), found '" + s.contactModel + "'");
    for (size_t i = 0; i < s.pairs.size(); ++i) {
        const PairDef& p = s.pairs[i];
        const std::string key = "interactions." + std::to_string(i);
        const std::string pair = " (pair [" + p.materialA + ", " + p.materialB + "])";
        if (p.yieldVelocity > 0)
            refuse(key + ".restitution_model",
                   "Thornton's velocity-dependent restitution has no LIGGGHTS-PUBLIC normal model" + pair +
                       "; expected no restitution_model (constant e)");
        if (p.kineticFriction)
            refuse(key + ".kinetic_friction",
                   "slip-weakening friction has no LIGGGHTS tangential model" + pair +
                       "; expected no kinetic_friction (constant mu)");
        // global_properties.cpp of LIGGGHTS 3.8 requires 0.05 < coefficientRestitution <= 1; the mapped
        // value (liggghts_restitution.h) is below that for strongly damped pairs (e 0.2 -> 0.034)
        if (liggghtsRestitutionFor(p.restitution) <= 0.05)
            refuse(key + ".restitution",
                   "e = " + std::to_string(p.restitution) + pair + " needs LIGGGHTS coefficientRestitution " +
                       std::to_string(liggghtsRestitutionFor(p.restitution)) +
                       " for our damping with the clamped normal force, and LIGGGHTS accepts only values above 0.05 "
                       "(expected e > 0.214)");
        if (p.cohesionEnergyDensity > 0)
            refuse(key + ".cohesion_energy_density",
                   "LIGGGHTS `cohesion sjkr` acts on the geometric overlap area (about 2 pi R* delta, not our "
                   "pi R* delta) and its friction limit includes the cohesive force, so the law differs" + pair +
                       "; expected no cohesion");
    }
    if (s.fluid)
        refuse("fluid", "LIGGGHTS-PUBLIC has no drag on particles in a still fluid without CFD coupling; "
                           "expected no fluid (vacuum)");
    if (!s.clumps.empty())
        refuse("clumps." + std::to_string(0),
               "clump '" + s.clumps[0].name + "': rigid multi-sphere bodies are LIGGGHTS-PREMIUM only "
               "(fix multisphere); expected no clumps");
    if (s.settle.enabled)
        refuse("settle",
               "a deck runs a fixed number of steps, not until a kinetic-energy threshold; settle the bed "
               "once as a bed scene and load it with `particles: - file: {scene: BED.yaml}` (the cached bed "
               "is exported as the data file)");
    if (s.experiment.kind == ExperimentDef::Kind::DropTest)
        for (const ToolDef& t : s.tools)
            if (t.name == s.experiment.tool && t.shape != ToolDef::Shape::Plane)
                refuse("experiment.drop_test.tool",
                       "the import measures the bounce from the dropped sphere's track against a plane; expected a "
                       "plane tool, found '" + t.name + "', a mesh");
    if (s.experiment.kind == ExperimentDef::Kind::InclinedPlane)
        refuse("experiment.inclined_plane", "the sled is a clump (see clumps)");
}

}  // namespace rasp
