// Broadphase benchmark: what the choice of our own particle–particle neighbour list over Bullet's
// broadphase rests on (docs/bullet.md). Both are fed the same sequence of positions, taken from a real
// run of our engine, and each must give, every step, the sphere pairs closer than r_i + r_j + skin.
//
//   build/rasp_bench broadphase record SCENE.yaml STEPS FILE [KEY=VALUE ...]
//       runs SCENE with our engine (one thread; KEY=VALUE as --set) and writes its positions after
//       every step to FILE (bench/broadphase.sh keeps it in out/bench/).
//   build/rasp_bench broadphase replay FILE METHOD [STEPS]
//       feeds the recorded positions (the first STEPS steps, default all) to one METHOD, timing only
//       the method, and prints one line of key=value results. METHOD:
//         none          reads the positions only (the baseline of the peak memory);
//         list          our NeighborList as the engine uses it: rebuilt when a particle moved more than
//                       skin/2 since the last build (needsRebuild, then build; the engine makes that
//                       test inside its drift pass, so the separate pass here makes this an upper bound);
//         list-always   NeighborList::build at every step: the exact pair set of every step;
//         dbvt[=M]      btDbvtBroadphase, leaf margin gDbvtMargin = M [m] (default 0);
//         dbvt-deferred[=M]  the same with m_deferedcollide (trees collided once per step);
//         sap16, sap32  btAxisSweep3 (16-bit edge indices: at most 32 766 proxies, so not for 40 000
//                       spheres) and bt32BitAxisSweep3.
//       The Bullet methods keep one proxy per sphere, its box the sphere grown by skin/2 (two boxes
//       overlap on an axis exactly when the centres are within r_i + r_j + skin on it); every step they
//       move every proxy with setAabb, let the broadphase update its overlapping-pair cache
//       (calculateOverlappingPairs) and walk the cache, keeping the pairs whose centres are closer than
//       r_i + r_j + skin: what a Bullet-based DEM pays (btCollisionWorld::updateAabbs calls setAabb for
//       every active object each step) before its narrowphase, without the btCollisionWorld around it.
//
// Checks, outside the timed part: per step, the number of pairs within r_i + r_j + skin and of pairs in
// contact (closer than r_i + r_j), each with an order-independent digest of the pair set; the digests
// over all steps are printed, so the script can check that every method found the same pairs. (The list
// method's skin set is that of its last build, so only its contact digest is comparable; its list is a
// superset of the contacts by construction, which the contact digest confirms.)
//
// Time per step is the mean over the steps (rebuilds included), one thread (omp_set_num_threads(1));
// peak memory is the process's peak resident set (getrusage), of which the script subtracts that of
// `none`.
#include <omp.h>
#include <sys/resource.h>

#include <BulletCollision/BroadphaseCollision/btAxisSweep3.h>
#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/BroadphaseCollision/btOverlappingPairCache.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "sandbox/engine/neighbor_list.h"
#include "sandbox/engine/simulation.h"
#include "sandbox/scene/scene.h"

static_assert(sizeof(btScalar) == 8, "Bullet must be built and included with BT_USE_DOUBLE_PRECISION (bullet-float64)");

namespace {

using namespace rasp;
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

// The recording: a header, the radii, clumps and starting positions in double, then per frame the
// displacement from the start in float (half the size of doubles: a settled bed needs about a thousand
// steps for a few rebuilds, 40 000 spheres × 1 000 frames). Both methods read the same reconstructed
// doubles x0 + d; a float displacement of at most a few centimetres is off by at most a few nanometres
// from the engine's, which changes no timing.
constexpr char kMagic[8] = {'R', 'A', 'S', 'P', 'B', 'P', '1', '\0'};

struct Header {
    char magic[8];
    int64_t n;
    int64_t frames;
    double skin;
};

void writeAll(std::FILE* f, const void* p, size_t bytes) {
    if (std::fwrite(p, 1, bytes, f) != bytes) throw std::runtime_error("broadphase: short write");
}
void readAll(std::FILE* f, void* p, size_t bytes) {
    if (std::fread(p, 1, bytes, f) != bytes) throw std::runtime_error("broadphase: short read (truncated recording?)");
}

int record(const std::string& scenePath, long long steps, const std::string& path, std::vector<std::string> sets) {
    sets.insert(sets.begin(), "threads=1");
    Simulation sim(loadScene(scenePath, sets));
    sim.prepare();
    const World& w = sim.world();
    const size_t n = w.size();
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) throw std::runtime_error("broadphase: cannot write " + path);
    Header h{};
    std::memcpy(h.magic, kMagic, sizeof kMagic);
    h.n = int64_t(n);
    h.frames = steps + 1;
    h.skin = sim.neighbors().skin();
    writeAll(f, &h, sizeof h);
    writeAll(f, w.radius.data(), n * sizeof(double));
    writeAll(f, w.clump.data(), n * sizeof(int32_t));
    const std::vector<Vec3> x0 = w.x;
    writeAll(f, x0.data(), n * sizeof(Vec3));
    std::vector<float> d(3 * n, 0.0f);
    std::vector<Vec3> prev = x0;
    double maxStep = 0, sumStep = 0, maxFromStart = 0;
    const long long builds0 = sim.neighbors().builds;
    const auto t0 = Clock::now();
    for (long long s = 0; s <= steps; ++s) {
        if (s > 0) {
            sim.step();
            if (w.size() != n) throw std::runtime_error("broadphase: the scene changed its particle count");
            double stepMax = 0;
            for (size_t i = 0; i < n; ++i) stepMax = std::max(stepMax, (w.x[i] - prev[i]).norm());
            maxStep = std::max(maxStep, stepMax);
            sumStep += stepMax;
            prev = w.x;
        }
        for (size_t i = 0; i < n; ++i) {
            const Vec3 dx = w.x[i] - x0[i];
            maxFromStart = std::max(maxFromStart, dx.norm());
            for (int k = 0; k < 3; ++k) d[3 * i + size_t(k)] = float(dx[k]);
        }
        writeAll(f, d.data(), d.size() * sizeof(float));
    }
    if (std::fclose(f) != 0) throw std::runtime_error("broadphase: cannot write " + path);
    std::printf("recorded %s: %zu particles, %lld steps of dt = %g s in %.1f s; skin %g m; engine list builds %lld; "
                "largest displacement per step %.3g m (mean over steps %.3g m), largest from the start %.3g m\n",
                scenePath.c_str(), n, steps, w.dt, seconds(t0, Clock::now()), h.skin,
                sim.neighbors().builds - builds0, maxStep, steps > 0 ? sumStep / double(steps) : 0.0, maxFromStart);
    return 0;
}

struct Recording {
    std::FILE* f = nullptr;
    Header h{};
    std::vector<double> radius;
    std::vector<int32_t> clump;
    std::vector<Vec3> x0;
    std::vector<float> d;
    long dataStart = 0;

    explicit Recording(const std::string& path) {
        f = std::fopen(path.c_str(), "rb");
        if (!f) throw std::runtime_error("broadphase: cannot read " + path);
        readAll(f, &h, sizeof h);
        if (std::memcmp(h.magic, kMagic, sizeof kMagic) != 0) throw std::runtime_error("broadphase: " + path + " is no recording");
        const size_t n = size_t(h.n);
        radius.resize(n);
        clump.resize(n);
        x0.resize(n);
        d.resize(3 * n);
        readAll(f, radius.data(), n * sizeof(double));
        readAll(f, clump.data(), n * sizeof(int32_t));
        readAll(f, x0.data(), n * sizeof(Vec3));
        dataStart = std::ftell(f);
    }
    ~Recording() { std::fclose(f); }
    void rewind() { std::fseek(f, dataStart, SEEK_SET); }
    void next(std::vector<Vec3>& x) {
        readAll(f, d.data(), d.size() * sizeof(float));
        x.resize(x0.size());
        for (size_t i = 0; i < x0.size(); ++i)
            x[i] = x0[i] + Vec3(double(d[3 * i]), double(d[3 * i + 1]), double(d[3 * i + 2]));
    }
};

// Order-independent digest of a pair set: the sum of a 64-bit mix (splitmix64's finaliser) of each pair.
uint64_t mix(uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}
uint64_t pairKey(int i, int j) {
    if (i > j) std::swap(i, j);
    return mix((uint64_t(uint32_t(i)) << 32) | uint32_t(j));
}

/// Per-step pair sets, accumulated over the steps.
struct Tally {
    uint64_t skinDigest = 0, contactDigest = 0;
    double skinPairs = 0, contactPairs = 0, candidates = 0;
    long long firstSkinPairs = -1, lastSkinPairs = 0;
    void addStep(long long step, uint64_t skinSet, long long skinCount, uint64_t contactSet, long long contactCount,
                 long long candidateCount) {
        skinDigest += mix(skinSet + uint64_t(step) * 0x9e3779b97f4a7c15ULL);
        contactDigest += mix(contactSet + uint64_t(step) * 0x9e3779b97f4a7c15ULL);
        skinPairs += double(skinCount);
        contactPairs += double(contactCount);
        candidates += double(candidateCount);
        if (firstSkinPairs < 0) firstSkinPairs = skinCount;
        lastSkinPairs = skinCount;
    }
};

/// One broadphase under test. step() is timed; check() is not.
class Method {
public:
    virtual ~Method() = default;
    virtual void setup(Recording& rec, const std::vector<Vec3>& x) = 0;
    virtual void step(const std::vector<Vec3>& x) = 0;
    /// Adds the step's pair sets to the tally.
    virtual void check(long long step, const std::vector<Vec3>& x, Tally& t) = 0;
    virtual std::string extra() const { return ""; }
};

class NoMethod final : public Method {
public:
    void setup(Recording&, const std::vector<Vec3>&) override {}
    void step(const std::vector<Vec3>&) override {}
    void check(long long, const std::vector<Vec3>&, Tally&) override {}
};

/// Our Verlet list, as the engine runs it (always = false) or rebuilt every step.
class ListMethod final : public Method {
public:
    explicit ListMethod(bool always) : always_(always) {}
    void setup(Recording& rec, const std::vector<Vec3>& x) override {
        radius_ = rec.radius;
        clump_ = rec.clump;
        nl_.setSkin(rec.h.skin);
        nl_.build(x, radius_, clump_);
    }
    void step(const std::vector<Vec3>& x) override {
        if (always_ || nl_.needsRebuild(x)) nl_.build(x, radius_, clump_);
    }
    void check(long long s, const std::vector<Vec3>& x, Tally& t) override {
        uint64_t skinSet = 0, contactSet = 0;
        long long skinCount = 0, contactCount = 0;
        const int n = int(x.size());
        for (int i = 0; i < n; ++i)
            for (int e = nl_.rowStart[size_t(i)]; e < nl_.rowStart[size_t(i) + 1]; ++e) {
                const int j = nl_.partner[size_t(e)];
                const uint64_t k = pairKey(i, j);
                skinSet += k;
                ++skinCount;
                const double r = radius_[size_t(i)] + radius_[size_t(j)];
                const bool touch = (x[size_t(i)] - x[size_t(j)]).squaredNorm() < r * r;
                // As the force loop marks them: the next build carries the history of these entries over.
                nl_.touching[size_t(e)] = touch;
                if (touch) {
                    contactSet += k;
                    ++contactCount;
                }
            }
        t.addStep(s, skinSet, skinCount, contactSet, contactCount, skinCount);
    }
    std::string extra() const override { return " builds=" + std::to_string(nl_.builds); }

private:
    bool always_;
    NeighborList nl_;
    std::vector<double> radius_;
    std::vector<int32_t> clump_;
};

/// A Bullet broadphase with one proxy per sphere.
class BulletMethod final : public Method {
public:
    enum class Kind { Dbvt, Sap16, Sap32 };
    BulletMethod(Kind kind, double dbvtMargin, bool deferred = false)
        : kind_(kind), margin_(dbvtMargin), deferred_(deferred) {}
    // No destroyProxy: a sweep-and-prune removal walks the edge arrays and the pair cache, O(N) per
    // proxy (about a minute for 40 000), and the process ends here anyway.
    ~BulletMethod() override { (void)bp_.release(); }
    void setup(Recording& rec, const std::vector<Vec3>& x) override {
        radius_ = rec.radius;
        clump_ = rec.clump;
        skin_ = rec.h.skin;
        const size_t n = x.size();
        if (kind_ == Kind::Dbvt) {
            // Bullet's leaf margin is this process global (default 0.05 m: a whole tray for 1 mm spheres).
            gDbvtMargin = btScalar(margin_);
            auto dbvt = std::make_unique<btDbvtBroadphase>();
            // Deferred: setAabb only moves leaves; calculateOverlappingPairs then collides the trees once,
            // instead of querying the trees for every moved leaf.
            dbvt->m_deferedcollide = deferred_;
            bp_ = std::move(dbvt);
        } else {
            // The sweep-and-prune broadphases quantise into a fixed world box: that of every recorded frame.
            btVector3 lo, hi;
            worldBox(rec, lo, hi);
            if (kind_ == Kind::Sap16) {
                // Its edge indices are 16-bit and each proxy has two edges per axis plus the sentinels
                // (btAxisSweep3Internal.h: m_minEdges, m_pEdges of 2 × maxHandles).
                if (n > 32766) throw std::runtime_error("broadphase: btAxisSweep3 (16-bit) holds at most 32 766 proxies");
                bp_ = std::make_unique<btAxisSweep3>(lo, hi, (unsigned short)(n + 2), nullptr,
                                                     /*disableRaycastAccelerator=*/true);
            } else {
                bp_ = std::make_unique<bt32BitAxisSweep3>(lo, hi, (unsigned int)(n + 2), nullptr,
                                                          /*disableRaycastAccelerator=*/true);
            }
        }
        proxy_.resize(n);
        btVector3 lo, hi;
        // Each proxy is created as a point at the centre and then given its box with setAabb: createProxy
        // stores the exact box, and only an update adds the leaf margin, so otherwise the first timed
        // step would re-insert every leaf (a one-off of about one margin-0 step).
        for (size_t i = 0; i < n; ++i) {
            const btVector3 c(x[i].x(), x[i].y(), x[i].z());
            // The client object is the sphere's index + 1 (an opaque pointer to Bullet).
            proxy_[i] = bp_->createProxy(c, c, SPHERE_SHAPE_PROXYTYPE, reinterpret_cast<void*>(intptr_t(i) + 1),
                                         btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter, nullptr);
        }
        for (size_t i = 0; i < n; ++i) {
            box(x, i, lo, hi);
            bp_->setAabb(proxy_[i], lo, hi, nullptr);
        }
        bp_->calculateOverlappingPairs(nullptr);
    }
    void step(const std::vector<Vec3>& x) override {
        const auto t0 = Clock::now();
        btVector3 lo, hi;
        for (size_t i = 0; i < x.size(); ++i) {
            box(x, i, lo, hi);
            bp_->setAabb(proxy_[i], lo, hi, nullptr);
        }
        bp_->calculateOverlappingPairs(nullptr);
        const auto t1 = Clock::now();
        // The pairs within r_i + r_j + skin, as a DEM's pair loop would pick them out of the cache.
        const btBroadphasePairArray& pairs = bp_->getOverlappingPairCache()->getOverlappingPairArray();
        long long kept = 0;
        for (int k = 0; k < pairs.size(); ++k) {
            int i, j;
            if (within(pairs[k], x, skin_, i, j)) ++kept;
        }
        kept_ = kept;
        updateSeconds_ += seconds(t0, t1);
        walkSeconds_ += seconds(t1, Clock::now());
        ++steps_;
    }
    std::string extra() const override {
        char b[96];
        std::snprintf(b, sizeof b, " update_ms=%.4f walk_ms=%.4f", steps_ ? 1e3 * updateSeconds_ / double(steps_) : 0.0,
                      steps_ ? 1e3 * walkSeconds_ / double(steps_) : 0.0);
        return b;
    }
    void check(long long s, const std::vector<Vec3>& x, Tally& t) override {
        const btBroadphasePairArray& pairs = bp_->getOverlappingPairCache()->getOverlappingPairArray();
        uint64_t skinSet = 0, contactSet = 0;
        long long skinCount = 0, contactCount = 0;
        for (int k = 0; k < pairs.size(); ++k) {
            int i, j;
            if (within(pairs[k], x, skin_, i, j)) {
                skinSet += pairKey(i, j);
                ++skinCount;
            }
            if (within(pairs[k], x, 0.0, i, j)) {
                contactSet += pairKey(i, j);
                ++contactCount;
            }
        }
        if (s > 0 && skinCount != kept_) throw std::logic_error("broadphase: the timed walk and the check disagree");
        t.addStep(s, skinSet, skinCount, contactSet, contactCount, pairs.size());
    }

private:
    void box(const std::vector<Vec3>& x, size_t i, btVector3& lo, btVector3& hi) const {
        const double h = radius_[i] + 0.5 * skin_;
        lo.setValue(x[i].x() - h, x[i].y() - h, x[i].z() - h);
        hi.setValue(x[i].x() + h, x[i].y() + h, x[i].z() + h);
    }
    bool within(const btBroadphasePair& p, const std::vector<Vec3>& x, double extra, int& i, int& j) const {
        i = int(reinterpret_cast<intptr_t>(p.m_pProxy0->m_clientObject) - 1);
        j = int(reinterpret_cast<intptr_t>(p.m_pProxy1->m_clientObject) - 1);
        if (clump_[size_t(i)] >= 0 && clump_[size_t(i)] == clump_[size_t(j)]) return false;
        const double cut = radius_[size_t(i)] + radius_[size_t(j)] + extra;
        return (x[size_t(i)] - x[size_t(j)]).squaredNorm() < cut * cut;
    }
    void worldBox(Recording& rec, btVector3& lo, btVector3& hi) const {
        Vec3 a = Vec3::Constant(1e300), b = Vec3::Constant(-1e300);
        std::vector<Vec3> x;
        rec.rewind();
        for (int64_t f = 0; f < rec.h.frames; ++f) {
            rec.next(x);
            for (size_t i = 0; i < x.size(); ++i) {
                const double h = radius_[i] + skin_;
                a = a.cwiseMin(x[i] - Vec3::Constant(h));
                b = b.cwiseMax(x[i] + Vec3::Constant(h));
            }
        }
        rec.rewind();
        lo.setValue(a.x(), a.y(), a.z());
        hi.setValue(b.x(), b.y(), b.z());
    }

    Kind kind_;
    double margin_;
    bool deferred_;
    std::unique_ptr<btBroadphaseInterface> bp_;
    std::vector<btBroadphaseProxy*> proxy_;
    std::vector<double> radius_;
    std::vector<int32_t> clump_;
    double skin_ = 0;
    long long kept_ = 0;
    double updateSeconds_ = 0, walkSeconds_ = 0;  ///< the step's two parts: setAabb + calculateOverlappingPairs, the walk
    long long steps_ = 0;
};

int replay(const std::string& path, const std::string& method, long long maxSteps) {
    omp_set_num_threads(1);
    std::unique_ptr<Method> m;
    if (method == "none") m = std::make_unique<NoMethod>();
    else if (method == "list") m = std::make_unique<ListMethod>(false);
    else if (method == "list-always") m = std::make_unique<ListMethod>(true);
    else if (method.rfind("dbvt", 0) == 0) {
        // dbvt, dbvt=M, dbvt-deferred, dbvt-deferred=M
        std::string rest = method.substr(4);
        const bool deferred = rest.rfind("-deferred", 0) == 0;
        if (deferred) rest = rest.substr(9);
        if (!rest.empty() && rest[0] != '=') throw std::runtime_error("broadphase: unknown method '" + method + "'");
        m = std::make_unique<BulletMethod>(BulletMethod::Kind::Dbvt, rest.empty() ? 0.0 : std::atof(rest.c_str() + 1),
                                           deferred);
    }
    else if (method == "sap16") m = std::make_unique<BulletMethod>(BulletMethod::Kind::Sap16, 0.0);
    else if (method == "sap32") m = std::make_unique<BulletMethod>(BulletMethod::Kind::Sap32, 0.0);
    else throw std::runtime_error("broadphase: unknown method '" + method + "'");

    Recording rec(path);
    std::vector<Vec3> x;
    rec.next(x);
    const auto t0 = Clock::now();
    m->setup(rec, x);
    const double setupSeconds = seconds(t0, Clock::now());
    rec.rewind();
    rec.next(x);  // frame 0 again (a sweep-and-prune setup read every frame for its world box)
    Tally tally;
    m->check(0, x, tally);
    double stepSeconds = 0, worst = 0;
    const long long steps = maxSteps > 0 ? std::min<long long>(maxSteps, rec.h.frames - 1) : rec.h.frames - 1;
    for (long long s = 1; s <= steps; ++s) {
        rec.next(x);
        const auto a = Clock::now();
        m->step(x);
        const double dt = seconds(a, Clock::now());
        stepSeconds += dt;
        worst = std::max(worst, dt);
        m->check(s, x, tally);
    }
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    const double perStep = steps > 0 ? stepSeconds / double(steps) : 0.0;
    const double frames = double(steps + 1);
    std::printf("method=%s n=%lld steps=%lld setup_s=%.3f ms_per_step=%.4f worst_ms=%.3f particle_steps_per_s=%.4e "
                "peak_rss_mib=%.1f skin_pairs_mean=%.1f skin_pairs_first=%lld skin_pairs_last=%lld contacts_mean=%.1f "
                "candidates_mean=%.1f skin_digest=%016llx contact_digest=%016llx%s\n",
                method.c_str(), (long long)rec.h.n, steps, setupSeconds, 1e3 * perStep, 1e3 * worst,
                perStep > 0 ? double(rec.h.n) / perStep : 0.0, double(ru.ru_maxrss) / 1024.0, tally.skinPairs / frames,
                tally.firstSkinPairs, tally.lastSkinPairs, tally.contactPairs / frames, tally.candidates / frames,
                (unsigned long long)tally.skinDigest, (unsigned long long)tally.contactDigest, m->extra().c_str());
    return 0;
}

}  // namespace

int broadphaseBench(int argc, char** argv) {
    const std::string usage =
        "usage: rasp_bench broadphase record SCENE.yaml STEPS FILE [KEY=VALUE ...]\n"
        "       rasp_bench broadphase replay FILE none|list|list-always|dbvt[-deferred][=MARGIN]|sap16|sap32 [STEPS]\n";
    try {
        const std::string what = argc > 2 ? argv[2] : "";
        if (what == "record" && argc >= 6)
            return record(argv[3], std::atoll(argv[4]), argv[5], std::vector<std::string>(argv + 6, argv + argc));
        if (what == "replay" && (argc == 5 || argc == 6)) return replay(argv[3], argv[4], argc == 6 ? std::atoll(argv[5]) : 0);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "rasp_bench broadphase: %s\n", e.what());
        return 1;
    }
    std::fputs(usage.c_str(), stderr);
    return 2;
}
