#include "sandbox/output/experiments.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "sandbox/core/errors.h"

namespace rasp {

namespace {
constexpr double kPi = 3.14159265358979323846;

int findTool(const Simulation& sim, const std::string& name) {
    const auto& tools = sim.world().tools;
    for (size_t t = 0; t < tools.size(); ++t)
        if (tools[t].def.name == name) return int(t);
    throw InputError(sim.scene().file + ": experiment: unknown tool '" + name + "'");
}

template <class T>
std::string podBlob(const T& v) { return std::string(reinterpret_cast<const char*>(&v), sizeof(T)); }
template <class T>
void podLoad(T& v, const std::string& b) {
    if (b.size() != sizeof(T)) throw InputError("restart file: experiment state has the wrong size");
    std::memcpy(static_cast<void*>(&v), b.data(), sizeof(T));  // plain data: ints, doubles, Vec3
}

/// Drop test: the particle's normal velocity just before the first contact with the plate (v) and just
/// after it ends (v'); e = v'/v with the study's sign convention (both as speeds along the normal).
class DropTest : public Experiment {
public:
    DropTest(const Simulation& sim, int particle, int tool) {
        st_.particle = particle;
        st_.tool = tool;
        if (particle < 0 || size_t(particle) >= sim.world().size())
            throw InputError(sim.scene().file + ": experiment.drop_test.particle: no particle " +
                             std::to_string(particle) + " (the scene has " + std::to_string(sim.world().size()) + ")");
        st_.vPrev = sim.world().v[particle];
    }
    void afterStep(const Simulation& sim) override {
        const World& w = sim.world();
        const int p = st_.particle;
        bool touching = false;
        Vec3 n = Vec3::Zero();
        for (const ToolContact& c : w.toolContacts[p])
            if (c.tool == st_.tool) { touching = true; n = c.normal; }
        if (st_.phase == 0 && touching) {
            st_.normal = n;
            st_.vIn = -st_.vPrev.dot(n);  // approach speed, last step before contact
            st_.tStart = w.time - w.dt;
            st_.phase = 1;
        } else if (st_.phase == 1 && !touching) {
            st_.vOut = w.v[p].dot(st_.normal);
            st_.tEnd = w.time;
            st_.phase = 2;
        }
        st_.vPrev = w.v[p];
    }
    bool finished() const override { return st_.phase == 2; }
    std::string kind() const override { return "drop_test"; }
    std::vector<std::pair<std::string, double>> results() const override {
        if (st_.phase < 2) return {{"complete", 0}};
        return {{"complete", 1},
                {"restitution", st_.vOut / st_.vIn},
                {"impact_speed", st_.vIn},
                {"rebound_speed", st_.vOut},
                {"contact_duration", st_.tEnd - st_.tStart},
                {"impact_time", st_.tStart}};
    }
    std::string saveState() const override { return podBlob(st_); }
    void loadState(const std::string& b) override { podLoad(st_, b); }

private:
    struct State {
        int particle = 0, tool = 0, phase = 0;
        Vec3 vPrev = Vec3::Zero(), normal = Vec3::Zero();
        double vIn = 0, vOut = 0, tStart = 0, tEnd = 0;
    } st_;
};

/// Inclined plane: the plate tilts (a rotating tool); the clump's position in the plate's frame is
/// recorded when the tilt starts; incipient motion is the first instant the clump has slid
/// slip_distance along the plate. θ is the angle between the plate normal and the vertical (−g).
class InclinedPlane : public Experiment {
public:
    InclinedPlane(const Simulation& sim, int clump, int tool, double slip) {
        st_.clump = clump;
        st_.tool = tool;
        st_.slip = slip;
        const Tool& t = sim.world().tools[tool];
        if (!t.def.rotation.enabled)
            throw InputError(sim.scene().file + ": experiment.inclined_plane.tool: tool '" + t.def.name +
                             "' must tilt (give it motion.rotation)");
        if (sim.world().gravity.norm() <= 0)
            throw InputError(sim.scene().file + ": experiment.inclined_plane needs gravity");
    }
    void afterStep(const Simulation& sim) override {
        if (st_.phase == 2) return;
        const World& w = sim.world();
        const Tool& t = w.tools[st_.tool];
        const Clump& c = w.clumps[st_.clump];
        const Vec3 local = t.pose.rotation.transpose() * (c.x - t.pose.origin);
        if (st_.phase == 0) {
            if (w.time >= t.def.rotation.start) {
                st_.ref = local;
                st_.phase = 1;
            }
            return;
        }
        const Vec3 nLocal = t.collider ? Vec3(Vec3::UnitZ()) : t.planeNormalLocal;
        Vec3 d = local - st_.ref;
        d -= d.dot(nLocal) * nLocal;  // slide along the plate only
        const Vec3 nWorld = t.pose.rotation * nLocal;
        const Vec3 up = -w.gravity.normalized();
        st_.angle = std::acos(std::clamp(nWorld.dot(up), -1.0, 1.0));
        if (d.norm() >= st_.slip) {
            st_.phase = 2;
            st_.slipAngle = st_.angle;
            st_.slipTime = w.time;
        }
    }
    bool finished() const override { return st_.phase == 2; }
    std::string kind() const override { return "inclined_plane"; }
    // Once the sled slides it only accelerates down the slope: nothing more to measure.
    bool endsRunWhenFinished() const override { return true; }
    std::vector<std::pair<std::string, double>> results() const override {
        if (st_.phase < 2) return {{"complete", 0}, {"final_angle_deg", st_.angle * 180 / kPi}};
        return {{"complete", 1},
                {"incipient_angle_deg", st_.slipAngle * 180 / kPi},
                {"friction_coefficient", std::tan(st_.slipAngle)},
                {"incipient_time", st_.slipTime}};
    }
    std::string saveState() const override { return podBlob(st_); }
    void loadState(const std::string& b) override { podLoad(st_, b); }

private:
    struct State {
        int clump = 0, tool = 0, phase = 0;
        double slip = 0, angle = 0, slipAngle = 0, slipTime = 0;
        Vec3 ref = Vec3::Zero();
    } st_;
};
}  // namespace

std::unique_ptr<Experiment> makeExperiment(const Simulation& sim) {
    const ExperimentDef& e = sim.scene().experiment;
    switch (e.kind) {
        case ExperimentDef::Kind::None: return nullptr;
        case ExperimentDef::Kind::DropTest:
            return std::make_unique<DropTest>(sim, e.particle, findTool(sim, e.tool));
        case ExperimentDef::Kind::InclinedPlane: {
            const auto& clumps = sim.world().clumps;
            for (size_t c = 0; c < clumps.size(); ++c)
                if (clumps[c].name == e.clump)
                    return std::make_unique<InclinedPlane>(sim, int(c), findTool(sim, e.tool), e.slipDistance);
            throw InputError(sim.scene().file + ": experiment.inclined_plane.clump: unknown clump '" + e.clump + "'");
        }
    }
    return nullptr;
}

}  // namespace rasp
