// Statistics of the flow metrics (sandbox/stats/statistics.h) and the flow angles (sandbox/output/flow_angles.h).
// Expected values are worked out by hand in the comments (or quoted from a published source), never by
// calling the formula under test. Every test name contains statistic, angle, percentile or bootstrap so
// that  build/rasp_tests -tc='*statistic*,*angle*,*percentile*,*bootstrap*'  selects them all.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "sandbox/core/errors.h"
#include "sandbox/output/flow_angles.h"
#include "sandbox/stats/statistics.h"

using namespace rasp;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
const double kSqrt2 = std::sqrt(2.0);

/// Shortest signed distance between two angles [deg], in (−180, 180].
double angleDistanceDeg(double a, double b) {
    double d = std::fmod(a - b, 360.0);
    if (d > 180) d -= 360;
    if (d <= -180) d += 360;
    return d;
}

/// Normal samples from a portable stream: std::mt19937_64's output is fixed by the standard, and the
/// Box–Muller transform is written here (std::normal_distribution differs between standard libraries).
std::vector<double> normalSample(std::size_t n, double mean, double sigma, std::uint64_t seed) {
    std::mt19937_64 gen(seed);
    auto uniform01 = [&gen] { return (static_cast<double>(gen() >> 11) + 1.0) * 0x1.0p-53; };  // (0, 1]
    std::vector<double> out;
    out.reserve(n);
    while (out.size() < n) {
        const double r = std::sqrt(-2.0 * std::log(uniform01()));
        const double t = 2.0 * 3.14159265358979323846 * uniform01();
        out.push_back(mean + sigma * r * std::cos(t));
        if (out.size() < n) out.push_back(mean + sigma * r * std::sin(t));
    }
    return out;
}

bool bitIdentical(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

}  // namespace

// ===== percentiles and summaries ===========================================================================

TEST_CASE("percentile of 1 to 5 follows Hyndman-Fan definition 7") {
    // n = 5, h = (n − 1) p/100 = 4p/100 on x = {1,2,3,4,5} (x[j] = j + 1):
    //   p5:  h = 0.2  → 1 + 0.2·(2 − 1) = 1.2      p25: h = 1 → 2      p50: h = 2 → 3
    //   p75: h = 3    → 4                          p95: h = 3.8 → 4 + 0.8·(5 − 4) = 4.8
    // numpy.percentile([1,2,3,4,5], [5,25,50,75,95]) = [1.2, 2, 3, 4, 4.8] (numpy's default 'linear').
    const std::vector<double> x{5, 3, 1, 4, 2};  // unsorted on purpose
    CHECK(percentile(x, 5) == doctest::Approx(1.2).epsilon(1e-14));
    CHECK(percentile(x, 25) == 2.0);
    CHECK(percentile(x, 50) == 3.0);
    CHECK(percentile(x, 75) == 4.0);
    CHECK(percentile(x, 95) == doctest::Approx(4.8).epsilon(1e-14));
    CHECK(percentile(x, 0) == 1.0);
    CHECK(percentile(x, 100) == 5.0);
}

TEST_CASE("percentile of a 10-value set worked by hand") {
    // sorted x = {3, 7, 8, 12, 15, 20, 25, 35, 40, 50}, n = 10, h = 9p/100:
    //   p5:  h = 0.45 → x[0] + 0.45·(x[1] − x[0]) = 3 + 0.45·4   = 4.8
    //   p10: h = 0.9  → 3 + 0.9·4                                = 6.6
    //   p25: h = 2.25 → x[2] + 0.25·(x[3] − x[2]) = 8 + 0.25·4   = 9
    //   p50: h = 4.5  → 15 + 0.5·(20 − 15)                       = 17.5
    //   p75: h = 6.75 → 25 + 0.75·(35 − 25)                      = 32.5
    //   p95: h = 8.55 → 40 + 0.55·(50 − 40)                      = 45.5
    const std::vector<double> x{25, 3, 50, 12, 8, 40, 15, 7, 35, 20};
    CHECK(percentile(x, 5) == doctest::Approx(4.8).epsilon(1e-13));
    CHECK(percentile(x, 10) == doctest::Approx(6.6).epsilon(1e-13));
    CHECK(percentile(x, 25) == doctest::Approx(9.0).epsilon(1e-13));
    CHECK(percentile(x, 50) == doctest::Approx(17.5).epsilon(1e-13));
    CHECK(percentile(x, 75) == doctest::Approx(32.5).epsilon(1e-13));
    CHECK(percentile(x, 95) == doctest::Approx(45.5).epsilon(1e-13));

    const Summary s = summarize(x);
    CHECK(s.n == 10);
    CHECK(s.min == 3.0);
    CHECK(s.max == 50.0);
    CHECK(s.p5 == doctest::Approx(4.8).epsilon(1e-13));
    CHECK(s.p25 == doctest::Approx(9.0).epsilon(1e-13));
    CHECK(s.p50 == doctest::Approx(17.5).epsilon(1e-13));
    CHECK(s.p75 == doctest::Approx(32.5).epsilon(1e-13));
    CHECK(s.p95 == doctest::Approx(45.5).epsilon(1e-13));
    // mean = 215/10 = 21.5
    CHECK(s.mean == doctest::Approx(21.5).epsilon(1e-14));
}

TEST_CASE("percentile rejects p outside 0 to 100 and non-finite data and is NaN for empty input") {
    CHECK_THROWS_AS(percentile({1, 2}, -0.1), InputError);
    CHECK_THROWS_AS(percentile({1, 2}, 100.1), InputError);
    CHECK_THROWS_AS(percentile({1, 2}, kNaN), InputError);
    CHECK_THROWS_AS(percentile({1, kNaN}, 50), InputError);
    CHECK_THROWS_AS(percentile({1, kInf}, 50), InputError);
    CHECK(std::isnan(percentile({}, 50)));
    CHECK(percentile({7}, 0) == 7.0);
    CHECK(percentile({7}, 63) == 7.0);
    CHECK(percentileOfSorted({1, 2, 3, 4, 5}, 95) == doctest::Approx(4.8).epsilon(1e-14));
}

TEST_CASE("statistics summary mean and sample std of a textbook set") {
    // {2,4,4,4,5,5,7,9}: mean 40/8 = 5; squared deviations 9+1+1+1+0+0+4+16 = 32; population sd
    // sqrt(32/8) = 2 (the Wikipedia "Standard deviation" example); sample sd sqrt(32/7) = 2.1380899352993950.
    const Summary s = summarize({2, 4, 4, 4, 5, 5, 7, 9});
    CHECK(s.n == 8);
    CHECK(s.mean == doctest::Approx(5.0).epsilon(1e-15));
    CHECK(s.std == doctest::Approx(2.1380899352993950).epsilon(1e-14));
    CHECK(s.min == 2.0);
    CHECK(s.max == 9.0);
    // median: h = 7·0.5 = 3.5 → 4 + 0.5·(5 − 4) = 4.5
    CHECK(s.p50 == doctest::Approx(4.5).epsilon(1e-15));
    CHECK(sampleMean({2, 4, 4, 4, 5, 5, 7, 9}) == doctest::Approx(5.0).epsilon(1e-15));
    CHECK(sampleStd({2, 4, 4, 4, 5, 5, 7, 9}) == doctest::Approx(2.1380899352993950).epsilon(1e-14));
}

TEST_CASE("statistics summary keeps precision for data with a large offset") {
    // Wikipedia "Algorithms for calculating variance": {4, 7, 13, 16} has sample variance 30 (deviations
    // from the mean 10: −6, −3, 3, 6 → 90/3); shifted by 1e9 the naive Σx² − (Σx)²/n formula loses it.
    const double o = 1e9;
    const Summary s = summarize({o + 4, o + 7, o + 13, o + 16});
    CHECK(s.mean == doctest::Approx(o + 10).epsilon(1e-15));
    CHECK(s.std * s.std == doctest::Approx(30.0).epsilon(1e-9));
}

TEST_CASE("statistics summary of one value and of no value") {
    const Summary one = summarize({3.5});
    CHECK(one.n == 1);
    CHECK(one.mean == 3.5);
    CHECK(one.std == 0.0);  // documented: 0 for n < 2
    CHECK(one.p5 == 3.5);
    CHECK(one.p95 == 3.5);

    const Summary none = summarize({});
    CHECK(none.n == 0);
    for (double f : {none.mean, none.std, none.min, none.max, none.p5, none.p25, none.p50, none.p75, none.p95})
        CHECK(std::isnan(f));
    CHECK_THROWS_AS(summarize({1.0, kNaN}), InputError);
}

// ===== histograms and ranges ===============================================================================

TEST_CASE("statistics histogram counts hand-placed values including the edges") {
    // [0, 4] in 4 bins, edges {0, 1, 2, 3, 4}:
    //   −0.5 below | 0 and 0.999 → bin 0 | 1 → bin 1 (an interior edge opens its bin) | 2.5 → bin 2
    //   3 → bin 3 | 4 → bin 3 (the last bin is closed) | 4.0001 and 5 above
    const Histogram h = histogram({-0.5, 0.0, 0.999, 1.0, 2.5, 3.0, 4.0, 4.0001, 5.0}, 0.0, 4.0, 4);
    CHECK(h.edges == std::vector<double>{0, 1, 2, 3, 4});
    CHECK(h.counts == std::vector<std::size_t>{2, 1, 1, 2});
    CHECK(h.below == 1);
    CHECK(h.above == 2);
}

TEST_CASE("statistics histogram puts a value on an interior edge in the bin that starts there") {
    // [0, 1] in 10 bins: k/10 is not representable, so the bin of the value k/10 depends on rounding
    // unless it is decided against the stored edges. Value edges[k] must land in bin k; 1.0 in bin 9.
    const Histogram h0 = histogram({}, 0.0, 1.0, 10);
    REQUIRE(h0.edges.size() == 11);
    CHECK(h0.edges.front() == 0.0);
    CHECK(h0.edges.back() == 1.0);
    for (std::size_t k = 0; k < 10; ++k) {
        const Histogram h = histogram({h0.edges[k]}, 0.0, 1.0, 10);
        CHECK(h.counts[k] == 1);
        // and the largest double below the edge belongs to the previous bin
        if (k > 0) {
            const Histogram hb = histogram({std::nextafter(h0.edges[k], -1.0)}, 0.0, 1.0, 10);
            CHECK(hb.counts[k - 1] == 1);
        }
    }
    CHECK(histogram({1.0}, 0.0, 1.0, 10).counts[9] == 1);
    // decimal literals too: 0.3 and 0.7 open bins 3 and 7
    const Histogram hd = histogram({0.3, 0.7}, 0.0, 1.0, 10);
    CHECK(hd.counts[3] == 1);
    CHECK(hd.counts[7] == 1);
}

TEST_CASE("statistics histogram rejects bad arguments") {
    CHECK_THROWS_AS(histogram({1}, 0, 1, 0), InputError);
    CHECK_THROWS_AS(histogram({1}, 1, 1, 4), InputError);
    CHECK_THROWS_AS(histogram({1}, 2, 1, 4), InputError);
    CHECK_THROWS_AS(histogram({1}, 0, kInf, 4), InputError);
    CHECK_THROWS_AS(histogram({kNaN}, 0, 1, 4), InputError);
}

TEST_CASE("statistics automatic histogram spans min to max and survives constant data") {
    // {1, 2, 3, 5} in 4 bins → range [1, 5], edges {1, 2, 3, 4, 5}: 1 → bin 0, 2 → 1, 3 → 2, 5 → 3 (closed)
    const Histogram h = histogramAuto({3, 1, 5, 2}, 4);
    CHECK(h.edges == std::vector<double>{1, 2, 3, 4, 5});
    CHECK(h.counts == std::vector<std::size_t>{1, 1, 1, 1});
    CHECK(h.below + h.above == 0);

    // constant 2.0 → documented padding w = |c|/2 = 1 → [1, 3]; 3 bins of width 2/3, 2.0 in the middle one
    const Histogram c = histogramAuto({2.0, 2.0, 2.0}, 3);
    CHECK(c.edges.front() == 1.0);
    CHECK(c.edges.back() == 3.0);
    CHECK(c.counts == std::vector<std::size_t>{0, 3, 0});
    // constant 0 → [−0.5, 0.5], one bin holding everything
    const Histogram z = histogramAuto({0.0, 0.0}, 1);
    CHECK(z.edges == std::vector<double>{-0.5, 0.5});
    CHECK(z.counts == std::vector<std::size_t>{2});
    // empty → [0, 1], zero counts
    const Histogram e = histogramAuto({}, 2);
    CHECK(e.edges == std::vector<double>{0, 0.5, 1});
    CHECK(e.counts == std::vector<std::size_t>{0, 0});
}

TEST_CASE("statistics fraction in range counts a closed interval over all values") {
    const std::vector<double> x{1, 2, 3, 4, 5};
    CHECK(fractionInRange(x, 2, 4) == 0.6);   // 2, 3, 4 of 5 (closed at both ends)
    CHECK(fractionInRange(x, 2.5, 2.6) == 0.0);
    CHECK(fractionInRange(x, 0, 10) == 1.0);
    CHECK(fractionInRange(x, 5, 5) == 0.2);   // degenerate interval holding one value
    CHECK(fractionInRange(x, -kInf, 1.5) == 0.2);
    CHECK(fractionInRange({}, 0, 1) == 0.0);
    CHECK_THROWS_AS(fractionInRange(x, 3, 2), InputError);
    CHECK_THROWS_AS(fractionInRange(x, kNaN, 2), InputError);
}

// ===== flow angles =========================================================================================

TEST_CASE("flow angle elevation and azimuth of axis vectors in the standard frame") {
    const FlowFrame f = makeFlowFrame(Vec3(1, 0, 0), Vec3(0, 0, 1));  // forward x, up z → left = z × x = y
    CHECK(f.left().isApprox(Vec3(0, 1, 0)));
    // straight up
    CHECK(elevationDeg(Vec3(0, 0, 2), f) == 90.0);
    CHECK(azimuthDeg(Vec3(0, 0, 2), f) == 0.0);  // documented: no horizontal component → 0
    CHECK(elevationDeg(Vec3(0, 0, -1), f) == -90.0);
    // along forward
    CHECK(elevationDeg(Vec3(3, 0, 0), f) == 0.0);
    CHECK(azimuthDeg(Vec3(3, 0, 0), f) == 0.0);
    // along left, right, backward
    CHECK(azimuthDeg(Vec3(0, 1, 0), f) == doctest::Approx(90.0).epsilon(1e-14));
    CHECK(azimuthDeg(Vec3(0, -1, 0), f) == doctest::Approx(-90.0).epsilon(1e-14));
    CHECK(azimuthDeg(Vec3(-1, 0, 0), f) == doctest::Approx(180.0).epsilon(1e-14));
    CHECK(azimuthDeg(Vec3(-1, -0.0, 0), f) == doctest::Approx(180.0).epsilon(1e-14));  // never −180
    CHECK(azimuthDeg(Vec3(-1, -1e-300, 0), f) > 0.0);  // rounds to the −π of atan2 → reported as +180
    CHECK(elevationDeg(Vec3(0, 1, 0), f) == 0.0);
    // zero vector: documented convention
    CHECK(elevationDeg(Vec3::Zero(), f) == 0.0);
    CHECK(azimuthDeg(Vec3::Zero(), f) == 0.0);
}

TEST_CASE("flow angle of a 3-4-5 triangle is atan of 3 over 4") {
    // atan(3/4) = 36.869897645844021° (the acute angle of the 3-4-5 right triangle); 45° for 1-1.
    const double a345 = 36.869897645844021;
    const FlowFrame f = makeFlowFrame(Vec3(1, 0, 0), Vec3(0, 0, 1));
    CHECK(elevationDeg(Vec3(4, 0, 3), f) == doctest::Approx(a345).epsilon(1e-13));
    CHECK(azimuthDeg(Vec3(4, 0, 3), f) == 0.0);
    CHECK(azimuthDeg(Vec3(4, 3, 0), f) == doctest::Approx(a345).epsilon(1e-13));
    CHECK(azimuthDeg(Vec3(4, -3, 7), f) == doctest::Approx(-a345).epsilon(1e-13));
    // horizontal part of (0, 3, 4) has length 3 → elevation atan(4/3) = 90° − 36.87°
    CHECK(elevationDeg(Vec3(0, 3, 4), f) == doctest::Approx(90.0 - a345).epsilon(1e-13));
    CHECK(elevationDeg(Vec3(1, 1, kSqrt2), f) == doctest::Approx(45.0).epsilon(1e-13));
    CHECK(azimuthDeg(Vec3(-1, -1, 0), f) == doctest::Approx(-135.0).epsilon(1e-13));
}

TEST_CASE("flow angle in a non-axis-aligned frame built from non-unit inputs") {
    // forward = (1, 1, 0)/√2, up = (−1, 1, √2)/2 (f·u = (−1 + 1 + 0)/(2√2) = 0), given scaled by 5 and 0.1.
    // left = u × f by hand: ((u_y f_z − u_z f_y), (u_z f_x − u_x f_z), (u_x f_y − u_y f_x))
    //      = (0.5·0 − (√2/2)(1/√2), (√2/2)(1/√2) − 0, −0.5/√2 − 0.5/√2) = (−1/2, 1/2, −1/√2).
    const Vec3 fw = Vec3(1, 1, 0) / kSqrt2;
    const Vec3 up = Vec3(-1, 1, kSqrt2) / 2;
    const Vec3 lf(-0.5, 0.5, -1 / kSqrt2);
    const FlowFrame f = makeFlowFrame(5.0 * Vec3(1, 1, 0), 0.1 * Vec3(-1, 1, kSqrt2));
    CHECK((f.forward - fw).norm() < 1e-15);
    CHECK((f.up - up).norm() < 1e-15);
    CHECK((f.left() - lf).norm() < 1e-15);

    const double a345 = 36.869897645844021;
    CHECK(elevationDeg(4 * fw + 3 * up, f) == doctest::Approx(a345).epsilon(1e-12));
    CHECK(std::abs(azimuthDeg(4 * fw + 3 * up, f)) < 1e-12);
    CHECK(azimuthDeg(4 * fw + 3 * lf, f) == doctest::Approx(a345).epsilon(1e-12));
    CHECK(std::abs(elevationDeg(4 * fw + 3 * lf, f)) < 1e-12);
    CHECK(azimuthDeg(-fw + lf, f) == doctest::Approx(135.0).epsilon(1e-12));
    // vertical √2, horizontal |−f − l| = √2 → 45° up, azimuth atan2(−1, −1) = −135°
    CHECK(elevationDeg(-fw - lf + kSqrt2 * up, f) == doctest::Approx(45.0).epsilon(1e-12));
    CHECK(azimuthDeg(-fw - lf + kSqrt2 * up, f) == doctest::Approx(-135.0).epsilon(1e-12));
    CHECK(elevationDeg(-3 * up, f) == doctest::Approx(-90.0).epsilon(1e-14));
    CHECK(azimuthDeg(-2 * fw, f) == doctest::Approx(180.0).epsilon(1e-12));
}

TEST_CASE("flow angle frame validation rejects zero and non-orthogonal directions") {
    CHECK_THROWS_AS(makeFlowFrame(Vec3::Zero(), Vec3(0, 0, 1)), InputError);
    CHECK_THROWS_AS(makeFlowFrame(Vec3(1, 0, 0), Vec3::Zero()), InputError);
    CHECK_THROWS_AS(makeFlowFrame(Vec3(1, 0, 0), Vec3(kNaN, 0, 1)), InputError);
    CHECK_THROWS_AS(makeFlowFrame(Vec3(1, 0, 0), Vec3(0.1, 0, 1)), InputError);  // cos ≈ 0.0995
    CHECK_THROWS_AS(makeFlowFrame(Vec3(1, 0, 0), Vec3(1e-8, 0, 1)), InputError);  // cos = 1e-8 > 1e-9
    // within tolerance (cos = 1e-12): accepted, and forward is made exactly orthogonal to up
    const FlowFrame f = makeFlowFrame(Vec3(1, 0, 1e-12), Vec3(0, 0, 1));
    CHECK(std::abs(f.forward.dot(f.up)) < 1e-16);
    CHECK(f.forward.norm() == doctest::Approx(1.0).epsilon(1e-15));
}

// ===== circular statistics for the azimuth ================================================================

TEST_CASE("statistics azimuth wrap-around about 180 unwraps instead of splitting") {
    // {170, 175, 180, −175, −170} is {170, 175, 180, 185, 190} on the circle: circular mean 180, and
    // the unwrapped set has sample std sqrt((100 + 25 + 0 + 25 + 100)/4) = sqrt(62.5) = 7.9056941504209483.
    // Percentiles of {170,...,190} (h = 4p/100): p5 = 170 + 0.2·5 = 171, p25 = 175, p50 = 180, p75 = 185,
    // p95 = 185 + 0.8·5 = 189 — relative to the unwrap centre, which is ±180 up to rounding.
    const std::vector<double> az{170, 175, 180, -175, -170};
    const double cm = circularMeanDeg(az);
    CHECK(std::abs(angleDistanceDeg(cm, 180.0)) < 1e-12);
    CHECK(cm > 0.0);  // range (−180, 180]

    const AzimuthSummary s = summarizeAzimuth(az);
    CHECK(std::abs(angleDistanceDeg(s.circularMean, 180.0)) < 1e-12);
    CHECK(s.unwrapCentre == s.circularMean);
    const double c = s.unwrapCentre;
    CHECK(s.linear.n == 5);
    CHECK(s.linear.std == doctest::Approx(7.9056941504209483).epsilon(1e-12));
    CHECK(s.linear.mean == doctest::Approx(c).epsilon(1e-14));
    CHECK(s.linear.min == doctest::Approx(c - 10).epsilon(1e-14));
    CHECK(s.linear.p5 == doctest::Approx(c - 9).epsilon(1e-14));
    CHECK(s.linear.p25 == doctest::Approx(c - 5).epsilon(1e-14));
    CHECK(s.linear.p50 == doctest::Approx(c).epsilon(1e-14));
    CHECK(s.linear.p75 == doctest::Approx(c + 5).epsilon(1e-14));
    CHECK(s.linear.p95 == doctest::Approx(c + 9).epsilon(1e-14));
    CHECK(s.linear.max == doctest::Approx(c + 10).epsilon(1e-14));
    // R = |mean unit vector| = (1 + 2cos5° + 2cos10°)/5 = (1 + 1.9923894 + 1.9696155)/5 = 0.99240099
    CHECK(s.resultantLength == doctest::Approx((1 + 2 * 0.99619469809174553 + 2 * 0.98480775301220806) / 5)
                                   .epsilon(1e-14));
    // the naive linear summary of the raw numbers is what we avoid: mean 36, std ≈ 192
    CHECK(summarize(az).mean == doctest::Approx(36.0));
    CHECK(summarize(az).std > 150.0);
}

TEST_CASE("statistics azimuth set around 0 is unaffected by unwrapping") {
    // {−10, −5, 0, 5, 10}: circular mean 0, unwrapped = the same numbers; std sqrt(62.5), p5 = −9, p95 = 9.
    const std::vector<double> az{-10, -5, 0, 5, 10};
    const AzimuthSummary s = summarizeAzimuth(az);
    CHECK(std::abs(s.circularMean) < 1e-13);
    CHECK(unwrapAboutDeg(az, s.unwrapCentre) == az);
    CHECK(std::abs(s.linear.mean) < 1e-13);
    CHECK(s.linear.std == doctest::Approx(7.9056941504209483).epsilon(1e-14));
    CHECK(s.linear.p5 == doctest::Approx(-9.0).epsilon(1e-14));
    CHECK(s.linear.p50 == 0.0);
    CHECK(s.linear.p95 == doctest::Approx(9.0).epsilon(1e-14));
}

TEST_CASE("statistics unwrap about a centre maps each angle into centre plus or minus 180") {
    // centre 180 → interval (0, 360]: −175 → 185, −170 → 190, 0 → 360 (closed at the top), 10 → 10
    CHECK(unwrapAboutDeg({-175, -170, 0, 10, 540}, 180) == std::vector<double>{185, 190, 360, 10, 180});
    // centre 0 → (−180, 180]: −180 → 180, 190 → −170, 720 → 0
    CHECK(unwrapAboutDeg({-180, 190, 720, -190}, 0) == std::vector<double>{180, -170, 0, 170});
    // centre −90 → (−270, 90]: 100 → −260, 90 → 90
    CHECK(unwrapAboutDeg({100, 90, -270}, -90) == std::vector<double>{-260, 90, 90});
}

TEST_CASE("statistics azimuth with cancelling directions has no circular mean") {
    // {0, 90, 180, 270}: the unit vectors sum to zero, R = 0, no mean direction (documented: NaN, and the
    // unwrap centre falls back to 0 → angles in (−180, 180]: {0, 90, 180, −90}).
    const AzimuthSummary s = summarizeAzimuth({0, 90, 180, 270});
    CHECK(s.resultantLength < 1e-12);
    CHECK(std::isnan(s.circularMean));
    CHECK(s.unwrapCentre == 0.0);
    CHECK(s.linear.min == -90.0);
    CHECK(s.linear.max == 180.0);
    CHECK(std::isnan(circularMeanDeg({})));
    CHECK(std::isnan(summarizeAzimuth({}).linear.mean));
    CHECK(meanResultantLength({42, 42, 42}) == doctest::Approx(1.0).epsilon(1e-15));
}

// ===== portable random stream ==============================================================================

TEST_CASE("bootstrap random stream matches the published SplitMix64 and xoshiro256 star-star vectors") {
    // SplitMix64, seed 1234567: Rosetta Code "Pseudo-random numbers/Splitmix64" task output.
    SplitMix64 sm(1234567);
    for (std::uint64_t expected : {6457827717110365317ULL, 3203168211198807973ULL, 9817491932198370423ULL,
                                   4593380528125082431ULL, 16408922859458223821ULL})
        CHECK(sm.next() == expected);
    // xoshiro256** from state {1, 2, 3, 4}: the reference values used by C++ ports of Vigna's
    // xoshiro256starstar.c (first value by hand: rotl(2·5, 7)·9 = 1280·9 = 11520).
    Xoshiro256StarStar x(std::array<std::uint64_t, 4>{1, 2, 3, 4});
    for (std::uint64_t expected :
         {11520ULL, 0ULL, 1509978240ULL, 1215971899390074240ULL, 1216172134540287360ULL, 607988272756665600ULL,
          16172922978634559625ULL, 8476171486693032832ULL, 10595114339597558777ULL, 2904607092377533576ULL})
        CHECK(x.next() == expected);
    CHECK_THROWS_AS(Xoshiro256StarStar(std::array<std::uint64_t, 4>{0, 0, 0, 0}), InputError);
}

TEST_CASE("bootstrap index draws are in range and free of modulo bias") {
    Xoshiro256StarStar rng(7);
    // n = 3, 30 000 draws: each count 10 000 ± 82 (binomial σ); 400 is ~5σ.
    std::array<int, 3> counts{};
    bool inRange = true;
    for (int i = 0; i < 30000; ++i) {
        const std::uint64_t k = rng.below(3);
        inRange = inRange && k < 3;
        if (k < 3) ++counts[k];
    }
    CHECK(inRange);
    for (int c : counts) CHECK(std::abs(c - 10000) < 400);
    CHECK(rng.below(1) == 0);
    // n = 3·2^62: plain r % n would return values below 2^62 with probability 1/2 (the top quarter of
    // the 64-bit range folds onto them); unbiased is 2^62/n = 1/3. 20 000 draws: σ = 0.0033, tolerance 0.02.
    const std::uint64_t n = 3ULL << 62;
    int low = 0;
    inRange = true;
    for (int i = 0; i < 20000; ++i) {
        const std::uint64_t k = rng.below(n);
        inRange = inRange && k < n;
        if (k < (1ULL << 62)) ++low;
    }
    CHECK(inRange);
    CHECK(low / 20000.0 == doctest::Approx(1.0 / 3.0).epsilon(0.06));
}

// ===== bootstrap intervals =================================================================================

TEST_CASE("bootstrap is bit-identical for the same seed and differs for another seed") {
    const std::vector<double> a = normalSample(300, 1.0, 0.5, 11);
    const std::vector<double> b = normalSample(250, 1.2, 0.7, 12);
    const Interval d1 = bootstrapDifferenceCI(a, b, sampleMean, 500, 0.95, 42);
    const Interval d2 = bootstrapDifferenceCI(a, b, sampleMean, 500, 0.95, 42);
    CHECK(bitIdentical(d1.lo, d2.lo));
    CHECK(bitIdentical(d1.hi, d2.hi));
    const Interval d3 = bootstrapDifferenceCI(a, b, sampleMean, 500, 0.95, 43);
    CHECK((d3.lo != d1.lo || d3.hi != d1.hi));

    const Statistic median = [](const std::vector<double>& v) { return percentile(v, 50); };
    const Interval s1 = bootstrapCI(a, median, 400, 0.9, 7);
    const Interval s2 = bootstrapCI(a, median, 400, 0.9, 7);
    CHECK(bitIdentical(s1.lo, s2.lo));
    CHECK(bitIdentical(s1.hi, s2.hi));
    CHECK(s1.lo < s1.hi);
}

TEST_CASE("bootstrap CI of a difference of means covers the shift with the analytic width") {
    // a ~ N(0, 1), b ~ N(0.5, 2²), na = nb = 4000: difference of means 0.5, standard error
    // sqrt(1/4000 + 4/4000) = 0.0353553; the 95 % half-width is 1.96 × that = 0.0692965.
    // Tolerance 10 % on the half-width: Monte Carlo error of the 2.5/97.5 % points of 2000 replications
    // (a few %) plus the sampling error of the sample σ (≈ 1 %).
    const std::vector<double> a = normalSample(4000, 0.0, 1.0, 2024);
    const std::vector<double> b = normalSample(4000, 0.5, 2.0, 2025);
    const Interval ci = bootstrapDifferenceCI(a, b, sampleMean, 2000, 0.95, 99);
    const double analyticHalf = 1.96 * std::sqrt(1.0 / 4000 + 4.0 / 4000);
    CHECK(ci.lo < 0.5);
    CHECK(ci.hi > 0.5);
    CHECK(0.5 * (ci.hi - ci.lo) == doctest::Approx(analyticHalf).epsilon(0.10));

    // ten times fewer cuttings per design → about √10 = 3.16 times wider
    const std::vector<double> aSmall(a.begin(), a.begin() + 400);
    const std::vector<double> bSmall(b.begin(), b.begin() + 400);
    const Interval small = bootstrapDifferenceCI(aSmall, bSmall, sampleMean, 2000, 0.95, 99);
    CHECK(small.hi - small.lo > 2.0 * (ci.hi - ci.lo));
    CHECK(0.5 * (small.hi - small.lo) == doctest::Approx(analyticHalf * std::sqrt(10.0)).epsilon(0.10));
}

TEST_CASE("bootstrap CI of one mean covers it with the analytic width") {
    // N(10, 3²), n = 2000: 95 % half-width 1.96·3/√2000 = 0.131483; 10 % tolerance (Monte Carlo, as above).
    const std::vector<double> x = normalSample(2000, 10.0, 3.0, 5);
    const Interval ci = bootstrapCI(x, sampleMean, 2000, 0.95, 1);
    CHECK(ci.lo < 10.0);
    CHECK(ci.hi > 10.0);
    CHECK(0.5 * (ci.hi - ci.lo) == doctest::Approx(1.96 * 3.0 / std::sqrt(2000.0)).epsilon(0.10));
}

TEST_CASE("bootstrap CI of a fraction from 0-1 indicators or from a range statistic") {
    // 1000 cuttings, metric value i mod 10; "in range [0, 2]" holds for 300 of them → p̂ = 0.3.
    // 95 % half-width of a proportion: 1.96·sqrt(0.3·0.7/1000) = 0.028403; 10 % tolerance (Monte Carlo).
    std::vector<double> values, indicator;
    for (int i = 0; i < 1000; ++i) {
        values.push_back(i % 10);
        indicator.push_back(i % 10 <= 2 ? 1.0 : 0.0);
    }
    CHECK(fractionInRange(values, 0, 2) == 0.3);
    const Interval viaMean = bootstrapCI(indicator, sampleMean, 2000, 0.95, 3);
    const Interval viaRange = bootstrapCI(values, fractionInRangeStatistic(0, 2), 2000, 0.95, 3);
    CHECK(viaMean.lo < 0.3);
    CHECK(viaMean.hi > 0.3);
    CHECK(0.5 * (viaMean.hi - viaMean.lo) == doctest::Approx(1.96 * std::sqrt(0.21 / 1000)).epsilon(0.10));
    // same seed and size → same resampled indices; k/1000 either way → identical intervals
    CHECK(bitIdentical(viaMean.lo, viaRange.lo));
    CHECK(bitIdentical(viaMean.hi, viaRange.hi));
    CHECK_THROWS_AS(fractionInRangeStatistic(2, 0), InputError);
}

TEST_CASE("bootstrap rejects empty samples and bad arguments") {
    const std::vector<double> x{1, 2, 3};
    CHECK_THROWS_AS(bootstrapCI({}, sampleMean, 100, 0.95, 1), InputError);
    CHECK_THROWS_AS(bootstrapCI(x, sampleMean, 1, 0.95, 1), InputError);
    CHECK_THROWS_AS(bootstrapCI(x, sampleMean, 100, 1.0, 1), InputError);
    CHECK_THROWS_AS(bootstrapCI(x, sampleMean, 100, 0.0, 1), InputError);
    CHECK_THROWS_AS(bootstrapDifferenceCI(x, {}, sampleMean, 100, 0.95, 1), InputError);
    const Statistic bad = [](const std::vector<double>&) { return kNaN; };
    CHECK_THROWS_AS(bootstrapCI(x, bad, 100, 0.95, 1), InputError);
}

TEST_CASE("robust sigma is 1.4826 times the median absolute deviation, worked by hand, and ignores an outlier") {
    // {1, 2, 3, 4, 100}: median 3, absolute deviations {2, 1, 0, 1, 97}, their median 1 (Rousseeuw &
    // Croux 1993: σ ≈ 1.4826 MAD for normal data). The outlier 100 moves the sample std to 43.6, not this.
    CHECK(rasp::robustSigma({1, 2, 3, 4, 100}) == doctest::Approx(1.4826).epsilon(1e-12));
    // Even count: median of {0, 1, 3, 10} is 2; deviations {2, 1, 1, 8}, their median 1.5.
    CHECK(rasp::robustSigma({10, 0, 3, 1}) == doctest::Approx(1.4826 * 1.5).epsilon(1e-12));
    CHECK(std::isnan(rasp::robustSigma({})));
}
