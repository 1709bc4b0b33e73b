// sandbox: the rasp-dem command line.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

#include "render/frames/render_command.h"
#include "sandbox/core/build_info.h"
#include "sandbox/geometry/bullet_settings.h"
#include "sandbox/compare/compare_command.h"
#include "sandbox/diagnose/diagnose_command.h"
#include "sandbox/geometry/part_generator.h"
#include "sandbox/core/errors.h"
#include "sandbox/run/run_command.h"
#include "sandbox/sweep/sweep_command.h"
#include "sandbox/track/track_command.h"

namespace {
const char* kUsage =
    "usage: sandbox run SCENE.yaml -o OUT [--set key.path=value]... [--resume] [--quiet]\n"
    "       sandbox check SCENE.yaml [--set key.path=value]...\n"
    "       sandbox compare A B [C...] -o OUT [--set key.path=value]... [--reuse]   (scene files or results folders)\n"
    "                       [--resamples N] [--quiet]\n"
    "       sandbox render RUN_DIR [-o OUT] [--cameras FILE.yaml] [--set cameras.N.key=value]... [--camera NAME]...\n"
    "                      [--no-video] [--quiet]\n"
    "       sandbox sweep SWEEP.yaml -o OUT [-j N] [--set key.path=value]... [--max-cases N] [--no-plots]\n"
    "                     [--list] [--quiet]        (also under mpirun: cases shared among the ranks)\n"
    "       sandbox track VIDEO_OR_FRAME_DIR --camera CALIBRATION.yaml -o OUT --fps F --plane-y Y [options]\n"
    "       sandbox diagnose MEASUREMENT.yaml -o OUT [--resamples N] [--seed S] [--no-plots] [--quiet]\n"
    "       sandbox make-cutter SPEC.yaml -o OUT.stl\n"
    "       sandbox version\n"
    "\n"
    "run      run a scene; writes summary.json, particles_final.csv, VTK series (particles.pvd,\n"
    "         tool_NAME.pvd), tool_loads.csv and restart files into OUT\n"
    "--set    override any scene key, e.g. --set time.duration=0.1 --set tools.0.motion.rotation.rpm=1000\n"
    "--resume continue from the newest restart file in OUT/restart (same scene and --set options)\n"
    "check    validate a scene, build its world and print particle count and time-step limits\n"
    "compare  run two or more designs (the first is the baseline) into OUT/NAME and write OUT/compare.md,\n"
    "         compare.json and plots: metric deltas with bootstrap confidence intervals, capture, loads;\n"
    "         --reuse keeps designs that already have OUT/NAME/metrics.json\n"
    "         a results folder (a run's output, or sandbox track's) is compared as it is, not run\n"
    "render   render a run's frames again from the states it saved (RUN_DIR/frames/states), with its cameras\n"
    "         (RUN_DIR/frames/states/cameras.yaml) or changed ones; writes OUT/CAMERA/frame_*.png,\n"
    "         calibration.yaml and OUT/CAMERA.mp4 (OUT defaults to RUN_DIR/render)\n"
    "sweep    sensitivity analysis (docs/sensitivity.md): runs every case of the sweep into OUT/cases/ (-j at\n"
    "         once; finished cases are skipped, so a re-run resumes), then writes OUT/sensitivity.md, .json,\n"
    "         cases.csv and plots; --max-cases N stops after N new cases (exit 3; run again to continue);\n"
    "         --list prints the cases (name and --set options) without running them\n"
    "track    particle tracking in high-speed footage (MP4/AVI or PNG frames): OUT/tracks.csv (flow_tracks),\n"
    "         metrics.json/csv as a run's, detections.csv, overlay.mp4; options in docs/tracker.md\n"
    "diagnose measured data (drop tests) vs the simulation: where it disagrees, the likely physical cause\n"
    "         (none, restitution_offset, velocity_dependent_restitution, air_drag or unexplained), the fitted\n"
    "         extension and its held-out gain; writes OUT/diagnosis.json, diagnosis.md and plots\n"
    "make-cutter  generate a part (type: cutter, cup or guide) from a spec file as a binary STL in mm\n";

/// Options that run and compare share: -o/--out DIR, --set K=V (or --set=K=V), --quiet. Returns true if
/// argv[a] is one of them (a then points at its last word); `error` is set for a missing value.
bool sharedOption(int argc, char** argv, int& a, std::string& out, std::vector<std::string>& sets, bool& quiet,
                  std::string& error) {
    const std::string s = argv[a];
    if (s == "-o" || s == "--out") {
        if (++a >= argc) error = "-o needs a directory";
        else out = argv[a];
    } else if (s == "--set") {
        if (++a >= argc) error = "--set needs key.path=value";
        else sets.push_back(argv[a]);
    } else if (s.rfind("--set=", 0) == 0) {
        sets.push_back(s.substr(6));
    } else if (s == "--quiet") {
        quiet = true;
    } else {
        return false;
    }
    return true;
}

int usage(const char* why) {
    if (why) std::fprintf(stderr, "sandbox: %s\n\n", why);
    std::fputs(kUsage, stderr);
    return 2;
}
}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) return usage(nullptr);
    const std::string cmd = argv[1];
    try {
        std::string why;
        if (!rasp::bulletPrecisionSelfCheck(&why)) {
            std::fprintf(stderr, "sandbox: Bullet precision self-check failed: %s\n", why.c_str());
            return 3;
        }
        if (cmd == "version") {
            std::printf("rasp-dem %s\n", rasp::gitVersion());
            return 0;
        }
        if (cmd == "check") {
            std::string scene;
            std::vector<std::string> sets;
            for (int a = 2; a < argc; ++a) {
                const std::string s = argv[a];
                if (s == "--set" && a + 1 < argc) sets.push_back(argv[++a]);
                else if (scene.empty() && s[0] != '-') scene = s;
                else return usage(("unexpected argument '" + s + "'").c_str());
            }
            if (scene.empty()) return usage("check needs a scene file");
            return rasp::checkScene(scene, sets);
        }
        if (cmd == "track") return rasp::trackCommand(std::vector<std::string>(argv + 2, argv + argc));
        if (cmd == "make-cutter") return rasp::makePartCommand(std::vector<std::string>(argv + 2, argv + argc));
        if (cmd == "compare") {
            rasp::CompareOptions o;
            for (int a = 2; a < argc; ++a) {
                const std::string s = argv[a];
                std::string error;
                if (sharedOption(argc, argv, a, o.outDir, o.overrides, o.quiet, error)) {
                    if (!error.empty()) return usage(error.c_str());
                } else if (s == "--resamples") {
                    if (++a >= argc) return usage("--resamples needs a number");
                    o.resamples = std::atoi(argv[a]);
                    if (o.resamples < 100) return usage("--resamples needs a number >= 100");
                } else if (s == "--reuse") {
                    o.reuse = true;
                } else if (!s.empty() && s[0] == '-') {
                    return usage(("unknown option '" + s + "'").c_str());
                } else {
                    o.scenes.push_back(s);
                }
            }
            if (o.scenes.size() < 2) return usage("compare needs at least two scene files or results folders");
            if (o.outDir.empty()) return usage("compare needs -o OUT");
            return rasp::compareCommand(o);
        }
        if (cmd == "diagnose") {
            rasp::DiagnoseOptions o;
            std::vector<std::string> sets;
            for (int a = 2; a < argc; ++a) {
                const std::string s = argv[a];
                std::string error;
                if (sharedOption(argc, argv, a, o.outDir, sets, o.quiet, error)) {
                    if (!error.empty()) return usage(error.c_str());
                    if (!sets.empty()) return usage("diagnose takes no --set (the measurement file names the scene)");
                } else if (s == "--resamples") {
                    if (++a >= argc) return usage("--resamples needs a number");
                    o.resamples = std::atoi(argv[a]);
                    if (o.resamples < 100) return usage("--resamples needs a number >= 100");
                } else if (s == "--seed") {
                    if (++a >= argc) return usage("--seed needs a number");
                    o.seed = std::strtoull(argv[a], nullptr, 10);
                } else if (s == "--no-plots") {
                    o.plots = false;
                } else if (!s.empty() && s[0] == '-') {
                    return usage(("unknown option '" + s + "'").c_str());
                } else if (o.measurementPath.empty()) {
                    o.measurementPath = s;
                } else {
                    return usage(("unexpected argument '" + s + "'").c_str());
                }
            }
            if (o.measurementPath.empty()) return usage("diagnose needs a measurement file");
            if (o.outDir.empty()) return usage("diagnose needs -o OUT");
            return rasp::diagnoseCommand(o);
        }
        if (cmd == "sweep") {
            rasp::SweepOptions o;
            bool noPlots = false;
            for (int a = 2; a < argc; ++a) {
                const std::string s = argv[a];
                std::string error;
                if (sharedOption(argc, argv, a, o.outDir, o.overrides, o.quiet, error)) {
                    if (!error.empty()) return usage(error.c_str());
                } else if (s == "-j" || s == "--max-cases") {
                    if (++a >= argc || std::atoi(argv[a]) < 1) return usage((s + " needs a number >= 1").c_str());
                    (s == "-j" ? o.jobs : o.maxCases) = std::atoi(argv[a]);
                } else if (s == "--no-plots") {
                    noPlots = true;
                } else if (s == "--list") {
                    o.listOnly = true;
                } else if (!s.empty() && s[0] == '-') {
                    return usage(("unknown option '" + s + "'").c_str());
                } else if (o.sweepPath.empty()) {
                    o.sweepPath = s;
                } else {
                    return usage(("unexpected argument '" + s + "'").c_str());
                }
            }
            o.plots = !noPlots;
            if (o.sweepPath.empty()) return usage("sweep needs a sweep file");
            if (o.outDir.empty()) return usage("sweep needs -o OUT");
            return rasp::sweepCommand(o);
        }
        if (cmd == "render") {
            rasp::RenderOptions o;
            for (int a = 2; a < argc; ++a) {
                const std::string s = argv[a];
                std::string error;
                if (sharedOption(argc, argv, a, o.outDir, o.overrides, o.quiet, error)) {
                    if (!error.empty()) return usage(error.c_str());
                } else if (s == "--cameras") {
                    if (++a >= argc) return usage("--cameras needs a YAML file");
                    o.camerasFile = argv[a];
                } else if (s == "--camera") {
                    if (++a >= argc) return usage("--camera needs a camera name");
                    o.only.push_back(argv[a]);
                } else if (s == "--no-video") {
                    o.video = false;
                } else if (!s.empty() && s[0] == '-') {
                    return usage(("unknown option '" + s + "'").c_str());
                } else if (o.runDir.empty()) {
                    o.runDir = s;
                } else {
                    return usage(("unexpected argument '" + s + "'").c_str());
                }
            }
            if (o.runDir.empty()) return usage("render needs the output folder of a run");
            return rasp::renderCommand(o);
        }
        if (cmd == "run") {
            rasp::RunOptions o;
            for (int a = 2; a < argc; ++a) {
                const std::string s = argv[a];
                std::string error;
                if (sharedOption(argc, argv, a, o.outDir, o.overrides, o.quiet, error)) {
                    if (!error.empty()) return usage(error.c_str());
                } else if (s == "--resume") {
                    o.resume = true;
                } else if (!s.empty() && s[0] == '-') {
                    return usage(("unknown option '" + s + "'").c_str());
                } else if (o.scenePath.empty()) {
                    o.scenePath = s;
                } else {
                    return usage(("unexpected argument '" + s + "'").c_str());
                }
            }
            if (o.scenePath.empty()) return usage("run needs a scene file");
            if (o.outDir.empty()) return usage("run needs -o OUT");
            return rasp::runScene(o);
        }
        return usage(("unknown command '" + cmd + "'").c_str());
    } catch (const rasp::InputError& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
}
