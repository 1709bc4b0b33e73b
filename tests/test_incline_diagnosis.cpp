// sandbox diagnose, kind incline: the contact extensions it fits (stick–slip kinetic friction, SJKR-type
// cohesion) against analytic results, the in-process incline simulator against an independent rigid-body
// truth (tools/incline_truth.h), and end-to-end hidden-effect tests: an effect is hidden in synthetic data
// at a seeded random magnitude and the verdict must name it, recover its parameter and show a positive
// held-out gain; clean data give none, an effect outside the vocabulary gives unexplained.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "sandbox/diagnose/diagnose_command.h"
#include "sandbox/core/errors.h"
#include "sandbox/diagnose/incline_simulator.h"
#include "sandbox/diagnose/measurement.h"
#include "sandbox/scene/scene.h"
#include "sandbox/engine/simulation.h"
#include "tests/diagnosis_checks.h"
#include "tests/run_helpers.h"
#include "tests/temp_dir.h"
#include "tools/incline_truth.h"

namespace {
const std::string kSled = std::string(RASP_SOURCE_DIR) + "/scenes/inclined_plane.yaml";
const std::string kBall = std::string(RASP_SOURCE_DIR) + "/scenes/inclined_plane_sphere.yaml";
constexpr double kDeg = M_PI / 180.0;

/// E* of zirconia (E 50 MPa, ν 0.3) on Al 6061 (E 68.9 GPa, ν 0.33), as in the scenes (Hertz 1882).
double eStarStudy() { return 1.0 / ((1 - 0.09) / 5.0e7 + (1 - 0.33 * 0.33) / 6.89e10); }

/// A scene with the three-sphere sled resting on a static plane tilted by `angleDeg` about x, with the
/// given pair keys for the sled–plate pair (appended to the interaction entry).
std::string sledOnSlope(double angleDeg, const std::string& pairKeys, const std::string& velocity) {
    const double a = angleDeg * kDeg, r = 5e-4;
    std::ostringstream s;
    s.precision(17);
    s << "name: slope\ncontact_model: hertz_mindlin_epsd2\ngravity: [0, 0, -9.81]\n"
      << "time: {dt: 3.0e-6, duration: 0.1, impact_speed: 0.01}\n"
      << "materials:\n  zirconia: {youngs_modulus: 5.0e7, poisson_ratio: 0.3, density: 6000}\n"
      << "  al6061: {youngs_modulus: 6.89e10, poisson_ratio: 0.33, density: 2700}\n"
      << "interactions:\n  - {pair: [zirconia, zirconia], restitution: 0.5, friction: 0.5, rolling_friction: 0.05}\n"
      << "  - {pair: [zirconia, al6061], restitution: 0.65, friction: 0.154, rolling_friction: 0.05" << pairKeys << "}\n"
      << "clumps:\n  - name: sled\n    material: zirconia\n"
      << "    position: [0, " << -r * std::sin(a) << ", " << r * std::cos(a) << "]\n"
      << "    velocity: " << velocity << "\n"
      << "    spheres:\n      - {offset: [3.0e-3, 0, 0], radius: 5.0e-4}\n"
      << "      - {offset: [-1.5e-3, " << 2.598076211353316e-3 * std::cos(a) << ", " << 2.598076211353316e-3 * std::sin(a)
      << "], radius: 5.0e-4}\n"
      << "      - {offset: [-1.5e-3, " << -2.598076211353316e-3 * std::cos(a) << ", " << -2.598076211353316e-3 * std::sin(a)
      << "], radius: 5.0e-4}\n"
      << "tools:\n  - name: plate\n    material: al6061\n    plane: {normal: [0, 0, 1]}\n    position: [0, 0, 0]\n"
      << "    orientation: {axis: [1, 0, 0], angle_deg: " << angleDeg << "}\n"
      << "output: {vtk_interval: 0, progress_interval: 100}\n";
    return s.str();
}

/// Down-slope velocity [m/s] of the sled on the slope after `time` seconds.
double slideVelocity(rasp::Simulation& sim, double angleDeg, double time) {
    rasp::World& w = sim.world();
    sim.prepare();
    const long long n = std::llround(time / w.dt);
    for (long long k = 0; k < n; ++k) sim.step();
    const rasp::Vec3 down(0, -std::cos(angleDeg * kDeg), -std::sin(angleDeg * kDeg));
    return w.clumps[0].v.dot(down);
}
}  // namespace

TEST_CASE("kinetic friction: a sliding sled decelerates at g (mu_k cos(theta) - sin(theta)), sticks below mu_s") {
    // Block on a slope (any mechanics text, e.g. Meriam & Kraige, Statics §6/3): sliding, the Coulomb
    // force is μ_k N with N = m g cos θ, so dv/dt = g (sin θ − μ_k cos θ); at rest it holds while
    // tan θ ≤ μ_s. θ = 7° (tan θ = 0.1228) between μ_k = 0.11 and μ_s = 0.154.
    const double th = 7.0, muK = 0.11, g = 9.81;
    const double v0 = 0.02;  // started sliding down the slope [m/s]
    const std::string vel = "[0, " + std::to_string(-v0 * std::cos(th * kDeg)) + ", " +
                            std::to_string(-v0 * std::sin(th * kDeg)) + "]";
    rasp::Simulation slide(rasp::parseSceneString(sledOnSlope(th, ", kinetic_friction: {coefficient: 0.11, weakening_distance: 1.0e-6}", vel), "slope.yaml"));
    const double t1 = 0.02, t2 = 0.06;
    const double va = slideVelocity(slide, th, t1);
    const double vb = slideVelocity(slide, th, t2 - t1);
    const double aExpected = g * (std::sin(th * kDeg) - muK * std::cos(th * kDeg));  // +0.123 m/s²
    // Tolerance 2 % of a (Hertz contact settling and the dashpot-free sliding force: |F_t| = μ_k F_n
    // exactly; the normal-force oscillation after the start has decayed by t1).
    CHECK((vb - va) / (t2 - t1) == doctest::Approx(aExpected).epsilon(0.02));
    // Without kinetic_friction (μ_k = μ_s = 0.154 > tan θ) the same start decelerates:
    rasp::Simulation plain(rasp::parseSceneString(sledOnSlope(th, "", vel), "slope.yaml"));
    const double pa = slideVelocity(plain, th, t1);
    const double pb = slideVelocity(plain, th, t2 - t1);
    CHECK((pb - pa) / (t2 - t1) ==
          doctest::Approx(g * (std::sin(th * kDeg) - 0.154 * std::cos(th * kDeg))).epsilon(0.02));
    // Started at rest, μ_s holds it although tan θ > μ_k: it must not creep (< 1 µm in 0.06 s, whereas
    // sliding at μ_k would cover ½ a t² = 220 µm).
    rasp::Simulation rest(rasp::parseSceneString(sledOnSlope(th, ", kinetic_friction: {coefficient: 0.11, weakening_distance: 1.0e-6}", "[0, 0, 0]"), "slope.yaml"));
    const rasp::Vec3 x0 = rest.world().clumps[0].x;
    slideVelocity(rest, th, 0.06);
    CHECK((rest.world().clumps[0].x - x0).norm() < 1e-6);
}

TEST_CASE("cohesion: the rest overlap solves the Hertz balance with the SJKR pull, k_c pi R delta") {
    // A sphere resting on a plate: 4/3 E* sqrt(R) δ^{3/2} = m g + k_c π R δ (Hertz 1882 with the
    // cohesive pull added; solved here by bisection in tools/incline_truth.h, independent of the kernel).
    // Tolerance 1e-4 relative (the rest state after 0.05 s of damped settling).
    for (double kc : {0.0, 2e4, 2e5}) {
        const std::string keys = kc > 0 ? ", cohesion_energy_density: " + std::to_string(kc) : "";
        rasp::Simulation sim(rasp::parseSceneString(sledOnSlope(0.0, keys, "[0, 0, 0]"), "flat.yaml"));
        slideVelocity(sim, 0.0, 0.05);
        const rasp::World& w = sim.world();
        incline_truth::Truth T;
        T.cohesion = kc;
        T.eStar = eStarStudy();
        const double m = w.clumps[0].mass;
        // The sled's three spheres share the weight equally on a level plate.
        const double fc = incline_truth::cohesionForce(T, m, 0.0);
        double deltaTruth;
        {
            const double load = m * 9.81 / 3;
            const double kh = 4.0 / 3.0 * T.eStar * std::sqrt(5e-4);
            deltaTruth = kc > 0 ? fc / 3 / (kc * M_PI * 5e-4) : std::pow(load / kh, 2.0 / 3.0);
        }
        for (int i = 0; i < 3; ++i) {
            const double delta = 5e-4 - w.x[size_t(i)].z();
            INFO("k_c " << kc << " sphere " << i);
            CHECK(delta == doctest::Approx(deltaTruth).epsilon(1e-4));
        }
        if (kc == 2e5) CHECK(fc > 0.5 * m * 9.81);  // the pull is a large fraction of the weight: not vacuous
    }
}

TEST_CASE("scene keys kinetic_friction and cohesion_energy_density: range errors name the key") {
    auto err = [](const std::string& keys) {
        try {
            rasp::parseSceneString(sledOnSlope(5.0, keys, "[0, 0, 0]"), "bad.yaml");
        } catch (const rasp::InputError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    const std::string a = err(", kinetic_friction: {coefficient: 0.2, weakening_distance: 1.0e-6}");
    CHECK(a.find("kinetic_friction") != std::string::npos);
    CHECK(a.find("[0, 0.154]") != std::string::npos);
    CHECK(err(", kinetic_friction: {coefficient: 0.1}").find("weakening_distance") != std::string::npos);
    CHECK(err(", cohesion_energy_density: -1").find("cohesion_energy_density") != std::string::npos);
    CHECK(err(", kinetic_friction: {coefficient: 0.1, weakening_distance: 1.0e-6}, cohesion_energy_density: 100").empty());
}

TEST_CASE("incline simulator: onset angles match the rigid-body truth (sled slides, sphere rolls)") {
    // The fast-forwarded in-process run (incline_simulator.h) against tools/incline_truth.h with the
    // same μ: the protocol angle (slid 0.1 mm) includes the detection lag at 0.2°/s (≈ 0.05°).
    // Tolerance 0.005° (1/10 of the smallest angle noise the diagnosis assumes; the DEM's elastic
    // tangential compliance and the frame change are far below it).
    rasp::InclineSimulator sled(rasp::loadScene(kSled));
    const rasp::InclineRun r = sled.run(0, 0);
    REQUIRE(r.complete);
    incline_truth::Truth T;  // μ_s = μ_k = 0.154, 8° + 0.2°/s
    const double truth = incline_truth::onsetAngle(T, sled.sceneMass());
    CHECK(r.onsetAngleDeg == doctest::Approx(truth).epsilon(0.005 / truth));
    CHECK(truth - std::atan(0.154) / kDeg > 0.02);  // the lag is resolved, not vacuous
    // The study: μ = tan θ = 0.154 ± 0.003 (Riccobono et al. §5.2).
    CHECK(std::tan(r.onsetAngleDeg * kDeg) == doctest::Approx(0.154).epsilon(0.003 / 0.154));
    // Kinetic friction shortens the lag: the body accelerates at once.
    rasp::InclineModel mk;
    mk.kineticFriction = 0.14;
    sled.setModel(mk);
    T.muK = 0.14;
    CHECK(sled.run(0, 0).onsetAngleDeg == doctest::Approx(incline_truth::onsetAngle(T, sled.sceneMass())).epsilon(1e-3));
    // The sphere rolls at tan θ = μ_r.
    rasp::InclineSimulator ball(rasp::loadScene(kBall));
    const rasp::InclineRun b = ball.run(0, 0);
    REQUIRE(b.complete);
    incline_truth::Truth R;
    R.startDeg = 2;
    R.rolls = true;
    R.muR = 0.05;
    const double truthB = incline_truth::onsetAngle(R, ball.sceneMass());
    CHECK(b.onsetAngleDeg == doctest::Approx(truthB).epsilon(0.005 / truthB));
}

namespace {

/// Seeded random magnitude in [lo, hi].
double draw(std::mt19937_64& g, double lo, double hi) { return lo + (hi - lo) * (double(g() >> 11) / 9007199254740992.0); }
/// ±[lo, hi] with a random sign.
double drawSigned(std::mt19937_64& g, double lo, double hi) { return (g() & 1 ? 1 : -1) * draw(g, lo, hi); }

/// Writes the measurement (YAML + CSV) and runs the diagnosis.
rasp::Json diagnose(const std::string& scene, const std::string& csv, const std::string& noiseLine, const std::string& tag) {
    rasp::test::TempDir dir("incline_" + tag);
    std::ofstream(dir / "data.csv") << csv;
    std::ofstream(dir / "m.yaml") << "kind: incline\nscene: " << scene << "\ndata: data.csv\n" << noiseLine << "\n";
    rasp::DiagnoseOptions o;
    o.measurementPath = dir / "m.yaml";
    o.quiet = true;
    o.resamples = 500;
    return rasp::runDiagnosis(o);
}

using rasp::test::candidate;
using rasp::test::requireGain;

double sledMass() { return rasp::InclineSimulator(rasp::loadScene(kSled)).sceneMass(); }

}  // namespace

TEST_CASE("diagnose incline: a hidden friction offset in the angles is found and recalibrated") {
    if (rasp::test::quickMode()) return;
    std::mt19937_64 g(21);
    incline_truth::Truth T;
    T.muS = T.muK = 0.154 + drawSigned(g, 0.006, 0.02);  // the scene says 0.154
    const double sigma = draw(g, 0.05, 0.2);
    // Two sled masses (a plain and a loaded sled), so that cohesion, whose effect falls with the load,
    // cannot mimic the offset: with one mass a raised angle is ambiguous (see the test below).
    std::vector<double> m;
    for (double f : {1.0, 2.0})
        for (int k = 0; k < 5; ++k) m.push_back(f * sledMass());
    const rasp::Json d = diagnose(kSled, incline_truth::angleCsv(T, m, true, sigma, 31), "noise_deg: " + std::to_string(sigma), "offset");
    INFO(d["verdict_reason"].get<std::string>() << " mu " << T.muS << " sigma " << sigma);
    CHECK(d["verdict"].get<std::string>() == "friction_offset");
    const rasp::Json& c = candidate(d, "friction_offset");
    // Recovered within 3σ of the fit plus 2e-4 (the DEM–truth angle agreement, 0.005° ≈ 9e-5 in μ).
    CHECK(std::abs(c["parameters"]["friction"].get<double>() - T.muS) <
          3 * c["uncertainty_1sigma"]["friction"].get<double>() + 2e-4);
    requireGain(d);
}

TEST_CASE("diagnose incline: hidden cohesion is told from a friction offset by sleds of different mass") {
    if (rasp::test::quickMode()) return;
    std::mt19937_64 g(22);
    const double m0 = sledMass();
    incline_truth::Truth T;
    T.eStar = eStarStudy();
    // k_c so that the pull is 5–20 % of the scene sled's weight at rest (tan θ rises by that fraction).
    const double frac = draw(g, 0.05, 0.2);
    {
        double lo = 0, hi = 1e7;
        for (int it = 0; it < 100; ++it) {
            T.cohesion = 0.5 * (lo + hi);
            (incline_truth::cohesionForce(T, m0, 0) < frac * m0 * 9.81 ? lo : hi) = T.cohesion;
        }
    }
    const double sigma = draw(g, 0.05, 0.15);
    std::vector<double> m;
    for (double f : {0.5, 2.0})
        for (int k = 0; k < 5; ++k) m.push_back(f * m0);
    const rasp::Json d = diagnose(kSled, incline_truth::angleCsv(T, m, true, sigma, 32), "noise_deg: " + std::to_string(sigma), "cohesion");
    INFO(d["verdict_reason"].get<std::string>() << " k_c " << T.cohesion << " sigma " << sigma);
    CHECK(d["verdict"].get<std::string>() == "cohesion");
    const rasp::Json& c = candidate(d, "cohesion");
    // Recovered within 10 % + 3σ (the cohesive pull is 5–20 % of the load; 10 % of it is ≤ 0.03° of angle).
    CHECK(std::abs(c["parameters"]["cohesion_energy_density"].get<double>() - T.cohesion) <
          0.1 * T.cohesion + 3 * c["uncertainty_1sigma"]["cohesion_energy_density"].get<double>());
    requireGain(d);
}

TEST_CASE("diagnose incline: cohesion from one sled mass is ambiguous with a friction offset, and says what would separate them") {
    if (rasp::test::quickMode()) return;
    // tan θ = μ (1 + F_c / (m g cos θ)): with one mass, a friction offset explains the same angles. The
    // data come from the rigid-block truth (tools/incline_truth.h, not the DEM), so both candidates fit
    // them only as well as the DEM reproduces that truth (0.005°, the simulator test above).
    const double m0 = sledMass();
    incline_truth::Truth T;
    T.eStar = eStarStudy();
    T.cohesion = 4e4;
    const rasp::Json d = diagnose(kSled, incline_truth::angleCsv(T, std::vector<double>(10, m0), false, 0.1, 33), "noise_deg: 0.1", "coh1");
    INFO(d.dump(1));
    REQUIRE(d["verdict"].get<std::string>() == "ambiguous");
    const rasp::Json& a = d["ambiguous"];
    std::vector<std::string> causes;
    for (const rasp::Json& c : a["candidates"]) causes.push_back(c["cause"].get<std::string>());
    CHECK(std::find(causes.begin(), causes.end(), "cohesion") != causes.end());
    CHECK(std::find(causes.begin(), causes.end(), "friction_offset") != causes.end());
    for (const rasp::Json& c : a["candidates"]) {
        CHECK(!c["parameters"].empty());
        if (c["cause"] == "cohesion") {
            // The Bond number of the truth's pull: F_c/W per contact from the rigid-block truth's Hertz balance
            // (incline_truth::cohesionForce is the whole sled's pull), within 5 % (the fitted k_c's error).
            const double bond = incline_truth::cohesionForce(T, m0, 0) / (m0 * 9.81);
            CHECK(c["plausibility"]["values"]["bond_number"].get<double>() == doctest::Approx(bond).epsilon(0.05));
            CHECK(c["plausibility"]["plausible"].is_boolean());
        }
        if (c["cause"] == "friction_offset") CHECK(c["plausibility"]["plausible"].get<bool>());
    }
    // The separating measurement: angles at a second sled mass.
    bool mass = false;
    for (const rasp::Json& m : a["discriminating_measurement"])
        mass |= m["measurement"].get<std::string>().find("second body mass") != std::string::npos;
    CHECK(mass);
}

TEST_CASE("diagnose incline: a hidden rolling resistance is found from a rolling sphere's angles") {
    if (rasp::test::quickMode()) return;
    std::mt19937_64 g(23);
    incline_truth::Truth T;
    T.startDeg = 2;
    T.rolls = true;
    // The scene says 0.05; the truth's is lower (the scene overestimates the resistance). A higher μ_r
    // from one sphere size is ambiguous with cohesion (tan θ = μ_r (1 + F_c/N), and F_c/N changes only
    // as N^{-1/3} with the mass), and the diagnosis says so: unexplained, not a forced name.
    T.muR = 0.05 - draw(g, 0.004, 0.012);  // onset 2.2–2.6°, above the 2° start (below it, it rolls at once)
    const double sigma = draw(g, 0.05, 0.2);
    const double mb = rasp::InclineSimulator(rasp::loadScene(kBall)).sceneMass();
    const rasp::Json d = diagnose(kBall, incline_truth::angleCsv(T, std::vector<double>(10, mb), false, sigma, 34),
                                  "noise_deg: " + std::to_string(sigma), "rolling");
    INFO(d["verdict_reason"].get<std::string>() << " mu_r " << T.muR << " sigma " << sigma);
    CHECK(d["verdict"].get<std::string>() == "rolling_resistance");
    const rasp::Json& c = candidate(d, "rolling_resistance");
    CHECK(std::abs(c["parameters"]["rolling_friction"].get<double>() - T.muR) <
          3 * c["uncertainty_1sigma"]["rolling_friction"].get<double>() + 2e-4);
    requireGain(d);
}

TEST_CASE("diagnose incline: hidden kinetic friction is found from the slide s(t)") {
    if (rasp::test::quickMode()) return;
    std::mt19937_64 g(24);
    incline_truth::Truth T;
    T.muK = 0.154 - draw(g, 0.004, 0.02);
    const double sigma = draw(g, 5e-6, 2e-5);
    const std::string csv = incline_truth::slideCsv(T, sledMass(), 6, 250, sigma, 0.2, 0.4, 0.05, 35);
    const rasp::Json d = diagnose(kSled, csv, "noise_m: " + std::to_string(sigma), "kinetic");
    INFO(d["verdict_reason"].get<std::string>() << " mu_k " << T.muK << " sigma " << sigma);
    CHECK(d["verdict"].get<std::string>() == "kinetic_friction");
    const rasp::Json& c = candidate(d, "kinetic_friction");
    // Within 3σ + 5e-4 (the 1 µm slip weakening of the DEM against the truth's abrupt drop: 1 % of the slide).
    CHECK(std::abs(c["parameters"]["kinetic_friction"].get<double>() - T.muK) <
          3 * c["uncertainty_1sigma"]["kinetic_friction"].get<double>() + 5e-4);
    requireGain(d);
}

TEST_CASE("diagnose incline: clean angles give none (several seeds)") {
    // Skipped under RASP_TEST_QUICK (the ASan build): ≈ 100 simulator runs per diagnosis.
    if (rasp::test::quickMode()) return;
    const int seeds = 3;
    for (int s = 0; s < seeds; ++s) {
        incline_truth::Truth T;
        const rasp::Json d = diagnose(kSled, incline_truth::angleCsv(T, std::vector<double>(10, sledMass()), false, 0.1, 40 + s),
                                      "noise_deg: 0.1", "clean");
        INFO("seed " << s << ": " << d["verdict_reason"].get<std::string>());
        CHECK(d["verdict"].get<std::string>() == "none");
    }
}

TEST_CASE("diagnose incline: a clean slide gives none") {
    if (rasp::test::quickMode()) return;
    incline_truth::Truth T;
    const rasp::Json d = diagnose(kSled, incline_truth::slideCsv(T, sledMass(), 6, 250, 1e-5, 0.2, 0.4, 0.05, 45),
                                  "noise_m: 1.0e-5", "cleanslide");
    INFO(d["verdict_reason"].get<std::string>());
    CHECK(d["verdict"].get<std::string>() == "none");
}

TEST_CASE("diagnose incline: friction growing with the load (outside the vocabulary) gives unexplained") {
    if (rasp::test::quickMode()) return;
    // μ ∝ m^0.15: cohesion can only make light sleds stick more, a friction offset is the same for
    // every mass.
    const double m0 = sledMass();
    incline_truth::Truth T;
    T.loadExponent = 0.15;
    T.massRef = m0;
    std::vector<double> m;
    for (double f : {0.5, 2.0})
        for (int k = 0; k < 5; ++k) m.push_back(f * m0);
    const rasp::Json d = diagnose(kSled, incline_truth::angleCsv(T, m, true, 0.1, 50), "noise_deg: 0.1", "oov");
    INFO(d["verdict_reason"].get<std::string>());
    CHECK(d["verdict"].get<std::string>() == "unexplained");
}

TEST_CASE("diagnose incline: velocity-strengthening friction (outside the vocabulary) gives unexplained") {
    if (rasp::test::quickMode()) return;
    // μ_k(v) = μ_s + c v slows the slide; kinetic friction (μ_k ≤ μ_s) can only speed it up.
    incline_truth::Truth V;
    V.velocityStrengthening = 2.0;
    const rasp::Json e = diagnose(kSled, incline_truth::slideCsv(V, sledMass(), 6, 250, 1e-5, 0.2, 0.4, 0.05, 51),
                                  "noise_m: 1.0e-5", "oovslide");
    INFO(e["verdict_reason"].get<std::string>());
    CHECK(e["verdict"].get<std::string>() == "unexplained");
}

TEST_CASE("measurement: incline sled_mass_kg column and noise_deg are read and checked") {
    rasp::Measurement m;
    m.kind = rasp::Measurement::Kind::Incline;
    rasp::parseMeasurementCsv("trial,angle_deg,sled_mass_kg\n1,8.75,9.4e-6\n2,8.80,1.9e-5\n", "a.csv", m);
    REQUIRE(m.angleMass.size() == 2);
    CHECK(m.angleMass[1] == doctest::Approx(1.9e-5));
    auto err = [](const std::string& csv) {
        rasp::Measurement b;
        b.kind = rasp::Measurement::Kind::Incline;
        try {
            rasp::parseMeasurementCsv(csv, "b.csv", b);
        } catch (const rasp::InputError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    CHECK(err("trial,angle_deg,sled_mass_kg\n1,8.75,9.4\n1,8.7,9400\n").find("b.csv:3 (row 2), column sled_mass_kg") !=
          std::string::npos);
    CHECK(err("trial,angle_deg,sled_mass_kg\n1,8.75,9400\n").find("grams?") != std::string::npos);
    CHECK(err("trial,angle_deg,sled_mass_kg\n1,8.75\n").find("expected 3 fields") != std::string::npos);
    rasp::test::TempDir dir("incline_noise_deg");
    std::ofstream(dir / "a.csv") << "trial,angle_deg\n1,8.7\n2,8.8\n";
    std::ofstream(dir / "m.yaml") << "kind: incline\nscene: " << kSled << "\ndata: a.csv\nnoise_deg: 20\n";
    std::string e;
    try {
        rasp::loadMeasurement(dir / "m.yaml");
    } catch (const rasp::InputError& x) {
        e = x.what();
    }
    CHECK(e.find("noise_deg") != std::string::npos);
    std::ofstream(dir / "d.yaml") << "kind: drop_test\nscene: " << kSled << "\ndata: a.csv\nnoise_deg: 0.1\n";
    e.clear();
    try {
        rasp::loadMeasurement(dir / "d.yaml");
    } catch (const rasp::InputError& x) {
        e = x.what();
    }
    CHECK(e.find("applies to kind incline only") != std::string::npos);
}

TEST_CASE("diagnose incline: angles in radians are an error naming the line and the tilt start") {
    // The sled's scene tilts from 8°: 0.153 (8.77° in radians) is below it, which no onset can be.
    rasp::test::TempDir dir("incline_radians");
    std::ofstream(dir / "a.csv") << "trial,angle_deg\n1,0.1531\n2,0.1535\n";
    std::ofstream(dir / "m.yaml") << "kind: incline\nscene: " << kSled << "\ndata: a.csv\nnoise_deg: 0.1\n";
    rasp::DiagnoseOptions o;
    o.measurementPath = dir / "m.yaml";
    o.quiet = true;
    std::string e;
    try {
        rasp::runDiagnosis(o);
    } catch (const rasp::InputError& x) {
        e = x.what();
    }
    INFO(e);
    CHECK(e.find("a.csv:2 (trial 1), column angle_deg") != std::string::npos);
    CHECK(e.find("tilt start 8 deg") != std::string::npos);
    CHECK(e.find("radians?") != std::string::npos);
}
