// make_measurement: synthetic drop-test data from the independent truth of tools/drop_truth.h, for the
// example files in scenes/measurements/ (regenerate them with tools/make_measurements.sh).
//
//   make_measurement OUT.csv [--seed N] [--e E] [--yield-velocity VY] [--air-density RHO]
//                    [--drag-scale S] [--ax A] [--g G] [--fps F] [--noise SIGMA] [--heights h1,h2,...]
// Heights are of the sphere's centre above the plate at release [m].
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "tools/drop_truth.h"

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: make_measurement OUT.csv [--seed N] [--e E] [--yield-velocity VY] "
                             "[--air-density RHO] [--drag-scale S] [--ax A] [--g G] [--fps F] [--noise SIGMA] "
                             "[--heights h1,h2,...]\n");
        return 2;
    }
    rasp::truth::DropTruth p;
    rasp::truth::Camera cam;
    uint64_t seed = 1;
    std::vector<double> heights = {0.0305, 0.0405, 0.0505, 0.0605, 0.0705, 0.0805, 0.0905, 0.1005};
    for (int a = 2; a + 1 < argc; a += 2) {
        const std::string k = argv[a];
        const double v = std::atof(argv[a + 1]);
        if (k == "--seed") seed = std::strtoull(argv[a + 1], nullptr, 10);
        else if (k == "--e") p.restitution = v;
        else if (k == "--yield-velocity") p.yieldVelocity = v;
        else if (k == "--air-density") p.fluidDensity = v;
        else if (k == "--drag-scale") p.dragScale = v;
        else if (k == "--ax") p.extraAx = v;
        else if (k == "--g") p.g = v;
        else if (k == "--fps") cam.fps = v;
        else if (k == "--noise") cam.noise = v;
        else if (k == "--heights") {
            heights.clear();
            std::stringstream s(argv[a + 1]);
            std::string x;
            while (std::getline(s, x, ',')) heights.push_back(std::atof(x.c_str()));
        } else {
            std::fprintf(stderr, "make_measurement: unknown option '%s'\n", k.c_str());
            return 2;
        }
    }
    std::ofstream f(argv[1]);
    f << rasp::truth::dropCsv(p, heights, cam, seed);
    return f ? 0 : 1;
}
