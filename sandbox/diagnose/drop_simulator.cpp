#include "sandbox/diagnose/drop_simulator.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "contact_models/restitution_calibration.h"
#include "sandbox/core/errors.h"
#include "sandbox/engine/simulation.h"

namespace rasp {

namespace {
constexpr double kFlightStep = 2e-4;  ///< largest step in free flight [s] (see the header)
constexpr double kEntryPhase = 0.5;   ///< a contact starts half a contact step after the last flight step
constexpr long long kRestSteps = 2000;  ///< sustained contact [steps] ...
constexpr double kRestSpeed = 1e-3;     ///< ... slower than this [m/s]: at rest
constexpr double kRestApex = 1e-6;      ///< bounces lower than this [m] are rest (see the header)
}

DropSimulator::DropSimulator(const Scene& baseline) : scene_(baseline) {
    // One simulation per worker thread (omp_get_max_threads(): OMP_NUM_THREADS or the cores). A
    // one-particle step enters no OpenMP construct (parallel_loop.h), so the workers do not contend.
    const int nThreads = std::max(1, omp_get_max_threads());
    for (int k = 0; k < nThreads; ++k) sims_.push_back(std::make_unique<Simulation>(scene_));
    const World& w = sims_[0]->world();
    if (w.size() != 1 || !w.clumps.empty())
        throw InputError(scene_.file + ": diagnose drop_test needs a scene with exactly one free particle (found " +
                         std::to_string(w.size()) + " particles, " + std::to_string(w.clumps.size()) + " clumps)");
    if (w.tools.empty()) throw InputError(scene_.file + ": diagnose drop_test needs a plane tool (the plate)");
    for (const Tool& t : w.tools)
        if (t.collider || t.def.rotation.enabled || t.def.translation.enabled)
            throw InputError(scene_.file + ": tool '" + t.def.name +
                             "': diagnose drop_test supports static plane tools only (the plate)");
    particleMaterial_ = w.material[0];
}

DropSimulator::~DropSimulator() = default;

double DropSimulator::radius() const { return sims_[0]->world().radius[0]; }
double DropSimulator::gravityZ() const { return sims_[0]->world().gravity.z(); }
double DropSimulator::baselineRestitution() const {
    const World& w = sims_[0]->world();
    for (const PairDef& p : scene_.pairs)
        if ((p.materialA == w.materials[particleMaterial_].name && p.materialB == w.materials[w.tools[0].material].name) ||
            (p.materialB == w.materials[particleMaterial_].name && p.materialA == w.materials[w.tools[0].material].name))
            return p.restitution;
    return w.pair(particleMaterial_, w.tools[0].material).restitution;
}

void DropSimulator::setModel(const DropModel& model) {
    // The particle–tool pairs get the model's restitution law; the fluid applies to the whole world.
    World& w0 = sims_[0]->world();
    for (const Tool& t : w0.tools) {
        const int a = particleMaterial_, b = t.material;
        const PairDef* def = nullptr;
        for (const PairDef& p : scene_.pairs)
            if ((p.materialA == w0.materials[a].name && p.materialB == w0.materials[b].name) ||
                (p.materialA == w0.materials[b].name && p.materialB == w0.materials[a].name))
                def = &p;
        if (!def) continue;  // the scene parser guarantees coverage; kept safe
        PairDef p = *def;
        if (model.restitution) p.restitution = *model.restitution;
        if (model.yieldVelocity) p.yieldVelocity = *model.yieldVelocity;
        const PairCoeffs& cur = w0.pair(a, b);
        PairCoeffs c = cur;
        if (p.restitution != cur.restitution) c = makePairCoeffs(w0.materials[a], w0.materials[b], p);  // exact β
        c.yieldVelocity = p.yieldVelocity;
        for (auto& s : sims_) {
            World& w = s->world();
            w.pairs[size_t(a) * w.nMaterials + b] = c;
            w.pairs[size_t(b) * w.nMaterials + a] = c;
        }
    }
    for (auto& s : sims_) s->world().fluid = model.fluid ? model.fluid : scene_.fluid;
}

DropTrajectory DropSimulator::run(double x0, double z0, const std::vector<double>& times, int thread) const {
    Simulation& sim = *sims_[size_t(thread)];
    World& w = sim.world();
    const double dtScene = scene_.time.dt;
    const double y0 = w.x[0].y();
    w.x[0] = Vec3(x0, y0, z0);
    w.v[0].setZero();
    w.omega[0].setZero();
    w.toolContacts[0].clear();
    w.step = 0;
    w.time = 0;
    w.dt = dtScene;
    sim.prepare();
    const double r = w.radius[0];
    DropTrajectory out;
    out.x.resize(times.size());
    out.z.resize(times.size());
    double t = 0, tPrev = 0;
    Vec3 xPrev = w.x[0];
    size_t k = 0;
    bool inContact = false;
    long long contactSteps = 0;
    while (k < times.size()) {
        // Samples at or before t: exact on landed steps, linear between the short steps of a contact.
        while (k < times.size() && times[k] <= t + 1e-12) {
            const double span = t - tPrev;
            const double a = span > 0 ? std::clamp((times[k] - tPrev) / span, 0.0, 1.0) : 1.0;
            const Vec3 p = xPrev + a * (w.x[0] - xPrev);
            out.x[k] = p.x();
            out.z[k] = p.z();
            ++k;
        }
        if (k == times.size()) break;
        const double dtC = dtScene / contactRefine_;  // contact step
        double h = dtC;
        const bool contact = !w.toolContacts[0].empty();
        if (!contact) {
            // Flight: step to the sample times, and to half a scene step of travel before the nearest
            // plane (solved under gravity alone, exact for Verlet's constant-force flight). The contact
            // then starts at the same phase within a scene step every time, and no long step ends
            // with a contact force that its half kick would apply for half a long step.
            double tNear = 1e300;
            bool near = false;
            for (const Tool& tool : w.tools) {
                const Vec3 n = tool.pose.rotation * tool.planeNormalLocal;
                const double u = -w.v[0].dot(n);                           // approach speed [m/s]
                const double a = -w.gravity.dot(n);                        // approach acceleration [m/s²]
                const double uNext = std::max(u, 0.0) + std::max(a, 0.0) * dtC;
                const double d = (w.x[0] - tool.pose.origin).dot(n) - r - kEntryPhase * uNext * dtC;
                if (d <= 1e-3 * uNext * dtC) { near = true; continue; }
                double tau = 1e300;  // first τ ≥ 0 with d − u τ − a τ²/2 = 0
                if (std::abs(a) > 1e-12) {
                    const double disc = u * u + 2 * a * d;
                    if (disc >= 0)
                        for (double q : {(-u + std::sqrt(disc)) / a, (-u - std::sqrt(disc)) / a})
                            if (q >= 0) tau = std::min(tau, q);
                } else if (u > 0) {
                    tau = d / u;
                }
                tNear = std::min(tNear, tau);
            }
            if (!near) h = std::max(std::min({kFlightStep, tNear, times[k] - t}), 1e-3 * dtC);
        }
        const Vec3 vBefore = w.v[0];
        xPrev = w.x[0];
        tPrev = t;
        w.dt = h;
        sim.step();
        t += h;
        const bool nowContact = !w.toolContacts[0].empty();
        if (nowContact && !inContact) {
            const Vec3 n = w.toolContacts[0][0].normal;
            const double vImp = std::max(0.0, -vBefore.dot(n));
            out.impactSpeeds.push_back(vImp);
            if (out.impactSpeeds.size() == 1) out.firstImpactTime = tPrev;
            // A bounce that could rise less than kRestApex above the plate (v² / 2g) is not resolved:
            // the particle stays within kRestApex of where it touched, and is taken to be at rest there.
            const double gN = std::abs(w.gravity.dot(n));
            if (gN > 0 && vImp * vImp < 2 * gN * kRestApex) {
                for (; k < times.size(); ++k) {
                    out.x[k] = w.x[0].x();
                    out.z[k] = w.x[0].z();
                }
                break;
            }
        }
        inContact = nowContact;
        contactSteps = nowContact ? contactSteps + 1 : 0;
        if (contactSteps > kRestSteps * contactRefine_ && w.v[0].norm() < kRestSpeed) {
            // At rest on the plate (see the header): the remaining samples keep this position.
            for (; k < times.size(); ++k) {
                out.x[k] = w.x[0].x();
                out.z[k] = w.x[0].z();
            }
        }
    }
    w.dt = dtScene;
    return out;
}

}  // namespace rasp
