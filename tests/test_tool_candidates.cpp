// The tool loop visits only the particles that can reach a tool before the neighbour list is next
// rebuilt (sandbox/engine/tool_candidates.h). These tests make the case where that shortcut would go wrong if
// it forgot the tools' own motion: particles at rest (no gravity, no pair contact), so the neighbour
// list is never rebuilt, and tools that travel many skins towards them.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "sandbox/scene/scene.h"
#include "sandbox/engine/simulation.h"
#include "tests/study_materials.h"

namespace {

/// First step at which each particle holds a contact with a tool (-1 if never), and the number of
/// neighbour-list builds when the first contact of all began.
std::vector<long long> firstContactSteps(rasp::Simulation& sim, long long& buildsAtFirstContact) {
    const rasp::World& w = sim.world();
    std::vector<long long> first(w.size(), -1);
    buildsAtFirstContact = -1;
    sim.prepare();
    while (sim.world().step < sim.stepsTotal()) {
        sim.step();
        for (size_t p = 0; p < w.size(); ++p)
            if (first[p] < 0 && !w.toolContacts[p].empty()) {
                first[p] = w.step;
                if (buildsAtFirstContact < 0) buildsAtFirstContact = sim.neighbors().builds;
            }
    }
    return first;
}

}  // namespace

TEST_CASE("a moving wall and a moving box touch particles at rest when they come within a radius, however far they travelled") {
    // Reference: kinematics. A sphere of radius r at x = a touches the wall x = v t at t = (a − r)/v,
    // and one at height h the box whose bottom face is at z = z0 − v t at t = (z0 − r − h)/v. The contact
    // begins at the first step n with n dt ≥ that time (the step where the overlap turns positive), to
    // within one step (rounding of the pose at that step). The skin is 0.125 mm; the tools travel
    // 2.5–7.5 mm (20–60 skins) before they touch.
    const std::string yaml = std::string(R"(
contact_model: hertz_mindlin_epsd2
gravity: [0, 0, 0]
time: {dt: 5.0e-6, duration: 0.0100, impact_speed: 1.0, min_steps_per_contact: 8}
)") + rasp::test::kStudyMaterialsYaml + R"(
particles:
  - list:
      material: zirconia
      spheres:
        - {position: [0.0030, 0.000, 0.0100], radius: 5.0e-4}
        - {position: [0.0045, 0.003, 0.0100], radius: 5.0e-4}
        - {position: [0.0060, 0.006, 0.0100], radius: 5.0e-4}
        - {position: [0.0200, 0.000, 0.0080], radius: 5.0e-4}
        - {position: [0.0230, 0.000, 0.0050], radius: 5.0e-4}
tools:
  - name: advancing_wall
    material: al6061
    plane: {normal: [1, 0, 0]}
    position: [0, 0, 0]
    motion:
      translation: {velocity: [1.0, 0, 0]}
  - name: falling_box
    material: al6061
    box: {size: [0.010, 0.010, 0.002]}
    position: [0.0215, 0, 0.0140]
    motion:
      translation: {velocity: [0, 0, -1.0]}
)";
    rasp::Scene s = rasp::parseSceneString(yaml, "tests/tool_candidates.yaml");
    rasp::Simulation sim(s);
    long long buildsAtFirstContact = 0;
    const std::vector<long long> first = firstContactSteps(sim, buildsAtFirstContact);
    const double dt = 5e-6, v = 1.0, r = 5e-4, boxBottom0 = 0.0140 - 0.001;
    // The wall reaches particles 0–2 (in rows 3 mm apart, so a pushed one hits no other); the box (x
    // from 0.0165 to 0.0265) reaches particles 3 and 4 from above, before the wall could (x ≥ 20 mm).
    const double t[5] = {(0.0030 - r) / v, (0.0045 - r) / v, (0.0060 - r) / v, (boxBottom0 - r - 0.0080) / v,
                         (boxBottom0 - r - 0.0050) / v};
    for (int p = 0; p < 5; ++p) {
        CAPTURE(p);
        const long long expected = std::llround(std::ceil(t[p] / dt));
        REQUIRE(first[size_t(p)] >= 0);
        CHECK(std::llabs(first[size_t(p)] - expected) <= 1);
    }
    // Until the first contact (after 2.5 mm of travel, 20 skins) nothing moved: the list was built once,
    // so only the tools' motion could have renewed the candidates.
    CHECK(buildsAtFirstContact == 1);
}
