// The LIGGGHTS deck (liggghts_deck.h). Commands and their syntax follow the LIGGGHTS 3.8 documentation
// pages named at each block (read_data, pair_gran / gran_model_hertz, fix_wall_gran, fix_mesh_surface,
// fix_move_mesh, dump, fix_ave_time, restart); the settings are the ones bench/liggghts/common.in and
// cutters.in were validated with against our engine (docs/performance.md, "The LIGGGHTS scenes").
#include "sandbox/interop/liggghts_deck.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>

#include "contact_models/restitution_calibration.h"
#include "render/camera/camera.h"
#include "sandbox/core/atomic_file.h"
#include "sandbox/core/build_info.h"
#include "sandbox/core/json.h"
#include "sandbox/geometry/mesh_collider.h"
#include "sandbox/geometry/tri_mesh.h"
#include "sandbox/interop/liggghts_readme.h"
#include "sandbox/interop/liggghts_restitution.h"

namespace rasp {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string fmt(const char* f, double v) {
    char b[64];
    std::snprintf(b, sizeof b, f, v);
    return b;
}
/// The shortest decimal that reads back to the same double (0.3, not 0.29999999999999999).
std::string g17(double v) {
    for (int digits = 15; digits < 17; ++digits) {
        char b[64];
        std::snprintf(b, sizeof b, "%.*g", digits, v);
        if (std::strtod(b, nullptr) == v) return b;
    }
    return fmt("%.17g", v);
}
std::string vec(const Vec3& v) { return g17(v.x()) + " " + g17(v.y()) + " " + g17(v.z()); }

/// The step at time t; "never" (stop = 1e300 s) becomes a step after any run, not an overflow.
long long stepOf(double t, double dt) {
    const double k = t / dt;
    return k < 1e18 ? std::llround(k) : (long long)1e18;
}

/// The time interval [begin, end) a motion moves in, from its start, stop and limit (as toolPoseAt
/// evaluates them: the limit is reached at start + limit / rate).
std::pair<double, double> activeInterval(double start, double stop, double limit, double rate) {
    double end = stop;
    if (rate > 0 && limit < 1e300) end = std::min(end, start + limit / rate);
    return {start, end};
}

std::pair<double, double> translationInterval(const ToolDef& d) {
    return activeInterval(d.translation.start, d.translation.stop, d.translation.maxTravel, d.translation.velocity.norm());
}
std::pair<double, double> rotationInterval(const ToolDef& d) {
    const double w = std::abs(d.rotation.rpm) * 2.0 * kPi / 60.0;
    return activeInterval(d.rotation.start, d.rotation.stop, d.rotation.maxAngleDeg * kPi / 180.0, w);
}

/// The tool's triangles in the world at t = 0 (planes: the square patch `half` wide around `centre`,
/// projected onto the plane).
TriMesh placedMesh(const Tool& t, const ToolPose& pose, const Vec3& centre, double half) {
    TriMesh m;
    if (t.collider) {
        m = t.collider->mesh();
        for (Vec3& v : m.vertices) v = pose.rotation * v + pose.origin;
        return m;
    }
    const Vec3 n = pose.rotation * t.planeNormalLocal;
    const Vec3 a = pose.rotation * t.planeNormalLocal.unitOrthogonal();
    const Vec3 b = n.cross(a);
    const Vec3 c = centre - (centre - pose.origin).dot(n) * n;
    // counter-clockwise seen from the normal side: (v1 − v0) × (v2 − v0) ∥ a × b = n
    m.vertices = {c - half * a - half * b, c + half * a - half * b, c + half * a + half * b, c - half * a + half * b};
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    return m;
}

/// ASCII STL: LIGGGHTS 3.8 `fix mesh/surface file` reads ASCII STL (fix_mesh_surface.html).
std::string asciiStl(const TriMesh& m, const std::string& name) {
    std::string s = "solid " + name + "\n";
    char line[256];
    for (size_t i = 0; i < m.triangles.size(); ++i) {
        const Vec3 n = m.faceNormal(int(i));
        std::snprintf(line, sizeof line, "facet normal %.9g %.9g %.9g\n outer loop\n", n.x(), n.y(), n.z());
        s += line;
        for (int k = 0; k < 3; ++k) {
            const Vec3& v = m.vertices[size_t(m.triangles[i][k])];
            std::snprintf(line, sizeof line, "  vertex %.17g %.17g %.17g\n", v.x(), v.y(), v.z());
            s += line;
        }
        s += " endloop\nendfacet\n";
    }
    return s + "endsolid " + name + "\n";
}

/// The initial simulation box (the deck's `boundary m m m` grows it with the particles, never below it):
/// the particles, and every tool over its whole motion (sampled), with a margin; planes become patches as
/// wide as the content. An atom lost all the same is an error (`thermo_modify lost error`).
struct Domain {
    Aabb box;
    Vec3 patchCentre = Vec3::Zero();
    double patchHalf = 0;
};

std::vector<double> sampleTimes(const World& w, double duration) {
    std::set<double> t{0.0, duration};
    for (int i = 1; i < 64; ++i) t.insert(duration * i / 64.0);
    for (const Tool& tool : w.tools) {
        for (const auto& iv : {translationInterval(tool.def), rotationInterval(tool.def)})
            for (double x : {iv.first, iv.second})
                if (x > 0 && x < duration) t.insert(x);
    }
    return {t.begin(), t.end()};
}

Domain domainFor(const World& w, double duration) {
    Domain d;
    Aabb content;
    double rmax = 0;
    for (size_t i = 0; i < w.size(); ++i) {
        content.extend(w.x[i] - Vec3::Constant(w.radius[i]));
        content.extend(w.x[i] + Vec3::Constant(w.radius[i]));
        rmax = std::max(rmax, w.radius[i]);
    }
    const std::vector<double> times = sampleTimes(w, duration);
    for (const Tool& t : w.tools) {
        if (!t.collider) {
            content.extend(t.def.position);
            continue;
        }
        for (double time : times) {
            const ToolPose p = toolPoseAt(t, time);
            for (const Vec3& v : t.collider->mesh().vertices) content.extend(p.rotation * v + p.origin);
        }
    }
    const double extent = (content.hi - content.lo).maxCoeff();
    d.patchCentre = 0.5 * (content.lo + content.hi);
    d.patchHalf = 0.75 * extent + 20 * rmax;
    d.box = content;
    for (const Tool& t : w.tools) {
        if (t.collider) continue;
        const TriMesh m0 = placedMesh(t, toolPoseAt(t, 0.0), d.patchCentre, d.patchHalf);
        // the patch moves rigidly with the tool: its corners at time t are pose(t) ∘ pose(0)⁻¹ of those at 0
        const ToolPose p0 = toolPoseAt(t, 0.0);
        for (double time : times) {
            const ToolPose p = toolPoseAt(t, time);
            const Mat3 r = p.rotation * p0.rotation.transpose();
            for (const Vec3& v : m0.vertices) d.box.extend(r * (v - p0.origin) + p.origin);
        }
    }
    const double margin = std::max(0.1 * extent, 10 * rmax);
    d.box.lo -= Vec3::Constant(margin);
    d.box.hi += Vec3::Constant(margin);
    return d;
}

const PairDef* findPair(const Scene& s, const std::string& a, const std::string& b) {
    for (const PairDef& p : s.pairs)
        if ((p.materialA == a && p.materialB == b) || (p.materialA == b && p.materialB == a)) return &p;
    return nullptr;
}

std::string dataFile(const Scene& s, const World& w, const Domain& d) {
    std::string out = "LIGGGHTS data file of scene '" + s.name + "' (rasp-dem sandbox export liggghts, " + gitVersion() + ")\n\n";
    out += std::to_string(w.size()) + " atoms\n" + std::to_string(w.materials.size()) + " atom types\n\n";
    out += g17(d.box.lo.x()) + " " + g17(d.box.hi.x()) + " xlo xhi\n";
    out += g17(d.box.lo.y()) + " " + g17(d.box.hi.y()) + " ylo yhi\n";
    out += g17(d.box.lo.z()) + " " + g17(d.box.hi.z()) + " zlo zhi\n\nAtoms\n\n";
    char line[512];
    // atom_style granular: atom-ID atom-type diameter density x y z (read_data.html); ids start at 1
    for (size_t i = 0; i < w.size(); ++i) {
        std::snprintf(line, sizeof line, "%zu %d %.17g %.17g %.17g %.17g %.17g\n", i + 1, int(w.material[i]) + 1,
                      2 * w.radius[i], w.materials[w.material[i]].density, w.x[i].x(), w.x[i].y(), w.x[i].z());
        out += line;
    }
    out += "\nVelocities\n\n";
    for (size_t i = 0; i < w.size(); ++i) {
        std::snprintf(line, sizeof line, "%zu %.17g %.17g %.17g %.17g %.17g %.17g\n", i + 1, w.v[i].x(), w.v[i].y(),
                      w.v[i].z(), w.omega[i].x(), w.omega[i].y(), w.omega[i].z());
        out += line;
    }
    return out;
}

/// `fix property/global ... peratomtypepair N` values, row by row, for every ordered material pair.
/// A pair no body uses (tool with tool: meshes never touch each other) has no interactions entry; LIGGGHTS
/// still wants a number, and these are inert.
std::string pairMatrix(const Scene& s, const World& w, double PairDef::*field, bool mapRestitution, double inert) {
    std::string out;
    for (size_t a = 0; a < w.materials.size(); ++a)
        for (size_t b = 0; b < w.materials.size(); ++b) {
            const PairDef* p = findPair(s, w.materials[a].name, w.materials[b].name);
            double v = p ? p->*field : inert;
            if (p && mapRestitution) v = liggghtsRestitutionFor(v);
            out += " " + g17(v);
        }
    return out;
}

/// Every step at which one of the scene's cameras renders a sub-frame within the run (the schedule of
/// FrameRecorder: frame k at k / fps, its sub-frames from subframeTimes, each at the nearest step).
std::set<long long> cameraFrameSteps(const Scene& s, long long steps) {
    std::set<long long> out;
    for (const CameraDef& c : s.cameras)
        for (long long k = 0;; ++k) {
            bool inside = false;
            for (double t : subframeTimes(c, double(k) / c.fps)) {
                const long long step = std::max(0LL, std::llround(t / s.time.dt));
                if (step <= steps) {
                    out.insert(step);
                    inside = true;
                }
            }
            if (!inside) break;
        }
    return out;
}

long long everySteps(double interval, double dt) {
    return interval > 0 ? std::max(1LL, std::llround(interval / dt)) : 0;
}

}  // namespace

std::vector<MotionSegment> motionSegments(const World& w, long long steps) {
    std::set<long long> cuts{0, steps};
    auto cut = [&](double t) {
        const long long k = stepOf(t, w.dt);
        if (k > 0 && k < steps) cuts.insert(k);
    };
    for (const Tool& t : w.tools) {
        if (t.def.translation.enabled) {
            const auto iv = translationInterval(t.def);
            cut(iv.first);
            cut(iv.second);
        }
        if (t.def.rotation.enabled) {
            const auto iv = rotationInterval(t.def);
            cut(iv.first);
            cut(iv.second);
        }
    }
    std::vector<MotionSegment> segs;
    for (auto it = cuts.begin(); std::next(it) != cuts.end(); ++it) {
        MotionSegment s;
        s.firstStep = *it;
        s.lastStep = *std::next(it);
        for (size_t k = 0; k < w.tools.size(); ++k) {
            const ToolDef& d = w.tools[k].def;
            auto active = [&](std::pair<double, double> iv) {
                return s.firstStep >= stepOf(iv.first, w.dt) && s.firstStep < stepOf(iv.second, w.dt);
            };
            if (d.translation.enabled && d.translation.velocity.norm() > 0 && active(translationInterval(d)))
                s.moves.push_back({int(k), false});
            if (d.rotation.enabled && d.rotation.rpm != 0 && active(rotationInterval(d))) s.moves.push_back({int(k), true});
        }
        segs.push_back(s);
    }
    return segs;
}

void writeLiggghtsDeck(const Scene& s, const World& w, const std::string& scenePath,
                       const std::vector<std::string>& overrides, const std::string& dir) {
    namespace f = liggghts_files;
    ensureDirectory(dir);
    for (const char* sub : {f::kDumpDir, f::kLoadDir, f::kMeshDir, "restart", "experiment"}) ensureDirectory(dir + "/" + sub);
    const long long steps = std::llround(s.time.duration / s.time.dt);
    const Domain dom = domainFor(w, s.time.duration);
    writeFileAtomic(dir + "/" + f::kData, dataFile(s, w, dom));

    const bool rolling = s.contactModel == "hertz_mindlin_epsd2";
    // gran_model_hertz.html: `limitForce on` clamps F_n >= 0 as our engine does; tangential_damping is on
    // by default and written out because our stick regime is damped too (docs/physics.md).
    const std::string model = std::string("model hertz tangential history") + (rolling ? " rolling_friction epsd2" : "");
    // fix wall/gran wants the settings after the mesh list, pair_style right after the model
    const std::string settings = " tangential_damping on limitForce on";
    const double skin = s.neighborSkin ? *s.neighborSkin : 0.25 * w.maxRadius();
    const long long dumpEvery = everySteps(s.output.vtkInterval, s.time.dt) ? everySteps(s.output.vtkInterval, s.time.dt) : steps;
    const long long loadEvery = s.output.loadInterval > 0 ? everySteps(s.output.loadInterval, s.time.dt) : dumpEvery;
    const long long restartEvery = everySteps(s.output.restartInterval, s.time.dt);

    std::string d;
    d += "# LIGGGHTS 3.8 input deck of scene '" + s.name + "', written by `sandbox export liggghts` (rasp-dem " + gitVersion() + ").\n";
    d += "# Run in this folder: mpirun -np 2 liggghts -in " + std::string(f::kDeck) + " -log " + f::kLog + "\n";
    d += "# Import the results: sandbox import liggghts THIS_FOLDER -o OUT (README.md). SI units throughout.\n";
    // boundary m m m (boundary.html): the box shrink-wraps the particles but never below the data file's
    // box, so cuttings thrown metres high are followed as in our unbounded world instead of being lost
    d += "atom_style      granular\natom_modify     map array\nboundary        m m m\nnewton          off\n";
    d += "communicate     single vel yes\nunits           si\n";
    // Every path is under ${d}, the folder (default: the working directory), so that the deck also runs
    // from elsewhere with `-var d FOLDER` (an index variable given on the command line wins: variable.html).
    d += "variable d index .\n";
    d += "read_data       ${d}/" + std::string(f::kData) + "\n";
    d += "neighbor        " + g17(skin) + " bin\nneigh_modify    delay 0\n";
    d += "# LIGGGHTS refuses E > 1e9 Pa unless hard particles are declared (the Al tools, Chung & Ooi's materials)\n";
    d += "hard_particles  yes\n";
    d += "# atom types = the scene's materials:";
    for (size_t m = 0; m < w.materials.size(); ++m) d += " " + std::to_string(m + 1) + " " + w.materials[m].name;
    d += "\n";
    std::string E, nu;
    for (const MaterialDef& m : w.materials) {
        E += " " + g17(m.youngsModulus);
        nu += " " + g17(m.poissonRatio);
    }
    const std::string n = std::to_string(w.materials.size());
    d += "fix m1 all property/global youngsModulus peratomtype" + E + "\n";
    d += "fix m2 all property/global poissonsRatio peratomtype" + nu + "\n";
    d += "# coefficientRestitution: our e mapped so that LIGGGHTS' damping equals ours (docs/scale-out.md,\n";
    d += "# \"Restitution\"); per pair: ";
    for (const PairDef& p : s.pairs)
        d += "[" + p.materialA + ", " + p.materialB + "] e " + fmt("%.6g", p.restitution) + " -> " +
             fmt("%.6g", liggghtsRestitutionFor(p.restitution)) + "; ";
    d += "\n# unused pairs (tool with tool) get e 1, mu 0, mu_r 0: they never touch\n";
    d += "fix m3 all property/global coefficientRestitution peratomtypepair " + n + pairMatrix(s, w, &PairDef::restitution, true, 1.0) + "\n";
    d += "fix m4 all property/global coefficientFriction peratomtypepair " + n + pairMatrix(s, w, &PairDef::friction, false, 0.0) + "\n";
    if (rolling)
        d += "fix m5 all property/global coefficientRollingFriction peratomtypepair " + n +
             pairMatrix(s, w, &PairDef::rollingFriction, false, 0.0) + "\n";
    d += "pair_style      gran " + model + settings + "\npair_coeff      * *\n";
    d += "timestep        " + g17(s.time.dt) + "\n";
    if (w.gravity.norm() > 0)
        d += "fix gravi all gravity " + g17(w.gravity.norm()) + " vector " + vec(w.gravity.normalized()) + "\n";

    // Tools: every tool is a mesh (planes as square patches), so that each has its load (fix_mesh_surface.html,
    // mesh/surface/stress: force and torque about reference_point, which the move/mesh fixes carry along;
    // the torque is r × F without the rolling couple: docs/scale-out.md).
    Json tools = Json::array();
    std::string meshList;
    for (size_t k = 0; k < w.tools.size(); ++k) {
        const Tool& t = w.tools[k];
        const ToolPose p0 = toolPoseAt(t, 0.0);
        const std::string file = std::string(f::kMeshDir) + "/" + t.def.name + ".stl";
        writeFileAtomic(dir + "/" + file, asciiStl(placedMesh(t, p0, dom.patchCentre, dom.patchHalf), t.def.name));
        const std::string id = "cad" + std::to_string(k);
        d += "# tool '" + t.def.name + "' (" + (t.collider ? "mesh" : "plane, as a square patch") + ", material " +
             w.materials[size_t(t.material)].name + "); torque about " + (t.def.rotation.enabled ? "its rotation axis" : "its origin") + "\n";
        d += "fix " + id + " all mesh/surface/stress file ${d}/" + file + " type " + std::to_string(t.material + 1) +
             " reference_point " + vec(t.def.rotation.enabled ? p0.axisPoint : p0.origin) + "\n";
        meshList += " " + id;
        Json tj = Json::object();
        tj["name"] = t.def.name;
        tj["mesh"] = file;
        tj["load_file"] = std::string(f::kLoadDir) + "/" + t.def.name + ".txt";
        tools.push_back(tj);
    }
    if (!w.tools.empty())
        d += "fix walls all wall/gran " + model + " mesh n_meshes " + std::to_string(w.tools.size()) + " meshes" + meshList + settings + "\n";
    d += "fix integr all nve/sphere\n";
    d += "compute rke all erotate/sphere\n";
    d += "thermo_style    custom step atoms ke c_rke\nthermo          " + std::to_string(dumpEvery) +
         "\nthermo_modify   lost error norm no\n";
    // dump.html: one file per output step, sorted by id, full precision (the default %g rounds positions
    // to ~1e-8 m, the size of a settled bed's overlaps)
    const std::string cols = "id type x y z vx vy vz omegax omegay omegaz radius";
    const std::string format = "\"%d %d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\"";
    d += "dump dparts all custom " + std::to_string(dumpEvery) + " ${d}/" + f::kDumpDir + "/particles_*.dump " + cols + "\n";
    d += "dump_modify dparts sort id format " + format + "\n";
    // fix_ave_time.html: the mean over every step of each interval, as our tool_loads.csv rows
    for (size_t k = 0; k < w.tools.size(); ++k) {
        const std::string id = "cad" + std::to_string(k);
        d += "fix load" + std::to_string(k) + " all ave/time 1 " + std::to_string(loadEvery) + " " + std::to_string(loadEvery);
        for (int c = 1; c <= 6; ++c) d += " f_" + id + "[" + std::to_string(c) + "]";
        d += " file ${d}/" + tools[k]["load_file"].get<std::string>() + "\n";
    }
    Json drop = nullptr;
    if (s.experiment.kind == ExperimentDef::Kind::DropTest) {
        // the dropped sphere at every step (fix_print.html; equal-style variables print with 15 digits)
        const std::string id = std::to_string(s.experiment.particle + 1);
        const char* names[] = {"x", "y", "z", "vx", "vy", "vz"};
        for (const char* c : names) d += "variable drop_" + std::string(c) + " equal " + c + "[" + id + "]\n";
        d += "variable drop_step equal step\n";
        d += "fix drop all print 1 \"${drop_step} ${drop_x} ${drop_y} ${drop_z} ${drop_vx} ${drop_vy} ${drop_vz}\" file ${d}/" +
             std::string(f::kDropFile) + " screen no title \"# step x y z vx vy vz\"\n";
        drop = Json::object();
        drop["file"] = f::kDropFile;
        drop["particle"] = s.experiment.particle;
        drop["tool"] = s.experiment.tool;
    }
    if (restartEvery) d += "restart " + std::to_string(restartEvery) + " ${d}/restart/restart.*.bin\n";

    // fix_move_mesh.html: a move/mesh fix moves its mesh while it exists, so each stretch with a different
    // set of moving tools is its own `run`. Translation is defined before rotation, so the rotation's
    // origin is carried along with the translated mesh (the axis point moves with the tool, as ours).
    const std::vector<MotionSegment> segs = motionSegments(w, steps);
    // Camera frames: the particles at each step a camera renders (render/frames/frame_recorder.h: a
    // sub-frame at the step nearest its time), each a `write_dump` between runs, so that the import
    // renders the frames of our run (and saves their states for `sandbox render`).
    const std::set<long long> frames = cameraFrameSteps(s, steps);
    const std::string frameCols = "id x y z vx vy vz omegax omegay omegaz radius";
    const std::string frameFormat = "\"%d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\"";
    auto frameDump = [&](long long step) {
        d += "write_dump all custom ${d}/" + std::string(f::kDumpDir) + "/frame_" + std::to_string(step) + ".dump " + frameCols +
             " modify sort id format " + frameFormat + "\n";
    };
    int runs = 0;
    if (frames.count(0)) frameDump(0);
    for (size_t si = 0; si < segs.size(); ++si) {
        const MotionSegment& sg = segs[si];
        const double t0 = double(sg.firstStep) * s.time.dt;
        std::vector<std::string> fixes;
        for (const MotionSegment::Move& mv : sg.moves) {
            const Tool& t = w.tools[size_t(mv.tool)];
            const std::string fid = std::string(mv.rotation ? "turn" : "move") + std::to_string(mv.tool) + "_" + std::to_string(si);
            if (!mv.rotation) {
                d += "fix " + fid + " all move/mesh mesh cad" + std::to_string(mv.tool) + " linear " + vec(t.def.translation.velocity) + "\n";
            } else {
                const ToolPose p = toolPoseAt(t, t0);
                const Vec3 axis = t.def.rotation.rpm > 0 ? t.def.rotation.axis : Vec3(-t.def.rotation.axis);
                d += "fix " + fid + " all move/mesh mesh cad" + std::to_string(mv.tool) + " rotate origin " + vec(p.axisPoint) +
                     " axis " + vec(axis) + " period " + g17(60.0 / std::abs(t.def.rotation.rpm)) + "\n";
            }
            fixes.push_back(fid);
        }
        // run.html: `pre no` skips the setup when nothing changed since the previous run (a frame dump)
        long long at = sg.firstStep;
        for (auto it = frames.upper_bound(sg.firstStep); it != frames.end() && *it <= sg.lastStep; ++it) {
            d += "run " + std::to_string(*it - at) + (at == sg.firstStep ? "" : " pre no") + "\n";
            frameDump(*it);
            at = *it;
            ++runs;
        }
        if (at < sg.lastStep) {
            d += "run " + std::to_string(sg.lastStep - at) + (at == sg.firstStep ? "" : " pre no") + "\n";
            ++runs;
        }
        for (auto it = fixes.rbegin(); it != fixes.rend(); ++it) d += "unfix " + *it + "\n";
    }
    d += "write_dump all custom ${d}/" + std::string(f::kFinalDump) + " " + cols + " modify sort id format " + format + "\n";
    d += "write_restart ${d}/restart/final.bin\n";
    writeFileAtomic(dir + "/" + f::kDeck, d);

    Json man = Json::object();
    man["format"] = "rasp-dem liggghts export 1";
    man["git_version"] = gitVersion();
    man["scene"] = scenePath;
    man["overrides"] = overrides;
    man["name"] = s.name;
    man["dt"] = s.time.dt;
    man["steps"] = steps;
    man["particles"] = int64_t(w.size());
    man["dump_every"] = dumpEvery;
    man["load_every"] = loadEvery;
    man["runs"] = runs;
    man["frame_steps"] = std::vector<long long>(frames.begin(), frames.end());
    man["tools"] = tools;
    man["drop_test"] = drop;
    Json map = Json::array();
    for (const PairDef& p : s.pairs) {
        Json m = Json::object();
        m["pair"] = {p.materialA, p.materialB};
        m["restitution"] = p.restitution;
        m["beta_clamped_fit"] = dampingBetaForRestitution(p.restitution);
        m["liggghts_coefficient_restitution"] = liggghtsRestitutionFor(p.restitution);
        map.push_back(m);
    }
    man["restitution_mapping"] = map;
    writeFileAtomic(dir + "/" + f::kManifest, dumpJson(man) + "\n");
    writeFileAtomic(dir + "/README.md", liggghtsReadme(s, w, steps));
}

}  // namespace rasp
