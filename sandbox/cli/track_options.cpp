// `sandbox track`: its options (sandbox/track/track_command.h, docs/tracker.md).
#include <cmath>
#include <functional>
#include <sstream>

#include "sandbox/cli/command_options.h"
#include "sandbox/core/errors.h"
#include "sandbox/track/track_camera.h"

namespace rasp::cli {

namespace {

/// Comma-separated finite numbers, or a message naming `option` and the text.
std::vector<double> numberList(const std::string& option, const std::string& value, const std::string& expected) {
    try {
        return parseNumberList(option, value);
    } catch (const InputError&) {
        badCommandLine(option + ": expected " + expected + ", found '" + value + "'");
    }
}

/// An option whose text is turned into a value by `convert` after parsing; the track layer's own
/// readers (parsePlaneOption) throw InputError, which becomes a command-line error here.
CLI::Option* addConverted(CLI::App& cmd, const std::string& name, const std::string& type, const std::string& help,
                          std::function<void(const std::string&)> convert) {
    return cmd
        .add_option_function<std::string>(
            name,
            [convert](const std::string& v) {
                try {
                    convert(v);
                } catch (const InputError& e) {
                    badCommandLine(e.what());
                }
            },
            help)
        ->type_name(type);
}

/// The camera, the plane and the flow frame: what maps pixels to metres.
void addGeometry(CLI::App& cmd, TrackOptions& o) {
    cmd.add_option("--camera", o.calibration, "camera calibration file (OpenCV YAML, as a run writes)")
        ->type_name("CALIBRATION.yaml")
        ->required();
    cmd.add_option("--fps", o.fps, "the camera's frame rate [1/s] (a video's own rate is often the playback rate)")
        ->check(positiveNumber())
        ->required();
    cmd.add_option("--exposure-s", o.exposureS, "exposure [s]; frame times are put at its middle")
        ->check(numberAtLeastZero())
        ->capture_default_str();
    for (const char* axis : {"x", "y", "z"}) {
        const std::string name = std::string("--plane-") + axis;
        addConverted(cmd, name, "COORD", std::string("measurement plane ") + axis + " = COORD [m]",
                                      [&o, name](const std::string& v) {
                                          o.plane = parsePlaneOption(name, v);
                                          o.havePlane = true;
                                      });
    }
    addConverted(cmd, "--plane", "PX,PY,PZ,NX,NY,NZ", "measurement plane: a point [m] and a normal",
                 [&o](const std::string& v) {
                     o.plane = parsePlaneOption("--plane", v);
                     o.havePlane = true;
                 });
    auto frameAxis = [&cmd](const std::string& name, Vec3& axis, const std::string& help) {
        addConverted(cmd, name, "X,Y,Z", help, [&axis, name](const std::string& v) {
            const std::vector<double> x = numberList(name, v, "x,y,z");
            if (x.size() != 3) badCommandLine(name + ": expected x,y,z, found '" + v + "'");
            axis = Vec3(x[0], x[1], x[2]);
        });
    };
    frameAxis("--forward", o.forward, "flow frame's forward axis, as the scene's metrics block (default 1,0,0)");
    frameAxis("--up", o.up, "flow frame's up axis (default 0,0,1)");
}

/// The measurement surface the metrics are taken at (optional; as a scene's metrics.surface).
void addSurface(CLI::App& cmd, TrackOptions& o) {
    for (const char* name : {"--surface", "--surface-x", "--surface-y", "--surface-z"}) {
        const std::string n = name;
        const bool axis = n != "--surface";
        addConverted(cmd, n, axis ? "COORD" : "PX,PY,PZ,NX,NY,NZ",
                     axis ? "measurement surface normal to " + n.substr(10) + " at COORD [m]"
                          : "measurement surface: a point [m] and a normal",
                     [&o, n](const std::string& v) {
                         o.surface = parsePlaneOption(n, v);
                         o.haveSurface = true;
                     });
    }
    addConverted(cmd, "--surface-bounds", "X0,Y0,Z0,X1,Y1,Z1", "crossings outside this box are not counted [m]",
                 [&o](const std::string& v) {
                     const std::string want = "x0,y0,z0,x1,y1,z1 [m] with min <= max";
                     const std::vector<double> b = numberList("--surface-bounds", v, want);
                     if (b.size() != 6 || b[0] > b[3] || b[1] > b[4] || b[2] > b[5])
                         badCommandLine("--surface-bounds: expected " + want + ", found '" + v + "'");
                     o.surfaceBounds = {Vec3(b[0], b[1], b[2]), Vec3(b[3], b[4], b[5])};
                     o.haveBounds = true;
                 });
}

/// Detection (sandbox/track/track_detect.h).
void addDetection(CLI::App& cmd, DetectOptions& d) {
    cmd.add_option("--threshold", d.threshold, "absolute detection threshold [grey levels] (default: --sigma x noise)")
        ->check(positiveNumber());
    cmd.add_option("--sigma", d.sigmaFactor, "threshold in units of the frame's noise sigma")
        ->check(positiveNumber())
        ->capture_default_str();
    cmd.add_option("--min-area", d.minArea, "smaller detections are noise [px]")
        ->transform(integerAtLeast(1))
        ->capture_default_str();
    cmd.add_option("--separation", d.separation, "maxima closer than this are one particle [px]; 0 = no splitting")
        ->check(numberAtLeastZero())
        ->capture_default_str();
    cmd.add_flag_callback("--dark", [&d] { d.polarity = DetectOptions::Polarity::Dark; },
                          "particles darker than the background");
    cmd.add_flag_callback("--both", [&d] { d.polarity = DetectOptions::Polarity::Both; }, "particles brighter or darker");
    addConverted(cmd, "--roi", "X0,Y0,X1,Y1", "search only columns x0..x1-1, rows y0..y1-1 [px]",
                 [&d](const std::string& v) {
                     const std::string want = "x0,y0,x1,y1 [px] with 0 <= x0 < x1 and 0 <= y0 < y1 (integers)";
                     const std::vector<double> r = numberList("--roi", v, want);
                     bool ok = r.size() == 4 && r[2] > r[0] && r[3] > r[1];
                     for (double x : r) ok = ok && x >= 0 && x <= 1e9 && x == std::floor(x);
                     if (!ok) badCommandLine("--roi: expected " + want + ", found '" + v + "'");
                     for (int k = 0; k < 4; ++k) d.roi[k] = int(r[size_t(k)]);
                 });
}

/// Linking (sandbox/track/track_link.h) and the metrics taken from the tracks.
void addLinking(CLI::App& cmd, TrackOptions& o) {
    LinkOptions& l = o.link;
    cmd.add_option("--gate", l.gate, "max distance from an established track's prediction [px]")
        ->check(positiveNumber())
        ->capture_default_str();
    cmd.add_option("--max-step", l.maxStep,
                   "max displacement of a new track's second point [px/frame]; not given: derived from the footage, "
                   "starting from this value")
        ->check(positiveNumber())
        ->each([&o](const std::string&) { o.deriveMaxStep = false; })
        ->capture_default_str();
    cmd.add_option("--max-gap", l.maxGap, "frames a track may go undetected")->transform(integerAtLeast(0))->capture_default_str();
    cmd.add_option("--min-length", l.minLength, "shorter tracks are dropped [points]")
        ->transform(integerAtLeast(2))
        ->capture_default_str();
    cmd.add_option("--bridge-gap", l.bridgeGap, "gap closing: max frames between two tracks; 0 = off")
        ->transform(integerAtLeast(0))
        ->capture_default_str();
    cmd.add_option("--bridge-growth", l.bridgeGrowth, "gap closing: gate growth per frame of gap [px/frame]")
        ->check(numberAtLeastZero())
        ->capture_default_str();
    cmd.add_option("--fit-frames", o.fitFrames, "points of a track's velocity fit")
        ->transform(integerAtLeast(2))
        ->capture_default_str();
    cmd.add_option("--bins", o.bins, "histogram bins in metrics.json")->transform(integerAtLeast(1))->capture_default_str();
    cmd.add_option("--background-frames", o.backgroundFrames, "frames in the median background (odd)")
        ->transform(integerAtLeast(1))
        ->check(CLI::Validator(
            [](std::string& s) { return std::stoll(s) % 2 == 0 ? "expected an odd number, found '" + s + "'" : ""; },
            "", "odd"))
        ->capture_default_str();
}

/// How many of `names` the command line gave (a repeated option counts each time).
size_t given(const CLI::App& cmd, std::initializer_list<const char*> names) {
    size_t n = 0;
    for (const char* name : names) n += cmd.count(name);
    return n;
}

/// What the command line alone can tell is missing or inconsistent.
void checkTrack(const CLI::App& cmd, const TrackOptions& o) {
    // One plane and one polarity: a second one would silently replace the first.
    if (given(cmd, {"--plane-x", "--plane-y", "--plane-z", "--plane"}) > 1)
        badCommandLine("give one measurement plane (--plane-x/-y/-z or --plane), not several");
    if (cmd.count("--dark") > 0 && cmd.count("--both") > 0) badCommandLine("give --dark or --both, not both");
    if (!o.havePlane)
        badCommandLine("missing the measurement plane: --plane-y Y (or -x, -z) or --plane px,py,pz,nx,ny,nz [m]");
    if (o.haveBounds && !o.haveSurface) badCommandLine("--surface-bounds needs --surface (or --surface-x, -y, -z)");
    if (o.exposureS > 1.0 / o.fps) badCommandLine("--exposure-s is longer than a frame (1/fps)");
}

}  // namespace

void addTrackCommand(CLI::App& app, TrackOptions& o) {
    CLI::App* cmd = app.add_subcommand("track", "particle tracking in high-speed footage (MP4/AVI or PNG frames)");
    cmd->footer(
        "Writes OUT/tracks.csv (flow_tracks), metrics.json/csv as a run's, detections.csv and overlay.mp4\n"
        "(docs/tracker.md).");
    cmd->add_option("INPUT", o.input, "a video file or a directory of PNG frames")->required();
    addOut(*cmd, o.outDir, "output folder")->required();
    addGeometry(*cmd, o);
    addSurface(*cmd, o);
    addDetection(*cmd, o.detect);
    addLinking(*cmd, o);
    cmd->add_flag_callback("--no-overlay", [&o] { o.overlay = false; }, "no overlay.mp4");
    cmd->add_option("--overlay-fps", o.overlayFps, "playback rate of overlay.mp4 [1/s]")
        ->check(positiveNumber())
        ->capture_default_str();
    addQuiet(*cmd, o.quiet);
    // The checks that involve several options run once every option is read.
    cmd->callback([cmd, &o] { checkTrack(*cmd, o); });
}

}  // namespace rasp::cli
