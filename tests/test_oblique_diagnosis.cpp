// sandbox diagnose, kind oblique_impact: the loader's errors, the published Kharaz, Gorham & Salman (2001)
// impacts, and a hidden friction offset in impacts simulated by LIGGGHTS 3.8 (an independent DEM code),
// plus the new pair key tangential_stiffness_ratio against Mindlin's default.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "contact_models/hertz_mindlin.h"
#include "sandbox/core/errors.h"
#include "sandbox/diagnose/diagnose_command.h"
#include "sandbox/diagnose/measurement.h"
#include "sandbox/diagnose/oblique_simulator.h"
#include "sandbox/engine/world.h"
#include "sandbox/scene/scene.h"
#include "tests/diagnosis_checks.h"
#include "tests/liggghts_truth.h"
#include "tests/run_helpers.h"
#include "tests/temp_dir.h"
#include "tools/drop_truth.h"

namespace {

const std::string kMeasurements = std::string(RASP_SOURCE_DIR) + "/scenes/measurements/";
const std::string kKharazScene = kMeasurements + "kharaz_oblique.yaml";

/// Writes m.yaml (+ data.csv) in `dir` and returns the InputError's message of loading it ("" if none).
std::string loadError(const rasp::test::TempDir& dir, const std::string& yaml, const std::string& csv) {
    std::ofstream(dir / "data.csv") << csv;
    std::ofstream(dir / "m.yaml") << yaml;
    try {
        rasp::loadMeasurement(dir / "m.yaml");
    } catch (const rasp::InputError& e) {
        return e.what();
    }
    return "";
}

rasp::Json runDiagnosis(const std::string& measurement) {
    rasp::DiagnoseOptions o;
    o.measurementPath = measurement;
    o.quiet = true;
    o.resamples = 500;
    return rasp::runDiagnosis(o);
}

}  // namespace

TEST_CASE("oblique_impact measurement: header, units, ranges and the measurement keys are checked") {
    rasp::test::TempDir dir("oblique_load");
    const std::string ok = "kind: oblique_impact\nscene: " + kKharazScene +
                           "\ndata: data.csv\nimpact_speed_m_s: 3.9\nnoise: {vt_ratio: 0.02}\n";
    CHECK(loadError(dir, ok, "trial,incidence_deg,vt_ratio\n1,10,0.7\n2,20,0.6\n").empty());
    // incidence outside [0, 90)
    CHECK(loadError(dir, ok, "trial,incidence_deg,vt_ratio\n1,90,0.7\n")
              .find("data.csv:2 (row 1), column incidence_deg: expected a value in [0, 90), found 90") != std::string::npos);
    CHECK(loadError(dir, ok, "trial,incidence_deg,vt_ratio\n1,-3,0.7\n").find("incidence_deg") != std::string::npos);
    // a ratio in percent
    const std::string pct = loadError(dir, ok, "trial,incidence_deg,vt_ratio\n1,10,70\n");
    CHECK(pct.find("column vt_ratio: expected |value| <= 1.5, found 70 (percent?") != std::string::npos);
    // unknown and repeated columns, a row with nothing measured
    CHECK(loadError(dir, ok, "trial,incidence_deg,vt\n1,10,0.7\n").find("unknown column 'vt'") != std::string::npos);
    CHECK(loadError(dir, ok, "trial,incidence_deg,vt_ratio,vt_ratio\n1,10,0.7,0.7\n").find("appears twice") !=
          std::string::npos);
    CHECK(loadError(dir, ok, "trial,incidence_deg,vt_ratio\n1,10,\n").find("no measured value") != std::string::npos);
    CHECK(loadError(dir, ok, "trial,angle\n1,10\n").find("expected the header trial,incidence_deg followed by") !=
          std::string::npos);
    // the measurement file: impact speed missing or in mm/s, noise missing for a column or for an unknown one
    const std::string csv = "trial,incidence_deg,vt_ratio\n1,10,0.7\n2,20,0.6\n";
    CHECK(loadError(dir, "kind: oblique_impact\nscene: " + kKharazScene + "\ndata: data.csv\nnoise: {vt_ratio: 0.02}\n", csv)
              .find("impact_speed_m_s") != std::string::npos);
    CHECK(loadError(dir, "kind: oblique_impact\nscene: " + kKharazScene +
                             "\ndata: data.csv\nimpact_speed_m_s: 3900\nnoise: {vt_ratio: 0.02}\n", csv)
              .find("mm/s?") != std::string::npos);
    CHECK(loadError(dir, "kind: oblique_impact\nscene: " + kKharazScene + "\ndata: data.csv\nimpact_speed_m_s: 3.9\nnoise: {}\n", csv)
              .find("vt_ratio") != std::string::npos);
    CHECK(loadError(dir, "kind: oblique_impact\nscene: " + kKharazScene +
                             "\ndata: data.csv\nimpact_speed_m_s: 3.9\nnoise: {vt_ratio: 0.02, spin_rad_s: 5}\n", csv)
              .find("spin_rad_s") != std::string::npos);
    // impact_speed_m_s belongs to oblique_impact only, noise_m to the other kinds
    CHECK(loadError(dir, "kind: drop_test\nscene: " + kKharazScene + "\ndata: data.csv\nimpact_speed_m_s: 3.9\n",
                    "drop,t,z\n1,0,0.1\n1,0.1,0.05\n1,0.2,0.01\n")
              .find("unknown key 'impact_speed_m_s'") != std::string::npos);
    CHECK(loadError(dir, ok + "noise_m: 2.0e-5\n", csv).find("unknown key 'noise_m'") != std::string::npos);
}

TEST_CASE("oblique_impact baseline: one sphere and one plane, else an error naming the scene") {
    rasp::test::TempDir dir("oblique_scene");
    std::ofstream(dir / "two.yaml") << "extends: " << kKharazScene
                                    << "\nset:\n  particles.0.list.spheres: [{position: [0, 0, 0.0026], radius: 2.5e-3}, "
                                       "{position: [0.01, 0, 0.0026], radius: 2.5e-3}]\n";
    std::string e;
    try {
        rasp::ObliqueSimulator s(rasp::loadScene(dir / "two.yaml"), 1);
    } catch (const rasp::InputError& x) {
        e = x.what();
    }
    CHECK(e.find("exactly one free sphere (found 2 spheres") != std::string::npos);
    std::ofstream(dir / "noplane.yaml") << "extends: " << kKharazScene << "\nset:\n  tools: []\n";
    e.clear();
    try {
        rasp::ObliqueSimulator s(rasp::loadScene(dir / "noplane.yaml"), 1);
    } catch (const rasp::InputError& x) {
        e = x.what();
    }
    INFO(e);
    CHECK((e.find("exactly one plane tool") != std::string::npos || e.find("tools") != std::string::npos));
}

TEST_CASE("tangential_stiffness_ratio: Mindlin's 4 G*/E* by default, kappa S_n when set; a range error names the key") {
    // Mindlin (1949): S_t = 8 G* sqrt(R* δ), S_n = 2 E* sqrt(R* δ); the key sets S_t = κ S_n. Exact (1e-12).
    rasp::MaterialDef a{"a", 3.8e11, 0.23, 4000}, b{"b", 7.0e10, 0.25, 2500};
    rasp::PairDef p;
    p.restitution = 0.98;
    p.friction = 0.092;
    rasp::ContactGeometry g{rasp::Vec3::UnitZ(), 1e-6, 2.5e-3, 2.6e-4, 2.5e-3, 0, rasp::Vec3::Zero(), rasp::Vec3::Zero()};
    const rasp::PairCoeffs mindlin = rasp::makePairCoeffs(a, b, p);
    const auto k0 = rasp::hertz_mindlin::stiffness(mindlin, g, g.overlap, mindlin.dampFactor);
    CHECK(k0.st == doctest::Approx(8 * mindlin.gStar * std::sqrt(2.5e-9)).epsilon(1e-12));
    p.tangentialStiffnessRatio = 0.6;
    const rasp::PairCoeffs kappa = rasp::makePairCoeffs(a, b, p);
    const auto k1 = rasp::hertz_mindlin::stiffness(kappa, g, g.overlap, kappa.dampFactor);
    CHECK(k1.st == doctest::Approx(0.6 * 2 * mindlin.eStar * std::sqrt(2.5e-9)).epsilon(1e-12));
    CHECK(k1.gammaT == doctest::Approx(k1.gammaN * std::sqrt(0.6)).epsilon(1e-12));
    rasp::test::TempDir dir("kappa_range");
    std::ofstream(dir / "s.yaml") << "extends: " << kKharazScene << "\nset:\n  interactions.1.tangential_stiffness_ratio: 5\n";
    std::string e;
    try {
        rasp::loadScene(dir / "s.yaml");
    } catch (const rasp::InputError& x) {
        e = x.what();
    }
    CHECK(e.find("tangential_stiffness_ratio") != std::string::npos);
}

TEST_CASE("diagnose oblique_impact: Kharaz, Gorham & Salman (2001) — the published impacts name the tangential stiffness") {
    // Independent truth: a published experiment (scenes/measurements/kharaz_oblique.csv, the paper's figures
    // as digitised in the Lethe repository). Near normal incidence the measured v_t'/v_t (0.79 at 1.8°)
    // and spin (136 rad/s at 6°) lie far from Mindlin's compliance with the published materials; above the
    // sliding limit the data follow the rigid-body sliding law the baseline already has. The diagnosis names
    // tangential_stiffness with κ below Mindlin's 4G*/E* = 0.857 for these materials (the value recorded in
    // docs/diagnose.md, 0.632 ± 0.022; tolerance 0.05, the fit's 2σ), explaining the held-out trials within the
    // noise, with a positive held-out gain.
    const rasp::Json d = runDiagnosis(kMeasurements + "kharaz_oblique_impact.yaml");
    INFO(d["verdict_reason"].get<std::string>());
    CHECK(d["verdict"].get<std::string>() == "tangential_stiffness");
    const rasp::Json& c = rasp::test::candidate(d, "tangential_stiffness");
    CHECK(c["parameters"]["tangential_stiffness_ratio"].get<double>() == doctest::Approx(0.632).epsilon(0.08));
    CHECK(d["residual_misfit"]["within_noise"].get<bool>());
    CHECK(d["gain"]["reduction"].get<double>() > 0.5);
}

TEST_CASE("diagnose oblique_impact: a friction offset hidden in LIGGGHTS impacts is found and recalibrated") {
    if (!rasp::test::liggghts::available()) {
        MESSAGE("skipped: liggghts is not on PATH (Debian package liggghts)");
        return;
    }
    // Independent truth: LIGGGHTS 3.8's Hertz–Mindlin (tests/liggghts_truth.h) with the Kharaz materials but
    // μ = 0.15 where the baseline scene says 0.092; ten incidences 5–77°, each v_t'/v_t, v_n'/v_n and spin,
    // with seeded Gaussian noise of the stated σ. Tolerance: μ within 3 % + 3σ (LIGGGHTS's unclamped dashpot
    // and its β formula change v_t' by far less than that in the sliding regime, where μ alone acts).
    rasp::test::TempDir dir("oblique_liggghts");
    rasp::test::liggghts::Pair p{3.8e11, 0.23, 7.0e10, 0.25, 0.98, 0.15, 2.5e-3, 4000};
    const double dt = 2e-8, speed = 3.9;
    std::string deck = rasp::test::liggghts::header(p, dt);
    const int n = 10;
    for (int i = 0; i < n; ++i) {
        const double th = (5 + 8 * i) * M_PI / 180;
        // 1 µm above the wall; each sphere 2 cm from the next (no contact between them)
        deck += rasp::test::liggghts::sphere(p, i + 1, 0, 0.02 * i, p.radius + 1e-6, speed * std::sin(th), -speed * std::cos(th));
    }
    deck += "fix integr all nve/sphere\nrun 2000\n" + rasp::test::liggghts::printResults(n);
    const auto res = rasp::test::liggghts::results(rasp::test::liggghts::run(dir.dir.string(), deck), n);
    rasp::truth::Gauss noise(41);
    std::ostringstream csv;
    csv.precision(10);
    csv << "trial,incidence_deg,vt_ratio,vn_ratio,spin_rad_s\n";
    for (int i = 0; i < n; ++i) {
        const double th = (5 + 8 * i) * M_PI / 180;
        const auto& f = res[size_t(i)];
        REQUIRE(f.vz > 0);  // rebounded
        csv << i + 1 << "," << 5 + 8 * i << "," << f.vx / (speed * std::sin(th)) + 0.005 * noise.next() << ","
            << f.vz / (speed * std::cos(th)) + 0.005 * noise.next() << "," << f.wy + 5 * noise.next() << "\n";
    }
    std::ofstream(dir / "data.csv") << csv.str();
    std::ofstream(dir / "m.yaml") << "kind: oblique_impact\nscene: " << kKharazScene
                                  << "\ndata: data.csv\nimpact_speed_m_s: 3.9\nnoise: {vt_ratio: 0.005, vn_ratio: 0.005, "
                                     "spin_rad_s: 5}\n";
    const rasp::Json d = runDiagnosis(dir / "m.yaml");
    INFO(d["verdict_reason"].get<std::string>());
    CHECK(d["verdict"].get<std::string>() == "friction_offset");
    const rasp::Json& c = rasp::test::candidate(d, "friction_offset");
    MESSAGE("LIGGGHTS mu = 0.15, diagnosed " << c["parameters"]["friction"].get<double>() << " +- "
                                             << c["uncertainty_1sigma"]["friction"].get<double>());
    CHECK(std::abs(c["parameters"]["friction"].get<double>() - 0.15) <
          0.03 * 0.15 + 3 * c["uncertainty_1sigma"]["friction"].get<double>());
    rasp::test::requireGain(d);
}
