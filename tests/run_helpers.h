#pragma once
// Helpers shared by the end-to-end tests that run scenes through `sandbox run` (rasp::runScene).
#include <doctest/doctest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sandbox/run/run_command.h"

namespace rasp::test {

/// RASP_TEST_QUICK set (the sanitizer build): long tests are skipped or shortened.
inline bool quickMode() {
    const char* v = std::getenv("RASP_TEST_QUICK");
    return v && *v && std::string(v) != "0";
}

/// The whole file (fails the test if it cannot be read).
inline std::string slurp(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    REQUIRE_MESSAGE(f.good(), "cannot read " << path);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

/// `sandbox run SCENE -o OUT [--set ...] [--resume] --quiet`; returns the exit code.
inline int runQuiet(const std::string& scene, const std::string& out, std::vector<std::string> sets = {},
                    bool resume = false) {
    RunOptions o;
    o.scenePath = scene;
    o.outDir = out;
    o.overrides = std::move(sets);
    o.resume = resume;
    o.quiet = true;
    return runScene(o);
}

}  // namespace rasp::test
