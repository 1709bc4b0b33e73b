#include "sandbox/diagnose/flight_simulator.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <thread>

#include "sandbox/core/errors.h"
#include "sandbox/engine/simulation.h"

namespace rasp {

FlightSimulator::FlightSimulator(const Scene& baseline) : baseline_(baseline) {
    // The particle kind from the built world (lists, fills and particle files alike).
    Simulation probe(baseline_);
    const World& w = probe.world();
    if (!w.clumps.empty())
        throw InputError(baseline_.file + ": diagnose flow_tracks flies single spheres; the scene has " +
                         std::to_string(w.clumps.size()) + " clumps (use a baseline scene of the tracked particles)");
    double rMin = 1e300, rMax = 0;
    std::vector<std::string> mats;
    for (size_t i = 0; i < w.size(); ++i) {
        if (w.clump[i] >= 0) continue;
        rMin = std::min(rMin, w.radius[i]);
        rMax = std::max(rMax, w.radius[i]);
        const std::string& name = w.materials[w.material[i]].name;
        if (std::find(mats.begin(), mats.end(), name) == mats.end()) mats.push_back(name);
    }
    if (mats.empty())
        throw InputError(baseline_.file + ": diagnose flow_tracks takes the tracked particle from the scene's "
                         "particles, and the scene has none");
    if (mats.size() > 1 || rMax > rMin * (1 + 1e-9)) {
        std::ostringstream o;
        o.precision(6);
        o << baseline_.file << ": diagnose flow_tracks: the tracks do not say which particle they follow, so the "
          << "baseline scene must have one particle kind (one radius, one material); found radii " << rMin << " to "
          << rMax << " m and material(s)";
        for (const auto& m : mats) o << " " << m;
        o << " (use a scene of the tracked particles, e.g. scenes/measurements/flow_launch.yaml)";
        throw InputError(o.str());
    }
    radius_ = rMin;
    material_ = mats[0];
    for (size_t i = 0; i < w.size(); ++i)
        if (w.clump[i] < 0) { mass_ = w.mass[i]; break; }
    gravity_ = w.gravity;
    fluid_ = baseline_.fluid;

    flight_ = baseline_;
    flight_.particles.clear();
    flight_.clumps.clear();
    flight_.tools.clear();
    flight_.cameras.clear();
    flight_.metrics = MetricsDef{};
    flight_.experiment = ExperimentDef{};
    flight_.settle = SettleDef{};
    flight_.threads = 0;  // the Simulation must not change the process' OpenMP thread count
    // The time-step check's impact speed would otherwise be estimated from the free fall across the
    // batch's grid (metres); nothing touches in flight, and the stepping is at step_ anyway.
    flight_.time.impactSpeed = 1e-3;
    ParticleGroupDef g;
    g.kind = ParticleGroupDef::Kind::List;
    g.material = material_;
    flight_.particles.push_back(g);
}

std::vector<std::vector<Vec3>> FlightSimulator::run(const std::vector<FlightStart>& starts,
                                                    const std::vector<const std::vector<double>*>& times,
                                                    int threads) const {
    const int n = int(starts.size());
    threads = std::max(1, std::min(threads, n));
    std::vector<std::vector<Vec3>> out(static_cast<size_t>(n));
    if (n == 0) return out;
    // Round-robin chunks: flight i in chunk i % threads. Each flight's arithmetic is that of a lone
    // sphere (see the header), so the grouping does not change any result.
    // The layout of the whole batch (not of a chunk), so that a flight's arithmetic, which depends on
    // its grid origin at round-off level, is the same for any thread count.
    double travel = 0;
    const double g = gravity_.norm();
    for (int i = 0; i < n; ++i) {
        const double T = times[size_t(i)]->empty() ? 0.0 : times[size_t(i)]->back();
        // Drag only slows a sphere relative to free fall: |x(t) − x0| ≤ |v0| t + ½ g t².
        travel = std::max(travel, starts[size_t(i)].v0.norm() * T + 0.5 * g * T * T);
    }
    travel += 10 * radius_;
    // Never listed, never touching: spacing > 2r + skin + 2·travel, and the list is never rebuilt as no
    // sphere moves skin/2 = 1.25 travel from where it started.
    const double skin = 2.5 * travel;
    const double spacing = 2 * radius_ + skin + 2 * travel + 1e-3;
    const int side = std::max(1, int(std::ceil(std::cbrt(double(n)))));
    std::vector<Vec3> origin(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i)
        origin[size_t(i)] = spacing * Vec3(i % side, (i / side) % side, i / (side * side));
    std::vector<std::vector<int>> idx(static_cast<size_t>(threads));
    for (int i = 0; i < n; ++i) idx[size_t(i % threads)].push_back(i);
    auto work = [&](int c) {
        std::vector<FlightStart> s;
        std::vector<const std::vector<double>*> t;
        std::vector<Vec3> o;
        for (int i : idx[size_t(c)]) {
            s.push_back(starts[size_t(i)]);
            t.push_back(times[size_t(i)]);
            o.push_back(origin[size_t(i)]);
        }
        auto r = runChunk(s, t, o, skin);
        for (size_t k = 0; k < idx[size_t(c)].size(); ++k) out[size_t(idx[size_t(c)][k])] = std::move(r[k]);
    };
    if (threads == 1) {
        work(0);
    } else {
        // std::thread, not OpenMP: a small Simulation enters no OpenMP construct (parallel_loop.h).
        std::vector<std::thread> pool;
        for (int c = 0; c < threads; ++c) pool.emplace_back(work, c);
        for (auto& th : pool) th.join();
    }
    return out;
}

std::vector<std::vector<Vec3>> FlightSimulator::runChunk(const std::vector<FlightStart>& starts,
                                                         const std::vector<const std::vector<double>*>& times,
                                                         const std::vector<Vec3>& origin, double skin) const {
    const size_t n = starts.size();
    double tMax = 0;
    for (size_t i = 0; i < n; ++i) tMax = std::max(tMax, times[i]->empty() ? 0.0 : times[i]->back());
    Scene s = flight_;
    s.neighborSkin = skin;
    s.fluid = fluid_;
    for (size_t i = 0; i < n; ++i) {
        ParticleEntry e;
        e.position = origin[i];
        e.velocity = starts[i].v0;
        e.radius = radius_;
        s.particles[0].entries.push_back(e);
    }
    Simulation sim(s);
    World& w = sim.world();
    w.dt = step_;
    sim.prepare();

    std::vector<std::vector<Vec3>> out(n);
    std::vector<size_t> next(n, 0);
    for (size_t i = 0; i < n; ++i) out[i].resize(times[i]->size());
    auto emit = [&](double t0, double t1, const std::vector<Vec3>& xa, const std::vector<Vec3>& va) {
        const double h = t1 - t0;
        for (size_t i = 0; i < n; ++i) {
            const std::vector<double>& ti = *times[i];
            while (next[i] < ti.size() && ti[next[i]] <= t1 + 1e-15) {
                Vec3 p;
                if (h <= 0) {
                    p = w.x[i];
                } else {
                    // cubic Hermite on [t0, t1] from x and v at both ends
                    const double u = std::clamp((ti[next[i]] - t0) / h, 0.0, 1.0);
                    const double u2 = u * u, u3 = u2 * u;
                    p = (2 * u3 - 3 * u2 + 1) * xa[i] + (u3 - 2 * u2 + u) * h * va[i] + (-2 * u3 + 3 * u2) * w.x[i] +
                        (u3 - u2) * h * w.v[i];
                }
                out[i][next[i]] = starts[i].x0 + (p - origin[i]);
                ++next[i];
            }
        }
    };
    emit(0, 0, w.x, w.v);
    std::vector<Vec3> xPrev, vPrev;
    double t = 0;
    const long long steps = (long long)std::ceil(tMax / step_ - 1e-9);
    for (long long k = 0; k < steps; ++k) {
        xPrev = w.x;
        vPrev = w.v;
        sim.step();
        const double tNew = double(k + 1) * step_;
        emit(t, tNew, xPrev, vPrev);
        t = tNew;
    }
    // samples beyond the last step (rounding): the last state
    for (size_t i = 0; i < n; ++i)
        for (; next[i] < times[i]->size(); ++next[i]) out[i][next[i]] = starts[i].x0 + (w.x[i] - origin[i]);
    return out;
}

}  // namespace rasp
