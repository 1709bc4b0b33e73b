#include "sandbox/diagnose/oblique_simulator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sandbox/core/errors.h"
#include "sandbox/engine/simulation.h"

namespace rasp {

namespace {
constexpr double kPi = 3.14159265358979323846;
/// A contact longer than this many scene steps is not an impact (the scene's dt does not resolve it, or
/// the sphere stays on the plate): an InputError instead of an endless loop.
constexpr long long kMaxContactSteps = 2000000;
}  // namespace

ObliqueSimulator::ObliqueSimulator(const Scene& baseline, int slots) : scene_(baseline) {
    scene_.gravity = Vec3::Zero();  // see the header
    for (int k = 0; k < std::max(1, slots); ++k) sims_.push_back(std::make_unique<Simulation>(scene_));
    const World& w = sims_[0]->world();
    if (w.size() != 1 || !w.clumps.empty())
        throw InputError(scene_.file + ": diagnose oblique_impact needs a scene with exactly one free sphere (found " +
                         std::to_string(w.size()) + " spheres, " + std::to_string(w.clumps.size()) + " clumps)");
    if (w.tools.size() != 1 || w.tools[0].collider)
        throw InputError(scene_.file + ": diagnose oblique_impact needs exactly one plane tool, the plate (found " +
                         std::to_string(w.tools.size()) + " tools" + (w.tools.size() == 1 ? ", a mesh" : "") + ")");
    const Tool& t = w.tools[0];
    if (t.def.rotation.enabled || t.def.translation.enabled)
        throw InputError(scene_.file + ": tool '" + t.def.name + "': diagnose oblique_impact needs a static plate");
    const std::string& ma = w.materials[w.material[0]].name;
    const std::string& mb = w.materials[t.material].name;
    bool found = false;
    for (size_t k = 0; k < scene_.pairs.size(); ++k)
        if ((scene_.pairs[k].materialA == ma && scene_.pairs[k].materialB == mb) ||
            (scene_.pairs[k].materialA == mb && scene_.pairs[k].materialB == ma)) {
            pairIndex_ = k;
            found = true;
        }
    if (!found) throw InputError(scene_.file + ": no interaction between the sphere's '" + ma + "' and the plate's '" + mb + "'");
    radius_ = w.radius[0];
    mass_ = w.mass[0];
}

ObliqueSimulator::~ObliqueSimulator() = default;

PairCoeffs ObliqueSimulator::coefficients(const ObliqueModel& model) const {
    const World& w = sims_[0]->world();
    PairDef p = scene_.pairs[pairIndex_];
    if (model.friction) p.friction = *model.friction;
    if (model.restitution) p.restitution = *model.restitution;
    if (model.tangentialStiffnessRatio) p.tangentialStiffnessRatio = *model.tangentialStiffnessRatio;
    if (model.rollingFriction) p.rollingFriction = *model.rollingFriction;
    return makePairCoeffs(w.materials[size_t(w.material[0])], w.materials[size_t(w.tools[0].material)], p);
}

ObliqueRebound ObliqueSimulator::run(double incidenceDeg, double speed, const PairCoeffs& c, int refine, int slot) const {
    Simulation& sim = *sims_[size_t(slot)];
    World& w = sim.world();
    const int a = w.material[0], bm = w.tools[0].material;
    w.pairs[size_t(a) * w.nMaterials + size_t(bm)] = c;
    w.pairs[size_t(bm) * w.nMaterials + size_t(a)] = c;
    const Tool& tool = w.tools[0];
    const Vec3 n = (tool.pose.rotation * tool.planeNormalLocal).normalized();
    // The tangential direction: the world x axis in the plane (else y), the same for every trial.
    Vec3 t = Vec3::UnitX() - Vec3::UnitX().dot(n) * n;
    if (t.norm() < 1e-6) t = Vec3::UnitY() - Vec3::UnitY().dot(n) * n;
    t.normalize();
    const Vec3 b = n.cross(t);  // spin axis of rolling forward along t
    const double th = incidenceDeg * kPi / 180.0;
    const double vn = speed * std::cos(th), vt = speed * std::sin(th);
    w.dt = scene_.time.dt / refine;
    w.step = 0;
    w.time = 0;
    w.x[0] = tool.pose.origin + (radius_ + 0.5 * vn * w.dt) * n;
    w.v[0] = vt * t - vn * n;
    w.omega[0].setZero();
    w.toolContacts[0].clear();
    sim.prepare();
    ObliqueRebound out;
    bool touched = false;
    const long long maxSteps = kMaxContactSteps * refine;
    while (out.steps < maxSteps) {
        sim.step();
        ++out.steps;
        const bool contact = !w.toolContacts[0].empty();
        if (contact) touched = true;
        if (touched && !contact) break;
    }
    w.dt = scene_.time.dt;
    if (out.steps >= maxSteps)
        throw InputError(scene_.file + ": the sphere did not leave the plate within " + std::to_string(maxSteps) +
                         " steps at incidence " + std::to_string(incidenceDeg) + " deg: check time.dt and the restitution");
    const Vec3 v = w.v[0], om = w.omega[0];
    const double vtOut = v.dot(t), vnOut = v.dot(n);
    // Contact point of the sphere: centre − r n; its velocity v + ω × (−r n).
    const double vcOut = (v + om.cross(-radius_ * n)).dot(t);
    out.vtRatio = vt > 0 ? vtOut / vt : std::numeric_limits<double>::quiet_NaN();
    out.vnRatio = vnOut / vn;
    out.reboundAngleDeg = std::atan2(vtOut, vnOut) * 180.0 / kPi;
    out.contactReboundAngleDeg = std::atan2(vcOut, vnOut) * 180.0 / kPi;
    out.spin = om.dot(b);
    return out;
}

}  // namespace rasp
