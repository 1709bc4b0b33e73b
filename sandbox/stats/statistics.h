#pragma once
// Descriptive statistics and bootstrap confidence intervals for the flow metrics of thrown cuttings
// (the study, section 4: per metric a histogram, mean, standard deviation, percentiles 5/25/50/75/95
// and the percentage of cuttings in a given range; design comparisons with bootstrap intervals).
//
// Choices, and why:
//  * Percentiles interpolate linearly between order statistics, Hyndman & Fan (1996), "Sample quantiles
//    in statistical packages", Am. Stat. 50(4) 361–365, definition 7 — the default of numpy.percentile
//    and R's quantile(), so numbers can be checked against either.
//  * The standard deviation is the sample one (divisor n − 1), computed in two passes with the
//    Chan–Golub–LeVeque correction term: data with a large offset (positions, times) keep full precision.
//  * Azimuths are circular. A flow aimed backward straddles ±180°, and linear statistics of the raw
//    values would report a mean near 0° and a huge spread. summarizeAzimuth() unwraps the angles about
//    their circular mean first (the cut goes through the opposite direction), then uses the linear
//    statistics. The reported numbers stay unwrapped (they may lie outside (−180, 180]) so that
//    min ≤ p5 ≤ … ≤ p95 ≤ max always holds; wrap them for display if needed.
//  * Bootstrap: percentile intervals (Efron & Tibshirani 1993, An Introduction to the Bootstrap,
//    ch. 13). The random stream is our own xoshiro256** seeded by SplitMix64, and indices come from an
//    unbiased rejection method, so a seed gives bit-identical intervals with any compiler and standard
//    library (std::uniform_int_distribution is implementation-defined and was rejected for that).
//
// Every function throws InputError on NaN or infinite values (statistics of them mean nothing and
// sorting NaN is undefined), and on invalid arguments (p outside [0, 100], bins < 1, lo ≥ hi, …).
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

namespace rasp {

namespace statistics_detail {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace statistics_detail

/// Descriptive statistics of one sample. For n = 0 every double field is NaN.
struct Summary {
    std::size_t n = 0;                        ///< number of values
    double mean = statistics_detail::kNaN;    ///< arithmetic mean
    double std = statistics_detail::kNaN;     ///< sample standard deviation (divisor n − 1); 0 for n = 1
    double min = statistics_detail::kNaN;
    double max = statistics_detail::kNaN;
    double p5 = statistics_detail::kNaN;      ///< percentiles, Hyndman & Fan definition 7
    double p25 = statistics_detail::kNaN;
    double p50 = statistics_detail::kNaN;
    double p75 = statistics_detail::kNaN;
    double p95 = statistics_detail::kNaN;
};

/// Summary of `values` (any order). Empty input gives n = 0 and NaN fields.
Summary summarize(std::vector<double> values);

/// p-th percentile (p in [0, 100]) of `sortedOrNot`, Hyndman & Fan (1996) definition 7:
/// h = (n − 1) p/100, Q = x[⌊h⌋] + (h − ⌊h⌋)(x[⌊h⌋+1] − x[⌊h⌋]) on the sorted values (0-based).
/// NaN for empty input.
double percentile(std::vector<double> sortedOrNot, double p);

/// Same as percentile() for values already sorted ascending (not checked); no copy.
double percentileOfSorted(const std::vector<double>& sorted, double p);

/// Robust standard deviation: 1.4826 × the median absolute deviation from the median (the factor makes
/// it σ for normal data; Rousseeuw & Croux 1993). NaN for empty input.
double robustSigma(const std::vector<double>& values);

/// Arithmetic mean; NaN for empty input. Usable as a bootstrap statistic.
double sampleMean(const std::vector<double>& values);

/// Sample standard deviation (divisor n − 1); 0 for one value, NaN for empty input.
double sampleStd(const std::vector<double>& values);

/// Fixed-width histogram. Bin i is [edges[i], edges[i+1]), the last bin is closed [edges[bins−1], edges[bins]].
struct Histogram {
    std::vector<double> edges;         ///< bins + 1 ascending edges; edges.front() = lo, edges.back() = hi exactly
    std::vector<std::size_t> counts;   ///< bins counts
    std::size_t below = 0;             ///< values < lo, not in any bin
    std::size_t above = 0;             ///< values > hi, not in any bin
};

/// Histogram of `values` on [lo, hi] with `bins` equal bins (edges[i] = lo + (hi − lo)·i/bins). A value
/// equal to an interior edge is counted in the bin that starts there; a value equal to hi in the last bin.
/// Throws InputError unless lo < hi (both finite) and bins ≥ 1.
Histogram histogram(const std::vector<double>& values, double lo, double hi, int bins);

/// Histogram on [min, max] of the data. Constant data (min = max = c) uses [c − w, c + w] with
/// w = |c|/2 (w = 0.5 for c = 0), so that the bins have a non-zero width and all values fall in one of
/// them. Empty input gives the range [0, 1] with zero counts.
Histogram histogramAuto(const std::vector<double>& values, int bins);

/// Fraction of all values in the closed interval [lo, hi]; 0 for empty input ("percentage of cuttings
/// in a given range" = 100 × this). Throws InputError if lo > hi or a bound is NaN (±inf bounds are fine).
double fractionInRange(const std::vector<double>& values, double lo, double hi);

// ----- circular data (angles in degrees) ------------------------------------------------------------

/// Circular mean direction [deg] in (−180, 180]: atan2(mean sin θ, mean cos θ) (Mardia & Jupp 2000,
/// Directional Statistics, §2.2.1). NaN for empty input or when the mean resultant length is below
/// 1e-12 (directions that cancel, e.g. {0, 180}: no mean direction exists, and the rounding noise of the
/// sums would otherwise pick an arbitrary one).
double circularMeanDeg(const std::vector<double>& deg);

/// Mean resultant length R = |mean of the unit vectors (cos θ, sin θ)| in [0, 1]: 1 = all equal,
/// near 0 = spread around the circle. NaN for empty input.
double meanResultantLength(const std::vector<double>& deg);

/// Each angle mapped to the interval (centre − 180, centre + 180] by adding a multiple of 360.
std::vector<double> unwrapAboutDeg(const std::vector<double>& deg, double centreDeg);

/// Statistics of azimuths.
struct AzimuthSummary {
    Summary linear;                                 ///< summarize() of the angles unwrapped about unwrapCentre [deg]
    double circularMean = statistics_detail::kNaN;  ///< circularMeanDeg() [deg]; NaN if undefined
    double resultantLength = statistics_detail::kNaN;  ///< meanResultantLength() [-]
    double unwrapCentre = 0;                        ///< centre used for unwrapping [deg]: the circular mean, or 0 if undefined
};

/// Azimuth statistics: the angles are unwrapped about their circular mean (about 0 if it is undefined,
/// i.e. for empty input or R < 1e-12), then summarised linearly. linear.mean, the percentiles, min and
/// max refer to the unwrapped angles and may lie outside (−180, 180] (e.g. p95 = 189 for a flow centred
/// on 180); they are reported unwrapped so that p5 ≤ p50 ≤ p95 always holds. linear.mean is close to,
/// but not the same as, circularMean (arithmetic vs vector mean).
AzimuthSummary summarizeAzimuth(const std::vector<double>& deg);

// ----- bootstrap --------------------------------------------------------------------------------------

/// Closed interval [lo, hi].
struct Interval {
    double lo = statistics_detail::kNaN;
    double hi = statistics_detail::kNaN;
};

/// A statistic of one sample (mean, a percentile, a fraction, …).
using Statistic = std::function<double(const std::vector<double>&)>;

/// Statistic "fraction of values in [lo, hi]" (fractionInRange), for bootstrapping the percentage of
/// cuttings in a range directly from the metric values. Equivalent alternative: a vector of 0/1
/// indicators (1 = in range, captured, …) with sampleMean as the statistic.
Statistic fractionInRangeStatistic(double lo, double hi);

/// Percentile-bootstrap confidence interval of statistic(a) (Efron & Tibshirani 1993, ch. 13):
/// `resamples` samples of size n drawn from a with replacement, the statistic of each, and the
/// (1 − confidence)/2 and (1 + confidence)/2 percentiles (definition 7, as above) of those values.
/// Deterministic for a given seed. Throws InputError for empty a, resamples < 2, confidence outside
/// (0, 1), or a statistic that returns NaN/inf on a resample.
Interval bootstrapCI(const std::vector<double>& a, const Statistic& statistic, int resamples, double confidence,
                     std::uint64_t seed);

/// Percentile-bootstrap confidence interval of statistic(b) − statistic(a): each resample draws a* from
/// a and b* from b independently with replacement (sizes na, nb) and records statistic(b*) − statistic(a*).
/// Draw order (fixed, part of the determinism contract): for each resample, na indices into a, then nb
/// indices into b, all from one xoshiro256** stream seeded with `seed`. Throws as bootstrapCI.
/// For a fraction (capture rate) pass 0/1 vectors with sampleMean, or fractionInRangeStatistic.
Interval bootstrapDifferenceCI(const std::vector<double>& a, const std::vector<double>& b, const Statistic& statistic,
                               int resamples, double confidence, std::uint64_t seed);

// ----- portable pseudo-random numbers -------------------------------------------------------------------

/// SplitMix64 (Steele, Lea & Flood 2014, "Fast splittable pseudorandom number generators", OOPSLA);
/// used only to expand a 64-bit seed into the xoshiro state, as Vigna recommends.
class SplitMix64 {
public:
    explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }

private:
    std::uint64_t state_;
};

/// xoshiro256** 1.0 (Blackman & Vigna 2021, "Scrambled linear pseudorandom number generators",
/// ACM TOMS 47(4)). Pure 64-bit integer arithmetic: the same stream on every platform.
class Xoshiro256StarStar {
public:
    /// State from four SplitMix64 outputs of `seed` (never all zero).
    explicit Xoshiro256StarStar(std::uint64_t seed);
    /// Explicit state (for reference vectors); throws InputError if all four words are zero.
    explicit Xoshiro256StarStar(const std::array<std::uint64_t, 4>& state);

    std::uint64_t next() {
        const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
        const std::uint64_t t = s_[1] << 17;
        s_[2] ^= s_[0];
        s_[3] ^= s_[1];
        s_[1] ^= s_[2];
        s_[0] ^= s_[3];
        s_[2] ^= t;
        s_[3] = rotl(s_[3], 45);
        return result;
    }

    /// Uniform integer in [0, n), n ≥ 1, without modulo bias: draws below 2^64 mod n are rejected, so the
    /// accepted range is a multiple of n (the arc4random_uniform method). Expected draws < 2.
    std::uint64_t below(std::uint64_t n) {
        const std::uint64_t threshold = (0 - n) % n;  // = 2^64 mod n
        for (;;) {
            const std::uint64_t r = next();
            if (r >= threshold) return r % n;
        }
    }

private:
    static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    std::array<std::uint64_t, 4> s_;
};

}  // namespace rasp

namespace rasp {

/// The p-quantile of Student's t distribution with dof ≥ 1 degrees of freedom (Boost.Math, to double
/// precision): the half-width of a two-sided 95 % interval of a mean of n values is
/// studentTQuantile(0.975, n − 1) s/√n (Student 1908).
double studentTQuantile(double p, double dof);

}  // namespace rasp
