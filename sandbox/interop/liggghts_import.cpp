// `sandbox import liggghts` (liggghts_commands.h): a finished LIGGGHTS run of an exported deck becomes
// a run folder with the files and formats of sandbox/run/run_command.cpp, so that every analysis reads
// it as one of ours. The scene is rebuilt from the manifest (the same scene and --set options), which
// gives the tool meshes, masses and the experiment and metrics definitions.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>

#include "render/frames/frame_recorder.h"
#include "sandbox/core/atomic_file.h"
#include "sandbox/core/build_info.h"
#include "sandbox/core/errors.h"
#include "sandbox/core/json.h"
#include "sandbox/engine/simulation.h"
#include "sandbox/geometry/mesh_collider.h"
#include "sandbox/interop/drop_test_replay.h"
#include "sandbox/interop/liggghts_commands.h"
#include "sandbox/interop/liggghts_deck.h"
#include "sandbox/interop/liggghts_dump.h"
#include "sandbox/interop/scene_world.h"
#include "sandbox/output/flow_metrics.h"
#include "sandbox/output/plot_script.h"
#include "sandbox/output/vtk_writer.h"
#include "sandbox/output/world_vtk.h"

namespace rasp {

namespace {

namespace f = liggghts_files;


/// A member of the manifest, or an InputError naming the manifest.
const Json& member(const Json& j, const char* key, const std::string& path) {
    const Json* m = findMember(j, key);
    if (!m) throw InputError(path + ": missing '" + std::string(key) + "' (not a manifest of `sandbox export liggghts`)");
    return *m;
}

/// The steps with a particle dump: every dump_every steps from 0, the last one at or before `steps`.
std::vector<long long> dumpSteps(long long every, long long steps) {
    std::vector<long long> s;
    for (long long k = 0; k <= steps; k += every) s.push_back(k);
    return s;
}

/// The world's state set to a dump: positions, velocities, spins, time, tool poses.
void setState(World& w, const DumpFrame& d, double dt) {
    for (size_t i = 0; i < w.size(); ++i) {
        w.x[i] = d.x[i];
        w.v[i] = d.v[i];
        w.omega[i] = d.omega[i];
    }
    w.step = d.step;
    w.time = double(d.step) * dt;
    for (Tool& t : w.tools) t.pose = toolPoseAt(t, w.time);
}

/// The particle and tool VTK files of the current state, added to the .pvd series (as our run writes them).
class VtkSeries {
public:
    VtkSeries(const World& w, const std::string& out) : out_(out), particles_(out + "/particles.pvd") {
        ensureDirectory(out + "/vtk");
        for (const Tool& t : w.tools) tools_.emplace_back(out + "/tool_" + t.def.name + ".pvd");
    }
    void write(const World& w) {
        const std::string tag = stepName(w.step);
        const ParticleSnapshot p = particleSnapshot(w);
        const std::string pf = "vtk/particles_" + tag + ".vtp";
        writeParticlesVtp(out_ + "/" + pf, p);
        particles_.add(w.time, pf);
        particles_.write();
        const double half = planePatchHalfSize(w);
        for (size_t k = 0; k < w.tools.size(); ++k) {
            const Tool& tool = w.tools[k];
            const MeshSnapshot m = toolSnapshot(w, tool, half);
            const std::string tf = "vtk/tool_" + tool.def.name + "_" + tag + ".vtp";
            writeMeshVtp(out_ + "/" + tf, m);
            tools_[k].add(w.time, tf);
            tools_[k].write();
        }
    }

private:
    std::string out_;
    PvdCollection particles_;
    std::vector<PvdCollection> tools_;
};

/// Per tool, the load rows (step → force, torque) of its `fix ave/time` file.
struct ToolLoads {
    std::vector<std::vector<AveTimeRow>> rows;
    /// The mean load of the interval that holds `step` (the first row at or after it), zero if none.
    std::pair<Vec3, Vec3> at(size_t tool, long long step) const {
        const auto& r = rows[tool];
        const auto it = std::lower_bound(r.begin(), r.end(), step, [](const AveTimeRow& a, long long s) { return a.step < s; });
        if (it == r.end()) return {Vec3::Zero(), Vec3::Zero()};
        return {Vec3(it->values[0], it->values[1], it->values[2]), Vec3(it->values[3], it->values[4], it->values[5])};
    }
};

std::string toolLoadsCsv(const World& w, const ToolLoads& loads, long long loadEvery, double dt) {
    std::string s = "time,tool,fx,fy,fz,tx,ty,tz,samples\n";
    if (w.tools.empty()) return s;
    char line[512];
    for (size_t r = 0; r < loads.rows[0].size(); ++r)
        for (size_t t = 0; t < w.tools.size(); ++t) {
            const AveTimeRow& row = loads.rows[t][r];
            const auto& v = row.values;
            std::snprintf(line, sizeof line, "%.9g,%s,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%lld\n", double(row.step) * dt,
                          w.tools[t].def.name.c_str(), v[0], v[1], v[2], v[3], v[4], v[5], loadEvery);
            s += line;
        }
    return s;
}

std::string finalCsv(const World& w) {
    std::string s = "id,x,y,z,vx,vy,vz,wx,wy,wz,radius\n";
    char line[512];
    for (size_t i = 0; i < w.size(); ++i) {
        std::snprintf(line, sizeof line, "%zu,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", i, w.x[i].x(),
                      w.x[i].y(), w.x[i].z(), w.v[i].x(), w.v[i].y(), w.v[i].z(), w.omega[i].x(), w.omega[i].y(),
                      w.omega[i].z(), w.radius[i]);
        s += line;
    }
    return s;
}

double kineticEnergy(const World& w) {
    double e = 0;
    for (size_t i = 0; i < w.size(); ++i)
        e += 0.5 * w.mass[i] * w.v[i].squaredNorm() + 0.5 / w.invInertia[i] * w.omega[i].squaredNorm();
    return e;
}

std::vector<TrajectorySample> readDropFile(const std::string& path, long long steps) {
    std::vector<TrajectorySample> s;
    for (const AveTimeRow& r : readAveTime(path, 6))
        s.push_back({r.step, Vec3(r.values[0], r.values[1], r.values[2]), Vec3(r.values[3], r.values[4], r.values[5])});
    if (s.empty() || s.back().step != steps)
        throw InputError(path + ": the drop-test record ends at step " + (s.empty() ? std::string("(none)") : std::to_string(s.back().step)) +
                         ", expected " + std::to_string(steps) + " (a truncated file)");
    return s;
}

}  // namespace

int importLiggghts(const LiggghtsImportOptions& o) {
    const std::string dir = o.exportDir;
    const std::string manPath = dir + "/" + f::kManifest;
    if (!std::filesystem::is_regular_file(manPath))
        throw InputError(manPath + ": missing: '" + dir + "' is not a folder written by `sandbox export liggghts`");
    Json man;
    try {
        man = readJsonFile(manPath);
    } catch (const std::runtime_error& e) {  // a syntax error: the message names the line and column
        throw InputError(e.what());
    }
    if (member(man, "format", manPath) != "rasp-dem liggghts export 1")
        throw InputError(manPath + ": format: expected 'rasp-dem liggghts export 1', found " + member(man, "format", manPath).dump());
    const long long steps = member(man, "steps", manPath).get<long long>();
    const long long dumpEvery = member(man, "dump_every", manPath).get<long long>();
    const long long loadEvery = member(man, "load_every", manPath).get<long long>();
    const size_t atoms = member(man, "particles", manPath).get<size_t>();
    const LiggghtsLog log = readLiggghtsLog(dir + "/" + f::kLog, member(man, "runs", manPath).get<int>());

    Scene scene = loadScene(member(man, "scene", manPath).get<std::string>(),
                            member(man, "overrides", manPath).get<std::vector<std::string>>());
    prepareSceneBeds(scene, o.quiet);
    Simulation sim(scene);
    World& w = sim.world();
    if (w.size() != atoms)
        throw InputError(manPath + ": the scene now builds " + std::to_string(w.size()) + " particles, the export had " +
                         std::to_string(atoms) + " (the scene or its bed changed since the export)");
    const double dt = w.dt;

    ensureDirectory(o.outDir);
    ToolLoads loads;
    for (size_t t = 0; t < w.tools.size(); ++t) {
        const std::string file = dir + "/" + member(man, "tools", manPath)[t]["load_file"].get<std::string>();
        loads.rows.push_back(readAveTime(file, 6));
        const long long expected = steps / loadEvery;
        if ((long long)loads.rows.back().size() != expected)
            throw InputError(file + ": " + std::to_string(loads.rows.back().size()) + " load rows, expected " + std::to_string(expected) +
                             " (one per " + std::to_string(loadEvery) + " steps: a truncated file)");
    }
    writeFileAtomic(o.outDir + "/tool_loads.csv", toolLoadsCsv(w, loads, loadEvery, dt));

    // The dumps in step order, replayed through the run's observers: VTK series, flow metrics.
    VtkSeries vtk(w, o.outDir);
    // The flow metrics see one "step" per dump: their window, load bins and crossing interpolation are
    // in steps of the observer's dt, which is the dump interval here (docs/scale-out.md, "Metrics").
    const double frameDt = double(dumpEvery) * dt;
    auto asFrame = [&](auto&& observe) {
        const long long step = w.step;
        w.dt = frameDt;
        w.step = std::llround(double(step) / double(dumpEvery));
        observe();
        w.dt = dt;
        w.step = step;
    };
    std::unique_ptr<FlowMetrics> metrics;
    if (scene.metrics.enabled) asFrame([&] { metrics = std::make_unique<FlowMetrics>(w, scene.metrics); });
    // Camera frames (the deck dumps the particles at every step a camera renders): rendered as our run
    // renders them, with their states saved for `sandbox render OUT`.
    std::unique_ptr<FrameRecorder> frames;
    const std::vector<long long> frameSteps = member(man, "frame_steps", manPath).get<std::vector<long long>>();
    if (!scene.cameras.empty()) frames = std::make_unique<FrameRecorder>(scene.cameras, w, o.outDir, scene.output.frameStates);
    const std::vector<long long> vtkSteps = dumpSteps(dumpEvery, steps);
    std::set<long long> events(vtkSteps.begin(), vtkSteps.end());
    if (frames) events.insert(frameSteps.begin(), frameSteps.end());
    const std::set<long long> isVtk(vtkSteps.begin(), vtkSteps.end()), isFrame(frameSteps.begin(), frameSteps.end());
    std::vector<Vec3> initialVelocity;  // the drop test needs the dropped sphere's velocity at t = 0
    for (const long long step : events) {
        const std::string path = dir + "/" + f::kDumpDir + (isVtk.count(step) ? "/particles_" : "/frame_") + std::to_string(step) + ".dump";
        const DumpFrame d = readDumpFrame(path, atoms);
        if (d.step != step) throw InputError(path + ":2: expected step " + std::to_string(step) + ", found " + std::to_string(d.step));
        setState(w, d, dt);
        if (step == 0) initialVelocity = w.v;
        for (size_t t = 0; t < w.tools.size(); ++t) std::tie(w.tools[t].force, w.tools[t].torque) = loads.at(t, d.step);
        if (isVtk.count(step)) {
            if (metrics) asFrame([&] { step == 0 ? metrics->start(w) : metrics->afterStep(w); });
            vtk.write(w);
        }
        if (frames && step == 0) frames->start(w);
        else if (frames && isFrame.count(step)) frames->afterStep(w);
    }
    const std::string finalPath = dir + "/" + f::kFinalDump;
    const DumpFrame fin = readDumpFrame(finalPath, atoms);
    if (fin.step != steps)
        throw InputError(finalPath + ":2: expected the final step " + std::to_string(steps) + ", found " + std::to_string(fin.step));
    setState(w, fin, dt);
    if (vtkSteps.back() != steps) {
        if (metrics) asFrame([&] { metrics->afterStep(w); });
        vtk.write(w);
    }
    if (frames) frames->encodeVideos(o.quiet);
    writeFileAtomic(o.outDir + "/particles_final.csv", finalCsv(w));
    if (metrics) {
        asFrame([&] { metrics->write(w, scene.name, o.outDir); });
        if (o.plots && scene.output.plots) {
            const std::string failed = runPlotScript("plot_metrics.py", {o.outDir}, o.quiet);
            if (!failed.empty()) std::fprintf(stderr, "[import] warning: plotting failed; metrics.json is complete: %s\n", failed.c_str());
        }
    }

    Json j = Json::object();
    j["scene"] = scene.file;
    j["name"] = scene.name;
    j["status"] = "complete";
    j["code"] = "liggghts";
    j["imported_from"] = std::filesystem::absolute(dir).lexically_normal().string();
    j["git_version"] = gitVersion();
    j["contact_model"] = scene.contactModel;
    j["particles"] = int64_t(w.size());
    j["clumps"] = int64_t(0);
    j["tools"] = int64_t(w.tools.size());
    j["dt"] = dt;
    j["steps"] = steps;
    j["steps_this_run"] = log.steps;
    j["simulated_time"] = double(steps) * dt;
    j["settle_time"] = 0.0;
    j["threads"] = int64_t(log.procs);
    j["mpi_ranks"] = int64_t(log.procs);
    j["step_loop_wall_time_s"] = log.loopSeconds;
    j["particle_steps_per_second"] = double(log.steps) * double(w.size()) / std::max(log.loopSeconds, 1e-9);
    j["kinetic_energy"] = kineticEnergy(w);
    if (frames) j["frames"]["written"] = int64_t(frames->framesWritten());
    const Json& drop = member(man, "drop_test", manPath);
    if (!drop.is_null()) {
        const int p = drop["particle"].get<int>();
        const std::string tool = drop["tool"].get<std::string>();
        auto it = std::find_if(w.tools.begin(), w.tools.end(), [&](const Tool& t) { return t.def.name == tool; });
        if (it == w.tools.end()) throw InputError(manPath + ": drop_test.tool: no tool '" + tool + "' in the scene");
        const auto res = replayDropTest(readDropFile(dir + "/" + drop["file"].get<std::string>(), steps), initialVelocity.at(size_t(p)),
                                        w.radius[size_t(p)], *it, dt);
        Json e = Json::object();
        e["kind"] = "drop_test";
        for (const auto& [k, v] : res) e[k] = v;
        j["experiment"] = e;
    }
    writeFileAtomic(o.outDir + "/summary.json", dumpJson(j) + "\n");
    if (!o.quiet)
        std::fprintf(stderr, "[import] %zu particles, %lld steps on %d MPI ranks (%.2f s loop) -> %s\n", w.size(), steps, log.procs,
                     log.loopSeconds, o.outDir.c_str());
    return 0;
}

}  // namespace rasp
