// Scene parsing: one test per class of user error, each checking that the message names the file, the
// line, the key path and the value found, plus a complete valid scene and --set overrides.
#include <doctest/doctest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "sandbox/core/errors.h"
#include "sandbox/scene/scene.h"
#include "sandbox/geometry/tri_mesh.h"
#include "sandbox/core/yaml_reader.h"

using namespace rasp;
namespace fs = std::filesystem;

namespace {

const std::string kFile = "scenes/x.yaml";

// A complete scene using every block. Tests derive broken variants by replacing one snippet.
const std::string kScene = R"(name: drop_test
contact_model: hertz_mindlin_epsd2
gravity: [0, 0, -9.81]
threads: 2
time:
  dt: 1.0e-6
  duration: 0.2
  impact_speed: 1.0
  max_rayleigh_fraction: 0.25
  min_steps_per_contact: 60
materials:
  zirconia: {youngs_modulus: 5.0e7, poisson_ratio: 0.3, density: 6000}
  al6061:
    youngs_modulus: 6.89e10
    poisson_ratio: 0.33
    density: 2700
interactions:
  - pair: [zirconia, zirconia]
    restitution: 0.5
    friction: 0.5
    rolling_friction: 0.02
  - pair: [al6061, zirconia]
    restitution: 0.6
    friction: 0.4
    rolling_friction: 0.01
particles:
  - list:
      material: zirconia
      spheres:
        - {position: [0, 0, 0.05], radius: 5.0e-4, velocity: [0, 0, -1], angular_velocity: [0, 1, 0]}
        - {position: [0.01, 0, 0.05], radius: 4.0e-4}
  - fill:
      material: zirconia
      box: {min: [-0.02, -0.02, 0], max: [0.02, 0.02, 0.02]}
      count: 200
      radius: {uniform: {min: 4.0e-4, max: 6.0e-4}}
      seed: 7
      velocity: [0, 0, -0.1]
  - fill:
      material: zirconia
      box: {min: [-0.02, -0.02, 0.03], max: [0.02, 0.02, 0.04]}
      packing_fraction: 0.5
      radius: {normal: {mean: 5.0e-4, std: 5.0e-5, min: 4.0e-4, max: 6.0e-4}}
      seed: 8
clumps:
  - name: sled
    material: zirconia
    position: [0, 0, 0.0005]
    mass: 0.002
    spheres:
      - {offset: [0.003, 0, 0], radius: 5.0e-4}
      - {offset: [-0.003, 0, 0], radius: 5.0e-4}
tools:
  - name: plate
    material: al6061
    plane: {normal: [0, 0, 2]}
  - name: cutter
    material: al6061
    cylinder: {radius: 0.02, height: 0.015}
    position: [0, 0, 0.1]
    orientation: {axis: [2, 0, 0], angle_deg: 90}
    motion:
      rotation: {rpm: 2000, axis: [0, 3, 0], start: 0.01, max_angle_deg: 30}
      translation: {velocity: [0, 0, -0.002], stop: 5, max_travel: 0.01}
settle:
  kinetic_energy_per_particle: 1.0e-12
  max_time: 1.0
output:
  vtk_interval: 0.01
  load_interval: 0.001
experiment:
  drop_test: {particle: 2, tool: plate}
)";

/// kScene with `from` (which must occur) replaced by `to`, first occurrence only.
std::string with(const std::string& from, const std::string& to, std::string text = kScene) {
    const size_t pos = text.find(from);
    REQUIRE_MESSAGE(pos != std::string::npos, "snippet not in scene: " << from);
    return text.replace(pos, from.size(), to);
}

/// 1-based line of the first occurrence of `needle` in `text`.
int lineOf(const std::string& text, const std::string& needle) {
    const size_t pos = text.find(needle);
    REQUIRE_MESSAGE(pos != std::string::npos, "snippet not in scene: " << needle);
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

std::string at(const std::string& text, const std::string& needle) {
    return kFile + ":" + std::to_string(lineOf(text, needle));
}

/// The InputError message of parsing `text`; fails the test if it parses.
std::string errorOf(const std::string& text, const std::vector<std::string>& overrides = {}) {
    try {
        parseSceneString(text, kFile, overrides);
    } catch (const InputError& e) {
        return e.what();
    }
    FAIL("expected an InputError");
    return {};
}

#define CHECK_CONTAINS(message, part) CHECK_MESSAGE((message).find(part) != std::string::npos, (message))

/// A fresh directory under the system temp dir, removed at scope exit.
struct TempDir {
    fs::path path;
    TempDir() {
        path = fs::temp_directory_path() / ("rasp_scene_test_" + std::to_string(::getpid()));
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() { fs::remove_all(path); }
    void write(const std::string& relative, const std::string& text) const {
        fs::create_directories((path / relative).parent_path());
        std::ofstream(path / relative) << text;
    }
};

}  // namespace

TEST_CASE("scene: the base test scene is valid") { CHECK_NOTHROW(parseSceneString(kScene, kFile)); }

TEST_CASE("scene error: unknown key suggests the nearest allowed key") {
    const std::string text = with("    friction: 0.5", "    frction: 0.5");
    const std::string message = errorOf(text);
    CHECK(message == "unknown key 'frction' at " + at(text, "frction") + " (interactions.0); did you mean 'friction'?");

    // Nothing close: the allowed keys are listed instead.
    const std::string far = with("  density: 2700", "  colour: 2700");
    const std::string m2 = errorOf(far);
    CHECK(m2 == "unknown key 'colour' at " + at(far, "colour") +
                    " (materials.al6061); allowed keys: 'youngs_modulus', 'poisson_ratio', 'density'");
}

TEST_CASE("scene error: missing required key names the parent map's line and the unit") {
    const std::string text = with("  dt: 1.0e-6\n", "");
    CHECK(errorOf(text) == at(text, "time:") + " (time): missing required key 'dt' (time step [s])");
}

TEST_CASE("scene error: negative radius") {
    const std::string text = with("radius: 5.0e-4, velocity", "radius: -5.0e-4, velocity");
    CHECK(errorOf(text) ==
          at(text, "-5.0e-4") + " (particles.0.list.spheres.0.radius): expected a value > 0, found -5.0e-4");

    const std::string clump = with("{offset: [-0.003, 0, 0], radius: 5.0e-4}", "{offset: [-0.003, 0, 0], radius: -1}");
    CHECK(errorOf(clump) == at(clump, "radius: -1") + " (clumps.0.spheres.1.radius): expected a value > 0, found -1");
}

TEST_CASE("scene error: restitution of 0 or above 1 is rejected") {
    for (const std::string bad : {"0", "1.2"}) {
        CAPTURE(bad);
        const std::string text = with("restitution: 0.5", "restitution: " + bad);
        CHECK(errorOf(text) == at(text, "restitution: " + bad) +
                                   " (interactions.0.restitution): expected a value in (0, 1], found " + bad);
    }
    // The upper bound is included.
    CHECK_NOTHROW(parseSceneString(with("restitution: 0.5", "restitution: 1"), kFile));
}

TEST_CASE("scene error: NaN and infinity are rejected") {
    const std::string text = with("youngs_modulus: 5.0e7", "youngs_modulus: .nan");
    CHECK(errorOf(text) ==
          at(text, ".nan") + " (materials.zirconia.youngs_modulus): expected a finite number, found .nan");
    const std::string inf = with("  duration: 0.2", "  duration: .inf");
    CHECK(errorOf(inf) == at(inf, ".inf") + " (time.duration): expected a finite number, found .inf");
}

TEST_CASE("scene error: wrong type") {
    const std::string text = with("density: 6000", "density: abc");
    CHECK(errorOf(text) == at(text, "abc") + " (materials.zirconia.density): expected a number, found 'abc'");

    // A quoted number is a string, not a number.
    const std::string quoted = with("density: 6000", "density: \"6000\"");
    const std::string mq = errorOf(quoted);
    CHECK_CONTAINS(mq, at(quoted, "\"6000\"") + " (materials.zirconia.density): expected a number");
    CHECK_CONTAINS(mq, "found the string \"6000\"");

    // A vector with the wrong length.
    const std::string vec = with("gravity: [0, 0, -9.81]", "gravity: [0, -9.81]");
    CHECK(errorOf(vec) == at(vec, "gravity") + " (gravity): expected a sequence of 3 numbers [x, y, z], found [0, -9.81]");

    // An integer key given a fraction.
    const std::string count = with("count: 200", "count: 2.5");
    CHECK(errorOf(count) == at(count, "count: 2.5") + " (particles.1.fill.count): expected an integer, found 2.5");
}

TEST_CASE("scene error: unreadable mesh file") {
    const std::string text =
        with("    cylinder: {radius: 0.02, height: 0.015}", "    mesh: {file: assets/missing.stl, units: mm}");
    const std::string message = errorOf(text);
    CHECK(message == at(text, "missing.stl") +
                         " (tools.1.mesh.file): cannot read mesh file 'scenes/assets/missing.stl': No such file or "
                         "directory");
}

TEST_CASE("scene error: unknown material reference") {
    const std::string text = with("      material: zirconia\n      spheres", "      material: zirconium\n      spheres");
    CHECK(errorOf(text) == at(text, "zirconium") +
                               " (particles.0.list.material): expected one of the materials 'zirconia', 'al6061', "
                               "found 'zirconium'; did you mean 'zirconia'?");

    const std::string tool = with("drop_test: {particle: 2, tool: plate}", "drop_test: {particle: 2, tool: plat}");
    CHECK(errorOf(tool) == at(tool, "tool: plat}") +
                               " (experiment.drop_test.tool): expected one of the tools 'plate', 'cutter', found "
                               "'plat'; did you mean 'plate'?");
}

TEST_CASE("scene error: missing interaction pair") {
    // Without the particle–tool entry, the first tool made of al6061 is where the pair is needed.
    const std::string text = with(R"(  - pair: [al6061, zirconia]
    restitution: 0.6
    friction: 0.4
    rolling_friction: 0.01
)",
                                  "");
    const std::string message = errorOf(text);
    CHECK_CONTAINS(message, at(text, "material: al6061") + " (tools.0.material): ");
    CHECK_CONTAINS(message, "no interactions entry for the particle-tool pair [zirconia, al6061]");
    CHECK_CONTAINS(message, "particles.0 uses 'zirconia'");
    CHECK_CONTAINS(message, "tool 'plate' (tools.0) uses 'al6061'");

    // A second particle material needs its own particle–particle entries.
    const std::string two = with("  - fill:\n      material: zirconia", "  - fill:\n      material: al6061");
    const std::string m2 = errorOf(two);
    CHECK_CONTAINS(m2, at(two, "material: al6061") + " (particles.1.fill.material): ");
    CHECK_CONTAINS(m2, "particle-particle pair [al6061, al6061]");

    // (A, B) and (B, A) are one pair: giving both is an error.
    const std::string dup = with("  - pair: [al6061, zirconia]", "  - pair: [zirconia, zirconia]");
    const std::string m3 = errorOf(dup);
    CHECK_CONTAINS(m3, kFile + ":22 (interactions.1.pair): duplicate interaction pair [zirconia, zirconia]");
    CHECK_CONTAINS(m3, "already given at " + kFile + ":18 (interactions.0.pair)");
}

TEST_CASE("scene error: YAML syntax error") {
    const std::string text = with("  max_time: 1.0", "  max_time: [1.0");
    const std::string message = errorOf(text);
    CHECK_CONTAINS(message, kFile + ":");
    CHECK_CONTAINS(message, "YAML syntax error");
    // yaml-cpp reports the unterminated flow sequence where it gives up, at or after the opening line.
    const int reported = std::stoi(message.substr(kFile.size() + 1));
    CHECK(reported >= lineOf(text, "[1.0"));

    const std::string indent = with("    density: 2700", "      density: 2700");
    const std::string m2 = errorOf(indent);
    CHECK(m2.rfind(at(indent, "      density: 2700") + ": YAML syntax error", 0) == 0);
}

TEST_CASE("scene error: bad --set override") {
    // Indexing a scalar.
    const std::string m1 = errorOf(kScene, {"tools.0.name.x=1"});
    CHECK(m1 == kFile + ", --set 'tools.0.name.x=1': 'tools.0.name' is a scalar (" + at(kScene, "name: plate") +
                    "), so it has no key 'x'");
    // Index out of range, non-numeric index, and no '='.
    CHECK_CONTAINS(errorOf(kScene, {"tools.5.name=x"}), "--set 'tools.5.name=x': index 5 is out of range: 'tools' has 2 items");
    CHECK_CONTAINS(errorOf(kScene, {"tools.first.name=x"}), "'tools' is a sequence, so 'first' must be an index");
    CHECK_CONTAINS(errorOf(kScene, {"time.dt"}), kFile + ", --set 'time.dt': expected KEY.PATH=VALUE");
    CHECK_CONTAINS(errorOf(kScene, {"time.dt=[1"}), "--set 'time.dt=[1': the value is not valid YAML");
    // A well-formed override with a bad value gets the ordinary checks and names the override.
    CHECK(errorOf(kScene, {"time.dt=abc"}) == kFile + ", --set 'time.dt=abc' (time.dt): expected a number, found 'abc'");
    CHECK(errorOf(kScene, {"interactions.1.frction=1"}) ==
          "unknown key 'frction' at " + kFile + ", --set 'interactions.1.frction=1' (interactions.1); "
          "did you mean 'friction'?");
}

TEST_CASE("scene: --set overrides change nested values and sequence elements") {
    const std::string noOutput = with("output:\n  vtk_interval: 0.01\n  load_interval: 0.001\n", "");
    const Scene s = parseSceneString(noOutput, kFile,
                                     {"time.dt=2.5e-6", "gravity=[0, 0, -1.62]", "tools.1.motion.rotation.rpm=1000",
                                      "interactions.0.friction=0.3", "output.vtk_interval=0.5", "name=override"});
    CHECK(s.time.dt == 2.5e-6);
    CHECK(s.gravity == Vec3(0, 0, -1.62));
    CHECK(s.tools[1].rotation.rpm == 1000);
    CHECK(s.pairs[0].friction == 0.3);
    CHECK(s.output.vtkInterval == 0.5);  // the missing 'output' map was created
    CHECK(s.name == "override");
    // Untouched neighbours keep their values.
    CHECK(s.time.duration == 0.2);
    CHECK(s.tools[1].rotation.maxAngleDeg == 30);
    CHECK(s.pairs[0].restitution == 0.5);
}

TEST_CASE("scene: a complete valid scene parses to the expected values (loadScene, relative paths)") {
    TempDir dir;
    dir.write("scenes/assets/cutter.stl", "solid cutter\nendsolid cutter\n");
    dir.write("scenes/beds/settled.csv", "id,x,y,z,vx,vy,vz,wx,wy,wz,radius\n");
    const std::string text =
        with("    cylinder: {radius: 0.02, height: 0.015}", "    mesh: {file: assets/cutter.stl, units: mm}",
             with("  - fill:\n      material: zirconia\n      box: {min: [-0.02, -0.02, 0.03]",
                  "  - file:\n      material: zirconia\n      path: beds/settled.csv\n  - fill:\n      material: "
                  "zirconia\n      box: {min: [-0.02, -0.02, 0.03]"));
    dir.write("scenes/drop.yaml", text);
    const std::string file = (dir.path / "scenes/drop.yaml").string();

    const Scene s = loadScene(file);
    CHECK(s.file == file);
    CHECK(s.name == "drop_test");
    CHECK(s.contactModel == "hertz_mindlin_epsd2");
    CHECK(s.gravity == Vec3(0, 0, -9.81));
    CHECK(s.threads == 2);
    CHECK(s.time.dt == 1e-6);
    CHECK(s.time.duration == 0.2);
    REQUIRE(s.time.impactSpeed.has_value());
    CHECK(*s.time.impactSpeed == 1.0);
    CHECK(s.time.maxRayleighFraction == 0.25);
    CHECK(s.time.minStepsPerContact == 60);

    REQUIRE(s.materials.size() == 2);
    CHECK(s.materials[0].name == "zirconia");
    CHECK(s.materials[0].youngsModulus == 5e7);
    CHECK(s.materials[0].poissonRatio == 0.3);
    CHECK(s.materials[0].density == 6000);
    CHECK(s.materials[1].name == "al6061");
    CHECK(s.materials[1].youngsModulus == 6.89e10);

    REQUIRE(s.pairs.size() == 2);
    CHECK(s.pairs[1].materialA == "al6061");
    CHECK(s.pairs[1].materialB == "zirconia");
    CHECK(s.pairs[1].restitution == 0.6);
    CHECK(s.pairs[1].friction == 0.4);
    CHECK(s.pairs[1].rollingFriction == 0.01);

    REQUIRE(s.particles.size() == 4);
    const ParticleGroupDef& list = s.particles[0];
    CHECK(list.kind == ParticleGroupDef::Kind::List);
    CHECK(list.material == "zirconia");
    REQUIRE(list.entries.size() == 2);
    CHECK(list.entries[0].position == Vec3(0, 0, 0.05));
    CHECK(list.entries[0].radius == 5e-4);
    CHECK(list.entries[0].velocity == Vec3(0, 0, -1));
    CHECK(list.entries[0].omega == Vec3(0, 1, 0));
    CHECK(list.entries[1].velocity == Vec3::Zero());
    CHECK(list.entries[1].radius == 4e-4);

    const ParticleGroupDef& fill = s.particles[1];
    CHECK(fill.kind == ParticleGroupDef::Kind::Fill);
    CHECK(fill.boxMin == Vec3(-0.02, -0.02, 0));
    CHECK(fill.boxMax == Vec3(0.02, 0.02, 0.02));
    CHECK(fill.count == 200);
    CHECK(fill.radius.kind == RadiusDist::Kind::Uniform);
    CHECK(fill.radius.min == 4e-4);
    CHECK(fill.radius.max == 6e-4);
    CHECK(fill.seed == 7);
    CHECK(fill.velocity == Vec3(0, 0, -0.1));

    const ParticleGroupDef& bed = s.particles[2];
    CHECK(bed.kind == ParticleGroupDef::Kind::File);
    CHECK(fs::path(bed.file) == (dir.path / "scenes/beds/settled.csv").lexically_normal());

    const ParticleGroupDef& packed = s.particles[3];
    CHECK(packed.count == 0);
    CHECK(packed.packingFraction == 0.5);
    CHECK(packed.radius.kind == RadiusDist::Kind::Normal);
    CHECK(packed.radius.mean == 5e-4);
    CHECK(packed.radius.std == 5e-5);

    REQUIRE(s.clumps.size() == 1);
    CHECK(s.clumps[0].name == "sled");
    CHECK(s.clumps[0].position == Vec3(0, 0, 0.0005));
    REQUIRE(s.clumps[0].mass.has_value());
    CHECK(*s.clumps[0].mass == 0.002);
    REQUIRE(s.clumps[0].spheres.size() == 2);
    CHECK(s.clumps[0].spheres[1].offset == Vec3(-0.003, 0, 0));

    REQUIRE(s.tools.size() == 2);
    const ToolDef& plate = s.tools[0];
    CHECK(plate.name == "plate");
    CHECK(plate.shape == ToolDef::Shape::Plane);
    CHECK(plate.planeNormal == Vec3(0, 0, 1));  // normalized
    CHECK(plate.position == Vec3::Zero());
    CHECK_FALSE(plate.rotation.enabled);
    CHECK_FALSE(plate.translation.enabled);

    const ToolDef& cutter = s.tools[1];
    CHECK(cutter.shape == ToolDef::Shape::Mesh);
    CHECK(fs::path(cutter.meshFile) == (dir.path / "scenes/assets/cutter.stl").lexically_normal());
    CHECK(cutter.meshScale == 1e-3);
    CHECK(cutter.position == Vec3(0, 0, 0.1));
    CHECK(cutter.orientationAxis == Vec3(1, 0, 0));
    CHECK(cutter.orientationAngleDeg == 90);
    CHECK(cutter.rotation.enabled);
    CHECK(cutter.rotation.rpm == 2000);
    CHECK(cutter.rotation.axis == Vec3(0, 1, 0));
    CHECK(cutter.rotation.center == Vec3(0, 0, 0.1));  // defaults to the tool position
    CHECK(cutter.rotation.start == 0.01);
    CHECK(cutter.rotation.stop == 1e300);
    CHECK(cutter.rotation.maxAngleDeg == 30);
    CHECK(cutter.translation.enabled);
    CHECK(cutter.translation.velocity == Vec3(0, 0, -0.002));
    CHECK(cutter.translation.start == 0);
    CHECK(cutter.translation.stop == 5);
    CHECK(cutter.translation.maxTravel == 0.01);

    CHECK(s.settle.enabled);
    CHECK(s.settle.kineticEnergyPerParticle == 1e-12);
    CHECK(s.settle.maxTime == 1.0);
    CHECK(s.settle.checkInterval == 1e-3);

    CHECK(s.output.vtkInterval == 0.01);
    CHECK(s.output.loadInterval == 0.001);
    CHECK(s.output.restartInterval == 0);
    CHECK(s.output.progressInterval == 2.0);

    CHECK(s.experiment.kind == ExperimentDef::Kind::DropTest);
    CHECK(s.experiment.particle == 2);
    CHECK(s.experiment.tool == "plate");
}

TEST_CASE("scene: a minimal scene gets the documented defaults") {
    const Scene s = parseSceneString(R"(contact_model: hertz_mindlin_epsd2
gravity: [0, 0, -9.81]
time: {dt: 1.0e-6, duration: 0.01}
materials:
  glass: {youngs_modulus: 1.0e7, poisson_ratio: 0.25, density: 2500}
interactions: []
)",
                                     "scenes/minimal.yaml");
    CHECK(s.name == "minimal");  // the file stem
    CHECK(s.threads == 0);
    CHECK_FALSE(s.time.impactSpeed.has_value());
    CHECK(s.time.maxRayleighFraction == 0.3);
    CHECK(s.time.minStepsPerContact == 50);
    CHECK(s.particles.empty());
    CHECK(s.tools.empty());
    CHECK_FALSE(s.settle.enabled);
    CHECK(s.experiment.kind == ExperimentDef::Kind::None);
    CHECK(s.output.progressInterval == 2.0);
}

TEST_CASE("yaml_reader: did-you-mean matching") {
    CHECK(closestMatch("frction", {"restitution", "friction", "rolling_friction"}) == "friction");
    CHECK(closestMatch("Friction", {"friction"}) == "friction");
    CHECK(closestMatch("rolling", {"friction", "rolling_friction"}) == "rolling_friction");
    CHECK(closestMatch("colour", {"density", "poisson_ratio"}).empty());
}

TEST_CASE("yaml_reader: assigning a YamlNode rebinds it and leaves the YAML tree alone") {
    // yaml-cpp's Node::operator= overwrites the referenced node; YamlNode must not inherit that.
    YamlDocument doc = YamlDocument::fromString("a: 1\nb: 2\n", kFile);
    const YamlNode root = doc.root();
    YamlNode n = root.at("a", "");
    n = root.at("b", "");
    CHECK(n.path() == "b");
    CHECK(root.requireInt("a", "") == 1);
    CHECK(root.requireInt("b", "") == 2);
}

// ----- Dual-Rasp features: parts, carving, metrics, variants -----------------------------------------

TEST_CASE("scene error: a bad part parameter names its line in the scene") {
    const std::string text = with("    cylinder: {radius: 0.02, height: 0.015}",
                                  "    part:\n      type: cutter\n      teeth_per_roww: 8");
    const std::string message = errorOf(text);
    CHECK_CONTAINS(message, "teeth_per_roww");
    CHECK_CONTAINS(message, at(text, "teeth_per_roww"));
    CHECK_CONTAINS(message, "did you mean 'teeth_per_row'");
}

TEST_CASE("scene: an inline part spec makes a watertight mesh tool") {
    const std::string text = with("    cylinder: {radius: 0.02, height: 0.015}", "    part: {type: cutter, rows: 2}");
    const Scene s = parseSceneString(text, kFile);
    REQUIRE(s.tools[1].shape == ToolDef::Shape::Part);
    REQUIRE(s.tools[1].partMesh);
    CHECK(s.tools[1].partMesh->isWatertight());
    CHECK_CONTAINS(s.tools[1].partDescription, "2 rows x 12 teeth");
}

TEST_CASE("scene error: remove_inside names an unknown tool") {
    TempDir dir;
    dir.write("scenes/beds/settled.csv", "id,x,y,z,vx,vy,vz,wx,wy,wz,radius\n");
    const std::string text = with("  - fill:\n      material: zirconia\n      box: {min: [-0.02, -0.02, 0.03]",
                                  "  - file:\n      material: zirconia\n      path: beds/settled.csv\n"
                                  "      remove_inside: [cuter]\n  - fill:\n      material: "
                                  "zirconia\n      box: {min: [-0.02, -0.02, 0.03]");
    dir.write("scenes/s.yaml", text);
    try {
        loadScene((dir.path / "scenes/s.yaml").string());
        FAIL("expected an InputError");
    } catch (const InputError& e) {
        const std::string m = e.what();
        CHECK_CONTAINS(m, "'cuter'");
        CHECK_CONTAINS(m, "did you mean 'cutter'");
        CHECK_CONTAINS(m, "s.yaml:" + std::to_string(lineOf(text, "remove_inside")));
    }
}

TEST_CASE("scene error: metrics block keys are checked with located messages") {
    const std::string metrics =
        "metrics:\n  window: {start: 0.0, stop: 0.1}\n  surface: {point: [0, 0, 0.04], normal: [0, 0, 1]}\n"
        "  frame: {forward: [1, 0, 0], up: [0, 0, 1]}\n  ground_height: 0.0\n";
    const std::string ok = kScene + metrics;
    const Scene s = parseSceneString(ok, kFile);
    CHECK(s.metrics.enabled);
    CHECK(s.metrics.windowStop == 0.1);
    CHECK(s.metrics.bins == 30);

    const std::string skew = with("forward: [1, 0, 0], up: [0, 0, 1]", "forward: [1, 0, 1], up: [0, 0, 1]", ok);
    const std::string m1 = errorOf(skew);
    CHECK_CONTAINS(m1, "metrics.frame.forward");
    CHECK_CONTAINS(m1, "perpendicular");

    const std::string typo = with("  ground_height: 0.0", "  ground_heigth: 0.0", ok);
    CHECK_CONTAINS(errorOf(typo), "did you mean 'ground_height'");

    const std::string badArm = ok + "  arm_tools: [plate, cuter]\n";
    CHECK_CONTAINS(errorOf(badArm), "did you mean 'cutter'");
}

TEST_CASE("scene: a variant extends its base and an error in its set names the variant's line") {
    TempDir dir;
    dir.write("scenes/base.yaml", kScene);
    dir.write("scenes/variant.yaml", "extends: base.yaml\nset:\n  name: light\n  gravity: [0, 0, -0.1134]\n");
    const Scene v = loadScene((dir.path / "scenes/variant.yaml").string());
    CHECK(v.name == "light");
    CHECK(v.gravity == Vec3(0, 0, -0.1134));
    CHECK(v.time.dt == 1e-6);  // from the base

    dir.write("scenes/bad.yaml", "extends: base.yaml\nset:\n  name: bad\n  time.dt: -1\n");
    try {
        loadScene((dir.path / "scenes/bad.yaml").string());
        FAIL("expected an InputError");
    } catch (const InputError& e) {
        const std::string m = e.what();
        CHECK_CONTAINS(m, "bad.yaml:4");
        CHECK_CONTAINS(m, "time.dt");
    }
    dir.write("scenes/orphan.yaml", "extends: nowhere.yaml\n");
    try {
        loadScene((dir.path / "scenes/orphan.yaml").string());
        FAIL("expected an InputError");
    } catch (const InputError& e) {
        CHECK_CONTAINS(std::string(e.what()), "nowhere.yaml");
    }
}
