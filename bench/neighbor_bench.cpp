// Neighbour-list build benchmark (issue 7): the cost of one NeighborList::build on a settled bed, which
// the cutter scenes pay about every second step (their fastest particles move half the skin in two
// steps). Each build carries the history over from the previous list, as in a run.
//
//   build/rasp_bench neighbors [BED.csv] [BUILDS]     (default bench/cache/bed40k.csv, 40 builds)
//
// Reports nanoseconds per particle per build (median of the builds), entries per particle, and the
// peak memory from getrusage. Threads: OMP_NUM_THREADS.
#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "sandbox/engine/neighbor_list.h"
#include "sandbox/engine/world_build.h"

int neighborBench(int argc, char** argv) {
    using namespace rasp;
    const std::string path = argc > 2 ? argv[2] : "bench/cache/bed40k.csv";
    const int builds = argc > 3 ? std::max(1, std::atoi(argv[3])) : 40;
    const std::vector<ParticleEntry> bed = readParticleCsv(path);
    const size_t n = bed.size();
    std::vector<Vec3> x(n);
    std::vector<double> radius(n);
    std::vector<int32_t> clump(n, -1);
    double rMax = 0;
    for (size_t i = 0; i < n; ++i) {
        x[i] = bed[i].position;
        radius[i] = bed[i].radius;
        rMax = std::max(rMax, radius[i]);
    }
    NeighborList nl;
    nl.setSkin(0.25 * rMax);  // the sandbox's default skin (simulation.cpp)
    nl.build(x, radius, clump);
    for (char& t : nl.touching) t = 1;  // every entry carries history, the costly case of the merge
    std::vector<double> ns;
    for (int b = 0; b < builds; ++b) {
        const auto t0 = std::chrono::steady_clock::now();
        nl.build(x, radius, clump);
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        ns.push_back(s * 1e9 / double(n));
    }
    std::sort(ns.begin(), ns.end());
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    std::printf("neighbour-list build: %zu particles, %d threads, %.2f entries per particle\n", n,
                omp_get_max_threads(), double(nl.entries()) / double(n));
    std::printf("  %.1f ns per particle per build (median of %d; best %.1f, worst %.1f)\n", ns[ns.size() / 2],
                builds, ns.front(), ns.back());
    std::printf("  peak memory %.1f MiB\n", double(ru.ru_maxrss) / 1024.0);
    return 0;
}
