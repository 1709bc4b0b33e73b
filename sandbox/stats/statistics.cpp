#include "sandbox/stats/statistics.h"

#include <boost/math/distributions/students_t.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "sandbox/core/errors.h"

namespace rasp {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNaN = statistics_detail::kNaN;
/// Below this mean resultant length the circular mean direction is treated as undefined.
constexpr double kMinResultantLength = 1e-12;

std::string str(double x) {
    std::ostringstream s;
    s.precision(17);
    s << x;
    return s.str();
}

void requireFinite(const std::vector<double>& values, const char* who) {
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (!std::isfinite(values[i])) {
            throw InputError(std::string(who) + ": value " + std::to_string(i) + " of " +
                             std::to_string(values.size()) + " is " + str(values[i]) +
                             "; statistics need finite values");
        }
    }
}

void requirePercent(double p, const char* who) {
    if (!(p >= 0.0 && p <= 100.0))
        throw InputError(std::string(who) + ": percentile must be in [0, 100], found " + str(p));
}

/// Hyndman & Fan (1996) definition 7 on sorted, finite, non-empty data.
double hf7(const std::vector<double>& x, double p) {
    const std::size_t n = x.size();
    const double h = static_cast<double>(n - 1) * (p / 100.0);
    const double hFloor = std::floor(h);
    const std::size_t j = static_cast<std::size_t>(hFloor);
    if (j + 1 >= n) return x[n - 1];  // p = 100, or n = 1
    const double g = h - hFloor;
    if (g == 0.0) return x[j];  // exact order statistic, also avoids 0·inf-style surprises
    return x[j] + g * (x[j + 1] - x[j]);
}

/// Mean and sample standard deviation of finite, non-empty data: two passes, with the correction term
/// of Chan, Golub & LeVeque (1983), "Algorithms for computing the sample variance", Am. Stat. 37(3):
/// s² = (Σd² − (Σd)²/n)/(n − 1), d = x − mean; the second term removes the rounding error of the mean.
void meanAndStd(const std::vector<double>& x, double& mean, double& stdDev) {
    const double n = static_cast<double>(x.size());
    double sum = 0;
    for (double v : x) sum += v;
    mean = sum / n;
    if (x.size() < 2) {
        stdDev = 0;
        return;
    }
    double sd = 0, sd2 = 0;
    for (double v : x) {
        const double d = v - mean;
        sd += d;
        sd2 += d * d;
    }
    const double var = (sd2 - sd * sd / n) / (n - 1);
    stdDev = std::sqrt(std::max(0.0, var));
}

double degToRad(double deg) { return deg * (kPi / 180.0); }
double radToDeg(double rad) { return rad * (180.0 / kPi); }

/// Mean of cos and sin of the angles; arguments are first reduced to [−180, 180] so that large
/// unwrapped inputs lose no accuracy in the conversion to radians.
void meanCosSin(const std::vector<double>& deg, double& c, double& s) {
    c = 0;
    s = 0;
    for (double a : deg) {
        const double r = degToRad(std::remainder(a, 360.0));  // remainder() is exact
        c += std::cos(r);
        s += std::sin(r);
    }
    c /= static_cast<double>(deg.size());
    s /= static_cast<double>(deg.size());
}

}  // namespace

// ----- linear statistics --------------------------------------------------------------------------------

Summary summarize(std::vector<double> values) {
    Summary out;
    requireFinite(values, "summarize");
    out.n = values.size();
    if (values.empty()) return out;
    std::sort(values.begin(), values.end());
    meanAndStd(values, out.mean, out.std);
    out.min = values.front();
    out.max = values.back();
    out.p5 = hf7(values, 5);
    out.p25 = hf7(values, 25);
    out.p50 = hf7(values, 50);
    out.p75 = hf7(values, 75);
    out.p95 = hf7(values, 95);
    return out;
}

double percentile(std::vector<double> sortedOrNot, double p) {
    requirePercent(p, "percentile");
    requireFinite(sortedOrNot, "percentile");
    if (sortedOrNot.empty()) return kNaN;
    std::sort(sortedOrNot.begin(), sortedOrNot.end());
    return hf7(sortedOrNot, p);
}

double percentileOfSorted(const std::vector<double>& sorted, double p) {
    requirePercent(p, "percentileOfSorted");
    requireFinite(sorted, "percentileOfSorted");
    if (sorted.empty()) return kNaN;
    return hf7(sorted, p);
}

double robustSigma(const std::vector<double>& values) {
    if (values.empty()) return kNaN;
    const double med = percentile(values, 50);
    std::vector<double> dev(values.size());
    for (size_t k = 0; k < values.size(); ++k) dev[k] = std::abs(values[k] - med);
    return 1.4826 * percentile(dev, 50);
}

double sampleMean(const std::vector<double>& values) {
    requireFinite(values, "sampleMean");
    if (values.empty()) return kNaN;
    double sum = 0;
    for (double v : values) sum += v;
    return sum / static_cast<double>(values.size());
}

double sampleStd(const std::vector<double>& values) {
    requireFinite(values, "sampleStd");
    if (values.empty()) return kNaN;
    double mean, stdDev;
    meanAndStd(values, mean, stdDev);
    return stdDev;
}

// ----- histograms and ranges ----------------------------------------------------------------------------

Histogram histogram(const std::vector<double>& values, double lo, double hi, int bins) {
    if (bins < 1) throw InputError("histogram: need at least 1 bin, found " + std::to_string(bins));
    if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi))
        throw InputError("histogram: need finite lo < hi, found lo = " + str(lo) + ", hi = " + str(hi));
    requireFinite(values, "histogram");

    Histogram h;
    const std::size_t nb = static_cast<std::size_t>(bins);
    h.edges.resize(nb + 1);
    for (std::size_t i = 0; i <= nb; ++i)
        h.edges[i] = lo + (hi - lo) * (static_cast<double>(i) / static_cast<double>(nb));
    h.edges.front() = lo;
    h.edges.back() = hi;
    h.counts.assign(nb, 0);

    const double scale = static_cast<double>(nb) / (hi - lo);
    for (double v : values) {
        if (v < lo) {
            ++h.below;
            continue;
        }
        if (v > hi) {
            ++h.above;
            continue;
        }
        // First guess from the arithmetic, then corrected against the stored edges so that the bin a
        // value lands in agrees exactly with the edges reported (rounding may put the guess one off).
        std::size_t i = std::min(nb - 1, static_cast<std::size_t>((v - lo) * scale));
        while (i > 0 && v < h.edges[i]) --i;
        while (i + 1 < nb && v >= h.edges[i + 1]) ++i;
        ++h.counts[i];
    }
    return h;
}

Histogram histogramAuto(const std::vector<double>& values, int bins) {
    requireFinite(values, "histogramAuto");
    if (values.empty()) return histogram(values, 0.0, 1.0, bins);
    const auto [mn, mx] = std::minmax_element(values.begin(), values.end());
    double lo = *mn, hi = *mx;
    if (!(lo < hi)) {
        const double w = lo == 0.0 ? 0.5 : 0.5 * std::abs(lo);
        lo -= w;
        hi += w;
    }
    return histogram(values, lo, hi, bins);
}

double fractionInRange(const std::vector<double>& values, double lo, double hi) {
    if (std::isnan(lo) || std::isnan(hi) || lo > hi)
        throw InputError("fractionInRange: need lo <= hi, found lo = " + str(lo) + ", hi = " + str(hi));
    requireFinite(values, "fractionInRange");
    if (values.empty()) return 0.0;
    std::size_t in = 0;
    for (double v : values)
        if (v >= lo && v <= hi) ++in;
    return static_cast<double>(in) / static_cast<double>(values.size());
}

// ----- circular statistics ------------------------------------------------------------------------------

double circularMeanDeg(const std::vector<double>& deg) {
    requireFinite(deg, "circularMeanDeg");
    if (deg.empty()) return kNaN;
    double c, s;
    meanCosSin(deg, c, s);
    if (std::hypot(c, s) < kMinResultantLength) return kNaN;
    double m = radToDeg(std::atan2(s, c));
    if (m <= -180.0 || m > 180.0) m = 180.0;  // range (−180, 180], as the azimuth
    return m;
}

double meanResultantLength(const std::vector<double>& deg) {
    requireFinite(deg, "meanResultantLength");
    if (deg.empty()) return kNaN;
    double c, s;
    meanCosSin(deg, c, s);
    return std::min(1.0, std::hypot(c, s));
}

std::vector<double> unwrapAboutDeg(const std::vector<double>& deg, double centreDeg) {
    if (!std::isfinite(centreDeg)) throw InputError("unwrapAboutDeg: centre must be finite, found " + str(centreDeg));
    requireFinite(deg, "unwrapAboutDeg");
    std::vector<double> out;
    out.reserve(deg.size());
    for (double a : deg) {
        double d = std::fmod(a - centreDeg, 360.0);  // (−360, 360); fmod itself is exact
        if (d <= -180.0) d += 360.0;
        else if (d > 180.0) d -= 360.0;
        out.push_back(centreDeg + d);  // offset d in (−180, 180]
    }
    return out;
}

AzimuthSummary summarizeAzimuth(const std::vector<double>& deg) {
    requireFinite(deg, "summarizeAzimuth");
    AzimuthSummary out;
    if (deg.empty()) return out;
    out.resultantLength = meanResultantLength(deg);
    out.circularMean = circularMeanDeg(deg);
    out.unwrapCentre = std::isnan(out.circularMean) ? 0.0 : out.circularMean;
    out.linear = summarize(unwrapAboutDeg(deg, out.unwrapCentre));
    return out;
}

// ----- bootstrap ----------------------------------------------------------------------------------------

Xoshiro256StarStar::Xoshiro256StarStar(std::uint64_t seed) {
    SplitMix64 sm(seed);
    for (auto& w : s_) w = sm.next();
}

Xoshiro256StarStar::Xoshiro256StarStar(const std::array<std::uint64_t, 4>& state) : s_(state) {
    if (s_[0] == 0 && s_[1] == 0 && s_[2] == 0 && s_[3] == 0)
        throw InputError("xoshiro256**: the all-zero state is not allowed (the generator would output only 0)");
}

Statistic fractionInRangeStatistic(double lo, double hi) {
    fractionInRange({}, lo, hi);  // validate the bounds now, not on the first resample
    return [lo, hi](const std::vector<double>& v) { return fractionInRange(v, lo, hi); };
}

namespace {

void checkBootstrapArgs(const char* who, const std::vector<double>& x, const char* name, int resamples,
                        double confidence) {
    if (x.empty()) throw InputError(std::string(who) + ": sample '" + name + "' is empty");
    requireFinite(x, who);
    if (resamples < 2) throw InputError(std::string(who) + ": need at least 2 resamples, found " + std::to_string(resamples));
    if (!(confidence > 0.0 && confidence < 1.0))
        throw InputError(std::string(who) + ": confidence must be in (0, 1), found " + str(confidence));
}

void resampleInto(const std::vector<double>& x, Xoshiro256StarStar& rng, std::vector<double>& out) {
    const std::uint64_t n = x.size();
    out.resize(x.size());
    for (auto& v : out) v = x[rng.below(n)];
}

double checkedStatistic(const Statistic& statistic, const std::vector<double>& sample, const char* who, int r) {
    const double t = statistic(sample);
    if (!std::isfinite(t))
        throw InputError(std::string(who) + ": the statistic returned " + str(t) + " on resample " + std::to_string(r));
    return t;
}

/// Efron & Tibshirani (1993) eq. 13.5: the α and 1 − α percentiles of the bootstrap replications,
/// α = (1 − confidence)/2; interpolated by definition 7 rather than taking the (Bα)-th value.
Interval percentileInterval(std::vector<double>& replications, double confidence) {
    std::sort(replications.begin(), replications.end());
    const double alpha = 0.5 * (1.0 - confidence);
    return {hf7(replications, 100.0 * alpha), hf7(replications, 100.0 * (1.0 - alpha))};
}

}  // namespace

Interval bootstrapCI(const std::vector<double>& a, const Statistic& statistic, int resamples, double confidence,
                     std::uint64_t seed) {
    checkBootstrapArgs("bootstrapCI", a, "a", resamples, confidence);
    Xoshiro256StarStar rng(seed);
    std::vector<double> buffer, replications(static_cast<std::size_t>(resamples));
    for (int r = 0; r < resamples; ++r) {
        resampleInto(a, rng, buffer);
        replications[static_cast<std::size_t>(r)] = checkedStatistic(statistic, buffer, "bootstrapCI", r);
    }
    return percentileInterval(replications, confidence);
}

Interval bootstrapDifferenceCI(const std::vector<double>& a, const std::vector<double>& b, const Statistic& statistic,
                               int resamples, double confidence, std::uint64_t seed) {
    checkBootstrapArgs("bootstrapDifferenceCI", a, "a", resamples, confidence);
    checkBootstrapArgs("bootstrapDifferenceCI", b, "b", resamples, confidence);
    Xoshiro256StarStar rng(seed);
    std::vector<double> bufA, bufB, replications(static_cast<std::size_t>(resamples));
    for (int r = 0; r < resamples; ++r) {
        resampleInto(a, rng, bufA);  // draw order: a first, then b (determinism contract)
        resampleInto(b, rng, bufB);
        const double ta = checkedStatistic(statistic, bufA, "bootstrapDifferenceCI", r);
        const double tb = checkedStatistic(statistic, bufB, "bootstrapDifferenceCI", r);
        const double diff = tb - ta;
        if (!std::isfinite(diff))
            throw InputError("bootstrapDifferenceCI: statistic(b*) − statistic(a*) overflowed on resample " +
                             std::to_string(r));
        replications[static_cast<std::size_t>(r)] = diff;
    }
    return percentileInterval(replications, confidence);
}

}  // namespace rasp

namespace rasp {

double studentTQuantile(double p, double dof) {
    if (!(p > 0 && p < 1)) throw InputError("studentTQuantile: p must lie in (0, 1), found " + std::to_string(p));
    if (!(dof >= 1)) throw InputError("studentTQuantile: needs at least 1 degree of freedom, found " + std::to_string(dof));
    return boost::math::quantile(boost::math::students_t_distribution<double>(dof), p);
}

}  // namespace rasp
