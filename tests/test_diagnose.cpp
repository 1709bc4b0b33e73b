// sandbox diagnose: the physics extensions it fits (drag, velocity-dependent restitution), the
// in-process drop simulator against an independent RK4 truth (tools/drop_truth.h), the model-selection
// rule, and end-to-end hidden-effect tests: an effect is hidden in synthetic data at a seeded random
// magnitude and the verdict must name it, recover its parameter and show a positive held-out gain.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <random>

#include "contact_models/restitution_calibration.h"
#include "contact_models/restitution_law.h"
#include "sandbox/core/atomic_file.h"
#include "sandbox/core/errors.h"
#include "sandbox/diagnose/diagnose_command.h"
#include "sandbox/diagnose/diagnosis_kind.h"
#include "sandbox/diagnose/drop_simulator.h"
#include "sandbox/diagnose/measurement.h"
#include "sandbox/engine/fluid_drag.h"
#include "sandbox/core/json.h"
#include "sandbox/stats/model_selection.h"
#include "sandbox/scene/scene.h"
#include "tests/diagnosis_checks.h"
#include "tests/liggghts_truth.h"
#include "tests/run_helpers.h"
#include "tests/temp_dir.h"
#include "tools/drop_truth.h"

namespace {
const std::string kScene = std::string(RASP_SOURCE_DIR) + "/scenes/measurements/drop_test_real_modulus.yaml";
}

TEST_CASE("Schiller-Naumann drag: Stokes limit and tabulated sphere drag") {
    // Stokes (1851): F = 6π μ r v for Re → 0; the correlation's 0.15 Re^0.687 term vanishes there.
    rasp::FluidDef air{1.204, 1.81e-5, 1.0};
    const double r = 5e-4, v = 1e-4;  // Re = 6.7e-3
    const double fStokes = 6 * M_PI * air.viscosity * r * v;
    CHECK(rasp::sphereDragForce(air, r, rasp::Vec3(0, 0, -v)).z() == doctest::Approx(fStokes).epsilon(0.02));
    // Clift, Grace & Weber (1978) Table 5.2 / standard drag curve: C_d(Re = 100) ≈ 1.09; the correlation
    // is within 5 % of the standard curve for Re < 800.
    CHECK(rasp::schillerNaumannCd(100) == doctest::Approx(1.09).epsilon(0.05));
    CHECK(rasp::schillerNaumannCd(5000) == 0.44);
    // opposite to the motion, quadratic at high Re
    const rasp::Vec3 f = rasp::sphereDragForce(air, 0.01, rasp::Vec3(20, 0, 0));
    CHECK(f.x() == doctest::Approx(-0.5 * 1.204 * 0.44 * M_PI * 1e-4 * 400).epsilon(1e-9));
}

TEST_CASE("Thornton restitution: continuous at the yield velocity, Johnson's v^-1/4 above") {
    // Thornton (1997) eq. 41: e = 1 at v = v_y; for v >> v_y e -> 1.185 (v_y/v)^(1/4) (Johnson 1985).
    CHECK(rasp::thorntonRestitution(0.3, 0.3) == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(rasp::thorntonRestitution(0.1, 0.3) == 1.0);
    CHECK(rasp::thorntonRestitution(1e4, 1e-2) == doctest::Approx(1.185 * std::pow(1e-6, 0.25)).epsilon(0.003));
    // decreasing with speed
    CHECK(rasp::thorntonRestitution(2.0, 0.01) < rasp::thorntonRestitution(1.0, 0.01));
}

TEST_CASE("discrete damping table inverts the dimensionless contact within 1e-4 at every step size") {
    // The table (restitution_calibration.cpp) against direct runs of the contact it tabulates: the exact
    // (RK4) contact at h = 0 and the velocity-Verlet contact at 64, 20, 16, 10 and 8 steps per contact,
    // between the table's columns (h = 0.0502 ... 0.3961 are not multiples of its 5e-4 spacing).
    for (double e : {0.1, 0.3, 0.5, 0.65, 0.8, 0.95}) {
        INFO("e " << e);
        const double z0 = -std::sqrt(5.0) * rasp::discreteDampingBeta(e, 0.0);
        CHECK(rasp::clampedHertzRestitution(z0) == doctest::Approx(e).epsilon(1e-4));
        // At large h and ζ the explicit step overshoots the dashpot and e rises again: the table uses only
        // the decreasing part of each column, which reaches e = 0.1 even at 8 steps per contact.
        for (double h : {0.0502, 0.16023, 0.2002, 0.32041, 0.3961}) {
            const double z = -std::sqrt(5.0) * rasp::discreteDampingBeta(e, h);
            // Rows are spaced for e ≥ 0.2 (1e-4); at e = 0.1 linear interpolation between them errs by 2e-3.
            CHECK(rasp::discreteClampedRestitution(z, h) == doctest::Approx(e).epsilon(e < 0.2 ? 3e-3 : 1e-4));
        }
    }
}

TEST_CASE("drop simulator matches an independent RK4 truth in flight with drag, and realises e(v)") {
    rasp::DropSimulator sim(rasp::loadScene(kScene));
    rasp::truth::DropTruth p;
    p.fluidDensity = 1.204;
    p.impacts = 1;  // the fall only
    const auto tr = rasp::truth::trajectory(p, 0, 0.0705, 2000);
    std::vector<double> t;
    for (const auto& s : tr) t.push_back(s.t);
    rasp::DropModel m;
    m.fluid = rasp::FluidDef{1.204, 1.81e-5, 1.0};
    sim.setModel(m);
    const auto out = sim.run(0, 0.0705, t, 0);
    double worst = 0, dragEffect = 0;
    for (size_t k = 0; k < t.size(); ++k) worst = std::max(worst, std::abs(out.z[k] - tr[k].z));
    dragEffect = std::abs(tr.back().z - (0.0705 - 0.5 * 9.81 * t.back() * t.back()));
    // Tolerance 1.5 µm (< 10 % of a tracker's 20 µm): Verlet at ≤ 0.2 ms flight steps with drag, which is
    // first order in the step for a velocity-dependent force, vs RK4 at 1 µs (measured 1.0 µm; the drag
    // itself moves the particle by > 100 µm over this fall, so the check is not vacuous).
    CHECK(worst < 1.5e-6);
    CHECK(dragEffect > 1e-4);
    // Thornton law in the contact: the realised first-bounce restitution is e_0 · e_Th(v) (1e-3).
    rasp::DropModel th;
    th.restitution = 0.9;
    th.yieldVelocity = 0.02;
    sim.setModel(th);
    std::vector<double> t2;
    for (int k = 0; k < 400; ++k) t2.push_back(k * 5e-4);
    const auto b = sim.run(0, 0.0505, t2, 0);
    REQUIRE(b.impactSpeeds.size() >= 2);
    const double eOut = b.impactSpeeds[1] / b.impactSpeeds[0];
    CHECK(eOut == doctest::Approx(0.9 * rasp::thorntonRestitution(b.impactSpeeds[0], 0.02)).epsilon(1e-3));
}

TEST_CASE("verdict rule: none, a winner, Occam, ambiguous, residual misfit, unexplained") {
    rasp::CandidateScore base{"baseline", 0, 2000, 1000, 1200, 1000};
    // consistent baseline: none, whatever the candidates say
    CHECK(rasp::decideVerdict(base, {{"a", 1, 990, 1000, 1000, 999}}, 1010, 1000).cause == "none");
    // a clear winner that is consistent on held-out data
    const std::vector<rasp::CandidateScore> one = {{"a", 1, 990, 1000, 1000, 999}, {"b", 1, 1900, 1000, 1150, 999}};
    CHECK(rasp::decideVerdict(base, one, 3200, 2000).cause == "a");
    // nested: a 2-parameter candidate within the margin of the 1-parameter one loses to it
    const std::vector<rasp::CandidateScore> nested = {{"a", 1, 990, 1000, 1000, 999}, {"c", 2, 985, 1000, 1000, 998}};
    CHECK(rasp::decideVerdict(base, nested, 3200, 2000).cause == "a");
    // two 1-parameter candidates the data cannot tell apart, both explaining the held-out data: ambiguous,
    // reported together (lowest BIC first)
    const std::vector<rasp::CandidateScore> amb = {{"a", 1, 995, 1000, 1000, 999}, {"b", 1, 990, 1000, 1000, 999}};
    const rasp::Verdict va = rasp::decideVerdict(base, amb, 3200, 2000);
    CHECK(va.cause == "ambiguous");
    CHECK(va.tied == std::vector<int>{1, 0});
    CHECK(va.winner == -1);
    // tied on training data, but only one explains the held-out data: the held-out test separates them
    const std::vector<rasp::CandidateScore> ambBad = {{"a", 1, 990, 1000, 1000, 999}, {"b", 1, 995, 1000, 1190, 999}};
    CHECK(rasp::decideVerdict(base, ambBad, 3200, 2000).cause == "a");
    // best candidate inconsistent on held-out data and removing little of the excess (1200 − 1000 = 200
    // → 1190 − 999 = 191: 4.5 %)
    const std::vector<rasp::CandidateScore> bad = {{"a", 1, 990, 1000, 1190, 999}};
    CHECK(rasp::decideVerdict(base, bad, 3200, 2000).cause == "unexplained");
    // no BIC gain above the margin: unexplained whatever the held-out data say
    const std::vector<rasp::CandidateScore> weak = {{"a", 1, 1985, 1000, 1000, 999}};
    CHECK(rasp::decideVerdict(base, weak, 3200, 2000).cause == "unexplained");
    // many samples, a nearly-right model: held-out chi2/dof 2.0 fails the exact test, but the baseline's
    // held-out excess (2e6 − 45000) is 97.7 % removed ((90000 − 45000)/(1.955e6)): named, with a residual misfit
    const rasp::CandidateScore big{"baseline", 0, 2e6, 90000, 2e6, 45000};
    const std::vector<rasp::CandidateScore> near = {{"a", 1, 90000, 90000, 90000, 44999}};
    const rasp::Verdict vn = rasp::decideVerdict(big, near, 4e6, 90000);
    CHECK(vn.cause == "a");
    CHECK(vn.residualMisfit);
    CHECK(rasp::shareOfExcessRemoved(big, near[0]) == doctest::Approx(1 - 45001.0 / 1955000.0).epsilon(1e-12));
    // the same but removing only 80 % of the excess: not named
    const std::vector<rasp::CandidateScore> part = {{"a", 1, 436000, 90000, 436000, 44999}};
    CHECK(rasp::decideVerdict(big, part, 4e6, 90000).cause == "unexplained");
    // chi2 quantile vs the tabulated χ²_0.999(100) = 149.45 (Abramowitz & Stegun 26.8)
    CHECK(rasp::chi2Quantile(100, 0.999) == doctest::Approx(149.45).epsilon(0.005));
}

TEST_CASE("chi2 quantile is exact for any p in (0, 1)") {
    // Reference values from SciPy 1.10.1, scipy.stats.chi2.ppf(p, dof) (Debian python3-scipy), an
    // independent implementation (Cephes' inverse incomplete gamma); both are accurate to double precision,
    // so the tolerance is 1e-10 relative.
    const struct { double p, dof, x; } ref[] = {
        {0.999, 10, 29.58829844507442},   {0.999, 100, 149.44925277903886}, {0.95, 1, 3.841458820694124},
        {0.99, 3, 11.344866730144373},    {0.001, 5, 0.2102126026292192},   {0.5, 7, 6.345811195521515},
        {0.999, 5322, 5646.526412475038}, {1e-6, 4, 0.0028297613229586872},
    };
    for (const auto& r : ref) {
        INFO("p = " << r.p << ", dof = " << r.dof);
        CHECK(rasp::chi2Quantile(r.dof, r.p) == doctest::Approx(r.x).epsilon(1e-10));
    }
    // Published tables (Abramowitz & Stegun 1964, Table 26.8): χ²_0.999(10) = 29.588, χ²_0.95(1) = 3.841, to
    // the table's last digit (tolerance 6e-4 absolute).
    CHECK(std::abs(rasp::chi2Quantile(10, 0.999) - 29.588) < 6e-4);
    CHECK(std::abs(rasp::chi2Quantile(1, 0.95) - 3.841) < 6e-4);
    // Two degrees of freedom in closed form: F(x) = 1 − e^{−x/2}, so x_p = −2 ln(1 − p) (1e-12 relative).
    for (double p : {0.01, 0.5, 0.9, 0.999999})
        CHECK(rasp::chi2Quantile(2, p) == doctest::Approx(-2 * std::log1p(-p)).epsilon(1e-12));
    for (double p : {0.0, 1.0, 1.5, std::nan("")}) CHECK_THROWS_AS(rasp::chi2Quantile(10, p), rasp::InputError);
}

TEST_CASE("curvature sigmas: the full inverse Hessian for three correlated parameters") {
    // χ² = 7 + ½ δᵀ H δ, δ = u − u*, with correlated parameters. By hand: det H = 4·11 − 2·4 + 1·(−1) = 35,
    // and the cofactors on the diagonal are 5·3 − 2·2 = 11, 4·3 − 1·1 = 11, 4·5 − 2·2 = 16, so
    // (H⁻¹)_ii = 11/35, 11/35, 16/35 and σ_i = sqrt(2 (H⁻¹)_ii) (Δχ² = 1). The diagonal alone would give
    // sqrt(2/H_ii) = 0.707, 0.632, 0.816 instead of 0.793, 0.793, 0.956.
    const double H[3][3] = {{4, 2, 1}, {2, 5, 2}, {1, 2, 3}};
    const std::vector<double> uStar = {0.3, -1.2, 2.5};
    auto chi2 = [&](const std::vector<double>& u) {
        double q = 0;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) q += (u[i] - uStar[i]) * H[i][j] * (u[j] - uStar[j]);
        return 7 + 0.5 * q;
    };
    rasp::Minimum m;
    m.u = uStar;
    m.f = chi2(uStar);
    const std::vector<double> expected = {std::sqrt(22.0 / 35), std::sqrt(22.0 / 35), std::sqrt(32.0 / 35)};
    // Central differences of a quadratic are exact up to round-off (≈ 1e-14 here): tolerance 1e-9 relative.
    const rasp::CurvatureSigmas s = rasp::curvatureSigmas(chi2, m, {0.1, 0.05, 0.2}, 0.8);
    REQUIRE(s.positiveDefinite);
    CHECK(s.problem.empty());
    for (int i = 0; i < 3; ++i) CHECK(s.sigma[size_t(i)] == doctest::Approx(expected[size_t(i)]).epsilon(1e-9));
    // Birge ratio: χ²/dof = 4 doubles every σ.
    const rasp::CurvatureSigmas s4 = rasp::curvatureSigmas(chi2, m, {0.1, 0.05, 0.2}, 4.0);
    for (int i = 0; i < 3; ++i) CHECK(s4.sigma[size_t(i)] == doctest::Approx(2 * expected[size_t(i)]).epsilon(1e-9));
    // One parameter: σ = sqrt(2 / H) exactly as before (H = 8: σ = 0.5).
    rasp::Minimum m1;
    m1.u = {1.0};
    m1.f = 3.0;
    const auto one = rasp::curvatureSigmas([](const std::vector<double>& u) { return 3.0 + 4.0 * (u[0] - 1) * (u[0] - 1); },
                                           m1, {0.01}, 1.0);
    CHECK(one.sigma[0] == doctest::Approx(0.5).epsilon(1e-9));
    // A saddle (eigenvalues 3, −1, 1) has no σ, and says so.
    const rasp::CurvatureSigmas bad = rasp::sigmasFromHessian({{1, 2, 0}, {2, 1, 0}, {0, 0, 1}}, 1.0);
    CHECK_FALSE(bad.positiveDefinite);
    for (double x : bad.sigma) CHECK(std::isnan(x));
    CHECK(bad.problem.find("not positive definite") != std::string::npos);
}

TEST_CASE("diagnosis registry lists the four kinds with their data formats") {
    // One registry (diagnosis_kinds.cpp) serves the measurement loader and the driver.
    CHECK(rasp::diagnosisKindNames() == std::vector<std::string>{"drop_test", "incline", "flow_tracks", "oblique_impact"});
    for (const char* name : {rasp::Measurement::Kind::DropTest, rasp::Measurement::Kind::Incline,
                             rasp::Measurement::Kind::FlowTracks, rasp::Measurement::Kind::ObliqueImpact}) {
        INFO(name);
        const rasp::DiagnosisKind* k = rasp::findDiagnosisKind(name);
        REQUIRE(k != nullptr);
        CHECK(k->name == name);
        CHECK(!k->seriesNoun.empty());
        CHECK(!k->data.layouts.empty());
        CHECK(k->open);
        CHECK(!k->plots.empty());
    }
    CHECK(rasp::findDiagnosisKind("drop_test")->data.layouts[0] == std::vector<std::string>{"drop", "t", "x", "z"});
    CHECK(rasp::findDiagnosisKind("incline")->data.angleNoise);
    CHECK_FALSE(rasp::findDiagnosisKind("flow_tracks")->data.angleNoise);
    CHECK(rasp::findDiagnosisKind("oblique_impact")->data.optionalColumns.size() == 5);
    CHECK(rasp::findDiagnosisKind("drop_tset") == nullptr);
}

namespace {

/// Writes a measurement (YAML + CSV from the truth) and runs the diagnosis on it.
rasp::Json diagnoseTruth(const rasp::truth::DropTruth& p, uint64_t seed, const std::string& tag) {
    rasp::test::TempDir dir("diagnose_" + tag);
    rasp::truth::Camera cam;  // 2000 fps, σ = 20 µm
    // four drops: two fitted, two held out (small, to keep each end-to-end diagnosis within ~1 minute)
    const std::vector<double> heights = {0.0405, 0.0605, 0.0805, 0.1005};
    std::ofstream(dir / "drops.csv") << rasp::truth::dropCsv(p, heights, cam, seed);
    std::ofstream(dir / "m.yaml") << "kind: drop_test\nscene: " << kScene << "\ndata: drops.csv\nnoise_m: 2.0e-5\n";
    rasp::DiagnoseOptions o;
    o.measurementPath = dir / "m.yaml";
    o.quiet = true;
    o.resamples = 500;
    return rasp::runDiagnosis(o);
}

using rasp::test::candidate;
using rasp::test::requireGain;

/// Hidden-effect trials per test: each draws a new magnitude and noise (1 in the sanitizer build).
int trials() { return rasp::test::quickMode() ? 1 : 3; }

/// Seeded random magnitude in [lo, hi].
double draw(std::mt19937_64& g, double lo, double hi) { return lo + (hi - lo) * (double(g() >> 11) / 9007199254740992.0); }

}  // namespace

TEST_CASE("diagnose drop_test: clean data give none (several seeds)") {
    const int seeds = rasp::test::quickMode() ? 1 : 5;
    for (int s = 0; s < seeds; ++s) {
        rasp::truth::DropTruth p;  // e = 0.65 as in the scene, vacuum
        const rasp::Json d = diagnoseTruth(p, 100 + s, "clean");
        INFO("seed " << s << ": " << d["verdict_reason"].get<std::string>());
        CHECK(d["verdict"].get<std::string>() == "none");
    }
}

// Under RASP_TEST_QUICK (the sanitizer build, ≈ 40× slower) one clean diagnosis covers the code path
// (every candidate is fitted there); the hidden-effect cases run in the Release pass.
TEST_CASE("diagnose drop_test: hidden restitution offset is found and recalibrated" *
          doctest::skip(rasp::test::quickMode())) {
    std::mt19937_64 g(7);
    for (int trial = 0; trial < trials(); ++trial) {
        rasp::truth::DropTruth p;
        p.restitution = draw(g, 0.5, 0.6);  // the scene says 0.65
        const rasp::Json d = diagnoseTruth(p, 11 + 100 * trial, "offset");
        INFO("trial " << trial << ": " << d["verdict_reason"].get<std::string>());
        CHECK(d["verdict"].get<std::string>() == "restitution_offset");
        // recovered within 0.003 (the DEM realises its input e to ≈ 2e-4 at the diagnosis' contact step)
        CHECK(candidate(d, "restitution_offset")["parameters"]["restitution"].get<double>() ==
              doctest::Approx(p.restitution).epsilon(0.005));
        requireGain(d);
    }
}

TEST_CASE("diagnose drop_test: hidden air drag is found and its scale recovered" *
          doctest::skip(rasp::test::quickMode())) {
    std::mt19937_64 g(8);
    for (int trial = 0; trial < trials(); ++trial) {
        rasp::truth::DropTruth p;
        p.fluidDensity = draw(g, 0.9, 1.3);  // air between 1500 m altitude and a cold day
        const rasp::Json d = diagnoseTruth(p, 12 + 100 * trial, "drag");
        INFO("trial " << trial << ": " << d["verdict_reason"].get<std::string>());
        CHECK(d["verdict"].get<std::string>() == "air_drag");
        // the fitted C_d scale times the assumed air density recovers the truth's ρ_f within 10 %
        CHECK(candidate(d, "air_drag")["parameters"]["drag_coefficient_scale"].get<double>() * 1.204 ==
              doctest::Approx(p.fluidDensity).epsilon(0.10));
        requireGain(d);
    }
}

TEST_CASE("diagnose drop_test: hidden velocity-dependent restitution is found" * doctest::skip(rasp::test::quickMode())) {
    std::mt19937_64 g(9);
    for (int trial = 0; trial < trials(); ++trial) {
        rasp::truth::DropTruth p;
        p.restitution = draw(g, 0.9, 0.98);
        p.yieldVelocity = std::exp(draw(g, std::log(0.005), std::log(0.03)));
        const rasp::Json d = diagnoseTruth(p, 13 + 100 * trial, "vdr");
        INFO("trial " << trial << ": " << d["verdict_reason"].get<std::string>());
        CHECK(d["verdict"].get<std::string>() == "velocity_dependent_restitution");
        const rasp::Json& c = candidate(d, "velocity_dependent_restitution");
        CHECK(c["parameters"]["yield_velocity"].get<double>() == doctest::Approx(p.yieldVelocity).epsilon(0.25));
        // The best-determined combination, e at the reference impact speed, within 0.01 of the truth's
        // e_0 e_Th(v_ref) (Thornton 1997 eq. 41, evaluated here independently of the fit's coordinates).
        const double vRef = c["parameters"]["reference_speed"].get<double>();
        CHECK(c["parameters"]["restitution_at_reference_speed"].get<double>() ==
              doctest::Approx(p.restitution * rasp::thorntonRestitution(vRef, p.yieldVelocity)).epsilon(0.01));
        requireGain(d);
    }
}

TEST_CASE("diagnose drop_test: an effect outside the vocabulary gives unexplained" *
          doctest::skip(rasp::test::quickMode())) {
    // A constant sideways acceleration (e.g. a tilted camera or an air current): no candidate moves x.
    std::mt19937_64 g(10);
    for (int trial = 0; trial < trials(); ++trial) {
        rasp::truth::DropTruth p;
        p.extraAx = draw(g, 0.05, 0.2);
        const rasp::Json d = diagnoseTruth(p, 14 + 100 * trial, "sideways");
        INFO("trial " << trial << ": " << d["verdict_reason"].get<std::string>());
        CHECK(d["verdict"].get<std::string>() == "unexplained");
    }
}

TEST_CASE("diagnose drop_test: a right cause with a small remaining effect is named with its residual misfit" *
          doctest::skip(rasp::test::quickMode())) {
    // Failure class 1 of issue 20: a restitution offset (e = 0.55 against the scene's 0.65) plus a small
    // sideways acceleration no candidate has. The data are the independent RK4 truth (tools/drop_truth.h,
    // not the DEM). restitution_offset removes nearly all of the baseline's held-out excess misfit but an
    // exact χ² test fails on the x drift; the verdict names it with residual_misfit, not `unexplained`.
    rasp::truth::DropTruth p;
    p.restitution = 0.55;
    p.extraAx = 0.004;  // ½ a t² = 0.25 mm (12 σ) after 0.35 s: far above the noise, far below the bounce misfit
    const rasp::Json d = diagnoseTruth(p, 15, "residual");
    INFO(d["verdict_reason"].get<std::string>());
    CHECK(d["verdict"].get<std::string>() == "restitution_offset");
    const rasp::Json& rm = d["residual_misfit"];
    CHECK_FALSE(rm["within_noise"].get<bool>());
    CHECK(rm["heldout_chi2_per_dof"].get<double>() > 1.1);
    CHECK(rm["share_of_excess_removed"].get<double>() >= rasp::kExcessRemovedThreshold);
    // e recovered within 0.005, as for the clean offset above (the x drift does not bias z)
    CHECK(candidate(d, "restitution_offset")["parameters"]["restitution"].get<double>() == doctest::Approx(0.55).epsilon(0.01));
    requireGain(d);
}

TEST_CASE("diagnose drop_test: a restitution offset hidden in LIGGGHTS drops is found, at the e LIGGGHTS realised") {
    if (!rasp::test::liggghts::available()) {
        MESSAGE("skipped: liggghts is not on PATH (Debian package liggghts)");
        return;
    }
    // Independent truth: LIGGGHTS 3.8 (tests/liggghts_truth.h) drops the study's sphere (scenes/drop_test.yaml:
    // 1 mm zirconia, E = 50 MPa, on Al 6061) from 40–100 mm with input e = 0.55 where the scene says 0.65,
    // sampled every 0.5 ms (2000 fps) with 20 µm Gaussian noise. LIGGGHTS's dashpot realises an e that is
    // not its input and depends slightly on the speed; two extra spheres measure it without gravity at 1.2
    // and 0.5 m/s (the drops' first and later impacts). Tolerance: the fitted e within 0.004 of that
    // bracket (the speed dependence within a drop, and the DEM's 2e-4). That speed dependence is outside
    // our vocabulary's constant e, and 2800 held-out samples resolve it: the verdict names the offset with
    // a residual misfit (issue 20's first failure class, here on data our formulas did not make).
    rasp::test::TempDir dir("drop_liggghts");
    rasp::test::liggghts::Pair p{5.0e7, 0.3, 6.89e10, 0.33, 0.55, 0.154, 5e-4, 6000};
    std::string deck = rasp::test::liggghts::header(p, 1e-6);
    // a small domain keeps LIGGGHTS's bin grid small (a 0.5 m box made the run 400× slower)
    const std::string box = "region domain block -0.004 0.004 -0.004 0.02 -0.002 0.4 units box";
    deck.replace(deck.find("region domain"), deck.find('\n', deck.find("region domain")) - deck.find("region domain"), box);
    const std::vector<double> heights = {0.0405, 0.0605, 0.0805, 0.1005};
    for (size_t i = 0; i < heights.size(); ++i)
        deck += rasp::test::liggghts::sphere(p, int(i) + 1, 0, 0.003 * double(i), heights[i], 0, 0);
    deck += rasp::test::liggghts::sphere(p, 5, 0, 0.013, 5.01e-4, 0, -1.2);
    deck += rasp::test::liggghts::sphere(p, 6, 0, 0.017, 5.01e-4, 0, -0.5);
    deck += "group drops id 1:4\nfix grav drops gravity 9.81 vector 0 0 -1\nfix integr all nve/sphere\n"
            "dump d all custom 500 " + dir / "dump.txt" + " id x z vz\ndump_modify d sort id\nrun 350000\n";
    rasp::test::liggghts::run(dir.dir.string(), deck);
    const auto frames = rasp::test::liggghts::readDump(dir / "dump.txt");
    REQUIRE(frames.size() > 600);
    const double eFast = frames.back().vz[4] / 1.2, eSlow = frames.back().vz[5] / 0.5;
    MESSAGE("LIGGGHTS realised e = " << eFast << " at 1.2 m/s, " << eSlow << " at 0.5 m/s (input 0.55)");
    rasp::truth::Gauss noise(77);
    std::ostringstream csv;
    csv.precision(10);
    csv << "drop,t,x,z\n";
    for (size_t i = 0; i < heights.size(); ++i)
        for (const auto& f : frames)
            csv << i + 1 << "," << double(f.step) * 1e-6 << "," << f.x[i] + 2e-5 * noise.next() << ","
                << f.z[i] + 2e-5 * noise.next() << "\n";
    std::ofstream(dir / "drops.csv") << csv.str();
    std::ofstream(dir / "m.yaml") << "kind: drop_test\nscene: " << RASP_SOURCE_DIR
                                  << "/scenes/drop_test.yaml\ndata: drops.csv\nnoise_m: 2.0e-5\n";
    rasp::DiagnoseOptions o;
    o.measurementPath = dir / "m.yaml";
    o.quiet = true;
    o.resamples = 500;
    const rasp::Json d = rasp::runDiagnosis(o);
    INFO(d["verdict_reason"].get<std::string>());
    CHECK(d["verdict"].get<std::string>() == "restitution_offset");
    const double e = candidate(d, "restitution_offset")["parameters"]["restitution"].get<double>();
    MESSAGE("diagnosed e = " << e << ", held-out chi2/dof " << d["residual_misfit"]["heldout_chi2_per_dof"].get<double>());
    CHECK(d["residual_misfit"]["share_of_excess_removed"].get<double>() >= rasp::kExcessRemovedThreshold);
    CHECK(e > std::min(eFast, eSlow) - 0.004);
    CHECK(e < std::max(eFast, eSlow) + 0.004);
    requireGain(d);
}

TEST_CASE("diagnose command writes diagnosis.json with the documented fields, diagnosis.md and the plots") {
    // The shipped clean example (scenes/measurements/drop_clean.yaml) through the command's file output.
    rasp::test::TempDir dir("diagnose_out");
    rasp::DiagnoseOptions o;
    o.measurementPath = std::string(RASP_SOURCE_DIR) + "/scenes/measurements/drop_clean.yaml";
    o.outDir = dir / "out";
    o.quiet = true;
    o.resamples = 200;
    o.plots = !rasp::test::quickMode();  // matplotlib under the sanitizer build only slows it down
    const rasp::Json ret = rasp::runDiagnosis(o);
    const rasp::Json d = rasp::readJsonFile(dir / "out/diagnosis.json");
    CHECK(d["kind"].get<std::string>() == "drop_test");
    CHECK(d["verdict"].get<std::string>() == ret["verdict"].get<std::string>());
    CHECK(d["baseline"]["rmse"].get<double>() > 0);
    CHECK(d["baseline"]["chi2_per_dof"].get<double>() > 0);
    REQUIRE(d["candidates"].size() == 3);
    for (const rasp::Json& c : d["candidates"]) {
        CHECK(!c["cause"].get<std::string>().empty());
        CHECK(c["parameters"].size() >= 1);
        CHECK(c["uncertainty_1sigma"].size() >= 1);
        CHECK(c["heldout_rmse"].get<double>() > 0);
        CHECK(std::isfinite(c["bic"].get<double>()));
    }
    for (const char* k : {"heldout_rmse_baseline", "heldout_rmse_extended", "reduction"})
        CHECK(std::isfinite(d["gain"][k].get<double>()));
    CHECK(d["gain"]["ci95"].size() == 2);
    const std::string md = rasp::readWholeFile(dir / "out/diagnosis.md");
    CHECK(md.find("**Verdict: `none`**") != std::string::npos);
    if (o.plots)
        for (const char* png : {"diagnosis_tracks.png", "diagnosis_residuals.png", "diagnosis_restitution.png"}) {
            INFO(png);
            const std::string bytes = rasp::readWholeFile(dir / (std::string("out/") + png));
            REQUIRE(bytes.size() > 8);
            CHECK(bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
        }
}
