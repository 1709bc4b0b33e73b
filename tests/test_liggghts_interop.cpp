// `sandbox export liggghts` / `import liggghts` without LIGGGHTS: what the export refuses (naming the
// key and its line), what the deck says, and the import's refusal of a folder that is not a finished
// run (naming the file). The round trips through LIGGGHTS are in test_liggghts_parity.cpp.
#include <filesystem>
#include <fstream>
#include <string>

#include "sandbox/core/errors.h"
#include "sandbox/interop/liggghts_commands.h"
#include "tests/run_helpers.h"
#include "tests/temp_dir.h"

namespace rasp {
namespace {

#define CHECK_CONTAINS(message, part) CHECK_MESSAGE((message).find(part) != std::string::npos, (message))

void writeText(const std::string& path, const std::string& text) {
    std::ofstream f(path, std::ios::binary);
    REQUIRE(f.good());
    f << text;
}

/// scenes/drop_test.yaml with `from` replaced by `to`, written into dir as scene.yaml.
std::string dropTestVariant(const test::TempDir& tmp, const std::string& from, const std::string& to) {
    std::string s = test::slurp("scenes/drop_test.yaml");
    const size_t at = s.find(from);
    REQUIRE_MESSAGE(at != std::string::npos, "not in scenes/drop_test.yaml: " << from);
    s.replace(at, from.size(), to);
    const std::string path = tmp / "scene.yaml";
    writeText(path, s);
    return path;
}

std::string exportError(const std::string& scene, const std::string& out) {
    LiggghtsExportOptions o;
    o.scenePath = scene;
    o.outDir = out;
    o.quiet = true;
    try {
        exportLiggghts(o);
    } catch (const InputError& e) {
        return e.what();
    }
    FAIL("expected an InputError");
    return "";
}

std::string importError(const std::string& dir, const std::string& out) {
    LiggghtsImportOptions o;
    o.exportDir = dir;
    o.outDir = out;
    o.plots = false;
    o.quiet = true;
    try {
        importLiggghts(o);
    } catch (const InputError& e) {
        return e.what();
    }
    FAIL("expected an InputError");
    return "";
}

}  // namespace

TEST_CASE("liggghts export: a scene key LIGGGHTS cannot express is an error naming the key and its line") {
    test::TempDir tmp("liggghts_refuse");
    SUBCASE("Thornton's restitution law") {
        const std::string scene = dropTestVariant(tmp, "    restitution: 0.65       # the study's drop test, 0.65 ± 0.05\n",
                                                  "    restitution: 0.65\n    restitution_model: {law: thornton, yield_velocity: 0.5}\n");
        const std::string m = exportError(scene, tmp / "deck");
        CHECK_CONTAINS(m, scene + ":20 (interactions.1.restitution_model)");
        CHECK_CONTAINS(m, "Thornton");
    }
    SUBCASE("slip-weakening friction") {
        const std::string scene = dropTestVariant(tmp, "    friction: 0.154         # the study's inclined plane, 0.154 ± 0.003\n",
                                                  "    friction: 0.154\n    kinetic_friction: {coefficient: 0.1, weakening_distance: 1.0e-4}\n");
        CHECK_CONTAINS(exportError(scene, tmp / "deck"), "(interactions.1.kinetic_friction)");
    }
    SUBCASE("a restitution so low that LIGGGHTS would need coefficientRestitution <= 0.05") {
        const std::string scene = dropTestVariant(tmp, "    restitution: 0.65       # the study's drop test, 0.65 ± 0.05\n",
                                                  "    restitution: 0.2\n");
        const std::string m = exportError(scene, tmp / "deck");
        CHECK_CONTAINS(m, scene + ":19 (interactions.1.restitution)");
        CHECK_CONTAINS(m, "above 0.05");
    }
    SUBCASE("fluid drag") {
        const std::string scene = dropTestVariant(tmp, "gravity: [0, 0, -9.81]\n", "gravity: [0, 0, -9.81]\nfluid: {density: 1.204, viscosity: 1.81e-5}\n");
        CHECK_CONTAINS(exportError(scene, tmp / "deck"), scene + ":7 (fluid)");
    }
    SUBCASE("clumps (the inclined plane's sled)") {
        const std::string m = exportError("scenes/inclined_plane.yaml", tmp / "deck");
        CHECK_CONTAINS(m, "(clumps.0)");
        CHECK_CONTAINS(m, "multisphere");
    }
    CHECK_FALSE(std::filesystem::exists(tmp / "deck"));  // nothing written
}

TEST_CASE("liggghts export: the deck maps restitution, clamps the normal force and splits the run at motion changes") {
    test::TempDir tmp("liggghts_deck");
    LiggghtsExportOptions o;
    o.scenePath = "scenes/liggghts/paddle_small.yaml";
    o.outDir = tmp / "deck";
    o.quiet = true;
    REQUIRE(exportLiggghts(o) == 0);
    const std::string deck = test::slurp(tmp / "deck/in.liggghts");
    CHECK_CONTAINS(deck, "pair_style      gran model hertz tangential history rolling_friction epsd2 tangential_damping on limitForce on");
    // e 0.5 and 0.65 become 0.436 and 0.621 (docs/scale-out.md); the value itself is verified by the
    // drop test through LIGGGHTS (test_liggghts_parity.cpp), not here
    CHECK_CONTAINS(deck, "[zirconia, zirconia] e 0.5 -> 0.436283");
    CHECK_CONTAINS(deck, "[zirconia, al6061] e 0.65 -> 0.620992");
    // the paddle rests 4000 steps, plunges and turns 1500 (3 mm at 0.2 m/s), then turns in place
    CHECK_CONTAINS(deck, "run 4000\nfix move5_1 all move/mesh mesh cad5 linear 0 0 -0.2\n"
                         "fix turn5_1 all move/mesh mesh cad5 rotate origin 0 0 0.011 axis 0 1 0 period 0.05\nrun 1500\n");
    CHECK_CONTAINS(deck, "rotate origin 0 0 0.008 axis 0 1 0 period 0.05\nrun 4500\n");
    const std::string data = test::slurp(tmp / "deck/particles.data");
    CHECK_CONTAINS(data, "600 atoms\n2 atom types\n");
    CHECK(std::filesystem::exists(tmp / "deck/meshes/paddle.stl"));
    CHECK_CONTAINS(test::slurp(tmp / "deck/README.md"), "mpirun -np 2 liggghts -in in.liggghts");
}

TEST_CASE("liggghts import: a folder that is not a finished run is an error naming the file") {
    test::TempDir tmp("liggghts_unfinished");
    LiggghtsExportOptions e;
    e.scenePath = "scenes/drop_test.yaml";
    e.outDir = tmp / "deck";
    e.overrides = {"time.duration=0.0003", "output.vtk_interval=0.0001", "output.restart_interval=0"};
    e.quiet = true;
    REQUIRE(exportLiggghts(e) == 0);
    const std::string deck = tmp / "deck";
    CHECK_CONTAINS(importError(tmp / "nothing", tmp / "out"), "rasp_export.json");
    CHECK_CONTAINS(importError(deck, tmp / "out"), deck + "/log.liggghts");  // never ran
    writeText(deck + "/log.liggghts", "LIGGGHTS (Version LIGGGHTS-PUBLIC 3.8.0)\nrun 300\nERROR: Lost atoms: original 1 current 0\n");
    CHECK_CONTAINS(importError(deck, tmp / "out"), deck + "/log.liggghts:3: the LIGGGHTS run failed: ERROR: Lost atoms");
    writeText(deck + "/log.liggghts", "run 300\n");  // killed before the end of the run
    CHECK_CONTAINS(importError(deck, tmp / "out"), "0 of the deck's 1 `run` commands completed");
    writeText(deck + "/log.liggghts", "run 300\nLoop time of 0.01 on 2 procs for 300 steps with 1 atoms\n");
    // 300 steps, a load row every 100
    writeText(deck + "/loads/plate.txt", "# Time-averaged data\n# TimeStep f[1]\n100 0 0 0 0 0 0\n200 0 0 0 0 0 0\n");
    CHECK_CONTAINS(importError(deck, tmp / "out"), deck + "/loads/plate.txt: 2 load rows, expected 3");
    writeText(deck + "/loads/plate.txt", "100 0 0 0 0 0 0\n200 0 0 0 0 0 0\n300 0 0 0 0 0 0\n");
    CHECK_CONTAINS(importError(deck, tmp / "out"), deck + "/dump/particles_0.dump");  // missing
    writeText(deck + "/dump/particles_0.dump", "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\n"
                                               "ITEM: ATOMS id type x y z vx vy vz omegax omegay omegaz radius\n1 1 0 0 0.0005\n");
    CHECK_CONTAINS(importError(deck, tmp / "out"), deck + "/dump/particles_0.dump:10: expected 12 numbers");
}

}  // namespace rasp
