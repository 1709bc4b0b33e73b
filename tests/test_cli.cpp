// The `sandbox` command line (sandbox/cli/command_line.h), parsed in-process: help, values, errors.
#include <doctest/doctest.h>

#include <map>
#include <string>
#include <vector>

#include "sandbox/cli/command_line.h"

using rasp::cli::CommandLine;
using rasp::cli::ParseOutcome;
using rasp::cli::parseCommandLine;

namespace {

struct Parsed {
    CommandLine cl;
    ParseOutcome outcome;
};

Parsed parse(const std::vector<std::string>& args) {
    Parsed p;
    p.outcome = parseCommandLine(args, p.cl);
    return p;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

/// A command line that must be refused: exit code 2, nothing to run, and the message names every `part`.
void checkRejected(const std::vector<std::string>& args, const std::vector<std::string>& parts) {
    std::string line;
    for (const std::string& a : args) line += a + " ";
    const Parsed p = parse(args);
    CHECK_MESSAGE(!p.outcome.run, line);
    CHECK_MESSAGE(p.outcome.exitCode == 2, line);
    for (const std::string& part : parts) CHECK_MESSAGE(contains(p.outcome.error, part), line << "-> " << p.outcome.error);
}

}  // namespace

TEST_CASE("cli: --help of the program and of every command exits 0 and lists the options") {
    const Parsed top = parse({"--help"});
    CHECK(top.outcome.exitCode == 0);
    CHECK_FALSE(top.outcome.run);
    for (const char* c : {"run", "check", "compare", "render", "sweep", "track", "diagnose", "make-cutter", "export", "import", "version"})
        CHECK_MESSAGE(contains(top.outcome.output, c), c);
    CHECK(contains(top.outcome.output, "--version"));

    const std::map<std::string, std::vector<std::string>> options = {
        {"run", {"SCENE", "-o,--out", "--set", "--resume", "--quiet"}},
        {"check", {"SCENE", "--set"}},
        {"compare", {"DESIGNS", "-o,--out", "--set", "--reuse", "--resamples", "--quiet"}},
        {"render", {"RUN_DIR", "-o,--out", "--cameras", "--set", "--camera", "--no-video", "--quiet"}},
        {"sweep", {"SWEEP", "-o,--out", "-j,--jobs", "--set", "--max-cases", "--no-plots", "--list", "--quiet"}},
        {"diagnose", {"MEASUREMENT", "-o,--out", "--resamples", "--seed", "--no-plots", "--quiet"}},
        {"make-cutter", {"SPEC", "-o,--out", "--set"}},
        {"track", {"INPUT", "-o,--out", "--camera", "--fps", "--exposure-s", "--plane-x", "--plane-y", "--plane-z",
                   "--plane", "--forward", "--up", "--surface", "--surface-z", "--surface-bounds", "--threshold",
                   "--sigma", "--min-area", "--separation", "--dark", "--both", "--roi", "--gate", "--max-step",
                   "--max-gap", "--min-length", "--bridge-gap", "--bridge-growth", "--fit-frames", "--bins",
                   "--background-frames", "--no-overlay", "--overlay-fps", "--quiet"}},
    };
    for (const auto& [command, names] : options) {
        for (const char* help : {"--help", "-h"}) {
            const Parsed p = parse({command, help});
            CHECK_MESSAGE(p.outcome.exitCode == 0, command);
            CHECK_FALSE(p.outcome.run);
            CHECK_MESSAGE(contains(p.outcome.output, "Usage: sandbox " + command), command);
            for (const std::string& n : names) CHECK_MESSAGE(contains(p.outcome.output, n), command << " " << n);
        }
    }
}

TEST_CASE("cli: --version and the version command") {
    const Parsed flag = parse({"--version"});
    CHECK(flag.outcome.exitCode == 0);
    CHECK_FALSE(flag.outcome.run);
    CHECK(contains(flag.outcome.output, "rasp-dem "));
    const Parsed command = parse({"version"});
    CHECK(command.outcome.run);
    CHECK(command.cl.command == "version");
}

TEST_CASE("cli: malformed numbers are refused, naming the option and what was found") {
    checkRejected({"sweep", "s.yaml", "-o", "out", "-j", "3x"}, {"--jobs", "3x", "integer"});
    checkRejected({"sweep", "s.yaml", "-o", "out", "--jobs", "-1"}, {"--jobs", "-1"});
    checkRejected({"sweep", "s.yaml", "-o", "out", "-j", "0"}, {"--jobs", "'0'"});
    checkRejected({"sweep", "s.yaml", "-o", "out", "--max-cases", "1e3"}, {"--max-cases", "1e3"});
    checkRejected({"compare", "a.yaml", "b.yaml", "-o", "out", "--resamples", "abc"}, {"--resamples", "abc"});
    checkRejected({"compare", "a.yaml", "b.yaml", "-o", "out", "--resamples", "50"}, {"--resamples", "100", "50"});
    checkRejected({"diagnose", "m.yaml", "-o", "out", "--resamples", "abc"}, {"--resamples", "abc"});
    checkRejected({"diagnose", "m.yaml", "-o", "out", "--seed", "-3"}, {"--seed", "-3"});
    const std::vector<std::string> track = {"track", "frames", "--camera", "c.yaml", "-o", "out", "--plane-y", "0"};
    auto withTrack = [&track](std::vector<std::string> more) {
        std::vector<std::string> a = track;
        a.insert(a.end(), more.begin(), more.end());
        return a;
    };
    checkRejected(withTrack({"--fps", "abc"}), {"--fps", "abc"});
    checkRejected(withTrack({"--fps", "-5"}), {"--fps", "-5"});
    checkRejected(withTrack({"--fps", "5000", "--min-area", "2.5"}), {"--min-area", "2.5"});
    checkRejected(withTrack({"--fps", "5000", "--background-frames", "4"}), {"--background-frames", "odd"});
    checkRejected(withTrack({"--fps", "5000", "--roi", "0,0,10"}), {"--roi", "0,0,10"});
    checkRejected(withTrack({"--fps", "5000", "--forward", "1,0,x"}), {"--forward", "1,0,x"});
    checkRejected(withTrack({"--fps", "5000", "--plane-z", "0"}), {"one measurement plane"});
    checkRejected(withTrack({"--fps", "nan"}), {"--fps", "nan"});
}

TEST_CASE("cli: unknown options, unknown commands and missing arguments are refused") {
    checkRejected({"compare", "a.yaml", "b.yaml", "-o", "out", "--gat"}, {"--gat", "sandbox compare --help"});
    checkRejected({"run", "s.yaml", "-o", "out", "--jobs", "2"}, {"--jobs"});
    checkRejected({"diagnose", "m.yaml", "-o", "out", "--set", "a=1"}, {"--set"});
    checkRejected({"--bogus"}, {"--bogus"});
    checkRejected({"frobnicate"}, {"unknown command", "frobnicate"});
    checkRejected({}, {"Usage: sandbox"});
    checkRejected({"run", "s.yaml"}, {"--out", "required"});
    checkRejected({"run", "-o", "out"}, {"SCENE", "required"});
    checkRejected({"run", "a.yaml", "b.yaml", "-o", "out"}, {"b.yaml"});
    checkRejected({"compare", "a.yaml", "-o", "out"}, {"DESIGNS", "2"});
    checkRejected({"sweep", "s.yaml", "-j"}, {"--jobs"});
    checkRejected({"make-cutter", "spec.yaml"}, {"--out"});
    checkRejected({"make-cutter", "-o", "x.stl"}, {"SPEC"});
    checkRejected({"track", "frames", "--camera", "c.yaml", "-o", "out", "--plane-y", "0"}, {"--fps"});
    checkRejected({"track", "frames", "--camera", "c.yaml", "-o", "out", "--fps", "5000"}, {"plane"});
    checkRejected({"track", "frames", "-o", "out", "--fps", "5000", "--plane-y", "0"}, {"--camera"});
    // The program itself: the same refusal, as its exit code, without running anything.
    const char* argv[] = {"sandbox", "sweep", "s.yaml", "-o", "out", "-j", "3x"};
    CHECK(rasp::cli::runCommandLine(7, argv) == 2);
}

TEST_CASE("cli: export liggghts and import liggghts") {
    Parsed e = parse({"export", "liggghts", "s.yaml", "-o", "deck", "--set", "time.dt=1e-6", "--quiet"});
    REQUIRE(e.outcome.run);
    CHECK(e.cl.command == "export");
    CHECK(e.cl.exportLiggghts.scenePath == "s.yaml");
    CHECK(e.cl.exportLiggghts.outDir == "deck");
    CHECK(e.cl.exportLiggghts.overrides == std::vector<std::string>{"time.dt=1e-6"});
    CHECK(e.cl.exportLiggghts.quiet);
    Parsed i = parse({"import", "liggghts", "scenes", "-o", "out", "--no-plots"});
    REQUIRE(i.outcome.run);
    CHECK(i.cl.command == "import");
    CHECK(i.cl.importLiggghts.exportDir == "scenes");
    CHECK(i.cl.importLiggghts.outDir == "out");
    CHECK_FALSE(i.cl.importLiggghts.plots);
    for (const char* c : {"export", "import"}) {
        const Parsed h = parse({c, "liggghts", "--help"});
        CHECK(h.outcome.exitCode == 0);
        CHECK_MESSAGE(contains(h.outcome.output, std::string("Usage: sandbox ") + c + " liggghts"), h.outcome.output);
        CHECK(contains(h.outcome.output, "-o,--out"));
    }
    checkRejected({"export", "liggghts", "s.yaml"}, {"--out", "required"});
    checkRejected({"export", "s.yaml", "-o", "deck"}, {"subcommand is required", "sandbox export --help"});  // no format
    checkRejected({"import", "liggghts", "no_such_folder", "-o", "out"}, {"no_such_folder"});
}

TEST_CASE("cli: valid command lines fill the options structs") {
    Parsed p = parse({"run", "scene.yaml", "-o", "out", "--set", "time.duration=0.1", "--set=tools.0.x=1", "--resume",
                      "--quiet"});
    REQUIRE(p.outcome.run);
    CHECK(p.cl.command == "run");
    CHECK(p.cl.run.scenePath == "scene.yaml");
    CHECK(p.cl.run.outDir == "out");
    CHECK(p.cl.run.overrides == std::vector<std::string>{"time.duration=0.1", "tools.0.x=1"});
    CHECK(p.cl.run.resume);
    CHECK(p.cl.run.quiet);

    // A --set takes one word: the scene after it is the scene, not a second override.
    p = parse({"run", "--set", "a=1", "scene.yaml", "--out", "o2"});
    REQUIRE(p.outcome.run);
    CHECK(p.cl.run.scenePath == "scene.yaml");
    CHECK(p.cl.run.overrides == std::vector<std::string>{"a=1"});
    CHECK_FALSE(p.cl.run.resume);

    p = parse({"check", "scene.yaml", "--set", "a=1"});
    REQUIRE(p.outcome.run);
    CHECK(p.cl.check.scenePath == "scene.yaml");
    CHECK(p.cl.check.overrides == std::vector<std::string>{"a=1"});

    p = parse({"compare", "a.yaml", "b.yaml", "runs/c", "-o", "cmp", "--reuse", "--resamples", "500", "--set", "k=v"});
    REQUIRE(p.outcome.run);
    CHECK(p.cl.compare.scenes == std::vector<std::string>{"a.yaml", "b.yaml", "runs/c"});
    CHECK(p.cl.compare.outDir == "cmp");
    CHECK(p.cl.compare.reuse);
    CHECK(p.cl.compare.resamples == 500);
    CHECK(p.cl.compare.overrides == std::vector<std::string>{"k=v"});
    CHECK_FALSE(p.cl.compare.quiet);

    p = parse({"sweep", "s.yaml", "-o", "sw", "-j2", "--max-cases", "010", "--no-plots", "--list"});
    REQUIRE(p.outcome.run);
    CHECK(p.cl.sweep.sweepPath == "s.yaml");
    CHECK(p.cl.sweep.jobs == 2);
    CHECK(p.cl.sweep.maxCases == 10);  // decimal, not octal
    CHECK_FALSE(p.cl.sweep.plots);
    CHECK(p.cl.sweep.listOnly);
    CHECK(p.cl.sweep.sandboxExe.empty());
    p = parse({"sweep", "s.yaml", "-o", "sw", "--jobs", "3", "-j", "4"});  // the last one counts, as before
    REQUIRE(p.outcome.run);
    CHECK(p.cl.sweep.jobs == 4);
    CHECK(p.cl.sweep.plots);
    CHECK(p.cl.sweep.maxCases == 0);

    p = parse({"diagnose", "m.yaml", "-o", "d", "--resamples", "300", "--seed", "18446744073709551615", "--no-plots"});
    REQUIRE(p.outcome.run);
    CHECK(p.cl.diagnose.measurementPath == "m.yaml");
    CHECK(p.cl.diagnose.resamples == 300);
    CHECK(p.cl.diagnose.seed == 18446744073709551615ULL);
    CHECK_FALSE(p.cl.diagnose.plots);

    p = parse({"render", "runs/r", "--camera", "side", "--camera", "top", "--cameras", "cams.yaml", "--no-video",
               "--set", "cameras.0.fps=100"});
    REQUIRE(p.outcome.run);
    CHECK(p.cl.render.runDir == "runs/r");
    CHECK(p.cl.render.outDir.empty());
    CHECK(p.cl.render.only == std::vector<std::string>{"side", "top"});
    CHECK(p.cl.render.camerasFile == "cams.yaml");
    CHECK_FALSE(p.cl.render.video);
    CHECK(p.cl.render.overrides == std::vector<std::string>{"cameras.0.fps=100"});

    p = parse({"make-cutter", "spec.yaml", "-o", "c.stl", "--set", "teeth_per_row=6"});
    REQUIRE(p.outcome.run);
    CHECK(p.cl.makeCutter.specPath == "spec.yaml");
    CHECK(p.cl.makeCutter.outPath == "c.stl");
    CHECK(p.cl.makeCutter.overrides == std::vector<std::string>{"teeth_per_row=6"});
}

TEST_CASE("cli: track options fill TrackOptions") {
    Parsed p = parse({"track", "clip.mp4", "--camera", "cal.yaml", "-o", "t", "--fps", "5000", "--exposure-s", "5e-5",
                      "--plane-y", "-0.5", "--surface-z", "0.038", "--surface-bounds", "-1,-1,0,1,1,0.1", "--forward",
                      "0,1,0", "--threshold", "12", "--min-area", "10", "--separation", "3", "--dark", "--roi",
                      "1,2,30,40", "--gate", "4", "--max-gap", "0", "--min-length", "4", "--fit-frames", "6", "--bins",
                      "20", "--background-frames", "11", "--no-overlay", "--overlay-fps", "25", "--quiet"});
    REQUIRE_MESSAGE(p.outcome.run, p.outcome.error);
    const rasp::TrackOptions& o = p.cl.track;
    CHECK(o.input == "clip.mp4");
    CHECK(o.calibration == "cal.yaml");
    CHECK(o.outDir == "t");
    CHECK(o.fps == 5000);
    CHECK(o.exposureS == 5e-5);
    CHECK(o.havePlane);
    CHECK(o.plane.normal == rasp::Vec3::UnitY());
    CHECK(o.plane.point.y() == -0.5);
    CHECK(o.haveSurface);
    CHECK(o.surface.point.z() == 0.038);
    CHECK(o.haveBounds);
    CHECK(o.surfaceBounds.hi.z() == 0.1);
    CHECK(o.forward == rasp::Vec3::UnitY());
    CHECK(o.up == rasp::Vec3::UnitZ());
    CHECK(o.detect.threshold == 12);
    CHECK(o.detect.minArea == 10);
    CHECK(o.detect.separation == 3);
    CHECK(o.detect.polarity == rasp::DetectOptions::Polarity::Dark);
    CHECK(o.detect.roi[0] == 1);
    CHECK(o.detect.roi[3] == 40);
    CHECK(o.link.gate == 4);
    CHECK(o.link.maxGap == 0);
    CHECK(o.link.minLength == 4);
    CHECK(o.fitFrames == 6);
    CHECK(o.bins == 20);
    CHECK(o.backgroundFrames == 11);
    CHECK_FALSE(o.overlay);
    CHECK(o.overlayFps == 25);
    CHECK(o.quiet);

    // Defaults stay the struct's.
    p = parse({"track", "frames", "--camera", "cal.yaml", "-o", "t", "--fps", "2000", "--plane", "0,0,0,0,2,0"});
    REQUIRE(p.outcome.run);
    const rasp::TrackOptions defaults;
    CHECK(p.cl.track.plane.normal == rasp::Vec3::UnitY());
    CHECK(p.cl.track.link.gate == defaults.link.gate);
    CHECK(p.cl.track.backgroundFrames == defaults.backgroundFrames);
    CHECK(p.cl.track.detect.polarity == rasp::DetectOptions::Polarity::Bright);
    CHECK(p.cl.track.overlay);
    CHECK_FALSE(p.cl.track.haveSurface);
}
