#pragma once
// What one kind of experiment (drop_test, incline, flow_tracks) gives the shared diagnosis method of
// diagnosis_driver.h (docs/diagnose.md, "Method"): the driver estimates nothing and simulates nothing
// itself; it splits, fits, judges and reports through this interface.
//
//   DiagnosisKind     static: the name in the measurement file, the CSV it reads (measurement.cpp),
//                     what its series are called, its diagnosis.md extras, and `open`, which turns one
//                     measurement into a
//   DiagnosisProblem  the data with their noise, the simulator, the candidates and their residuals,
//                     and the kind's members of diagnosis.json and its plot data.
//
// Adding a kind: one .cpp file that defines `const DiagnosisKind& someKind()` and its problem class,
// plus its line in diagnosis_kinds.cpp (and the file in this folder's CMakeLists.txt source list).
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "sandbox/core/json.h"
#include "sandbox/stats/model_selection.h"

namespace rasp {

struct Measurement;

/// The CSV a kind reads. measurement.cpp parses every layout the same way (a series per id in the
/// first column; an `angle_deg` column makes one value per row instead).
struct DataFormat {
    std::vector<std::vector<std::string>> layouts;  ///< accepted headers, in order of preference
    double maxPosition = 1e300;  ///< largest plausible |position| [m]: data in mm exceed it ≈ 1000×
    double maxTime = 1e300;      ///< largest plausible time [s]: data in ms exceed it
    bool angleNoise = false;     ///< the measurement file may state noise_deg
    /// Per-trial kinds: the header is `layouts[0]` (the id and key columns) followed by any of these,
    /// each at most once; one row per trial, an empty field where a quantity was not measured.
    std::vector<std::string> optionalColumns = {};
    /// Per-trial kinds: the range of the key column, [keyMin, keyMax), and what it is.
    double keyMin = 0, keyMax = 0;
    /// Per-trial kinds: the plausible |value| of each optional column (same order); a larger one is a
    /// unit error (a ratio in percent). 0: no bound.
    std::vector<double> optionalMaxAbs = {};
};

/// One fitted parameter of a candidate, in the coordinate u the minimiser searches (a log axis is
/// ln of the parameter; drop_test's Thornton law uses decorrelated coordinates).
struct SearchAxis {
    double lo = 0, hi = 1;       ///< search box [unit of u]
    double tolerance = 0;        ///< one-parameter search: golden section down to this bracket [unit of u]
    double curvatureStep = 0;    ///< h of the Hessian's central differences for σ [unit of u]
};

/// A candidate cause as the driver sees it (the kind maps its index and u to its simulator model).
struct Candidate {
    std::string cause;                   ///< the verdict's name (docs/diagnose.md, "Vocabulary")
    std::vector<std::string> sceneKeys;  ///< scene keys the fitted model sets: every cause is a simulator feature
    std::vector<SearchAxis> axes;        ///< fitted parameters (nuisance parameters are not counted)
    /// Evaluate the curvature's stencil clamped into the box: for models that are not physical outside
    /// it (μ_k > μ_s, k_c < 0), a one-sided difference at a bound.
    bool curvatureInsideBox = false;
};

/// A reported value of a fitted candidate (diagnosis.json "parameters" and "uncertainty_1sigma").
struct ReportedValue {
    std::string name;
    double value = 0;            ///< in the unit of its scene key
    bool fitted = true;          ///< has a 1σ entry (false: a fixed input shown for reference)
    double sigma = 0;            ///< 1σ [unit of value]; NaN where the curvature gives none
    bool atBound = false;        ///< the value sits at a bound of its range (e_0 capped at 1), where σ may not exist
};

/// Where a fitted value has no σ: its 1σ interval from Δχ² scans along each search axis
/// (diagnosis_decision.h); one-sided when the value is at one of its ends.
struct ValueInterval {
    double lo = std::numeric_limits<double>::quiet_NaN();  ///< NaN: the value has a σ instead
    double hi = std::numeric_limits<double>::quiet_NaN();
    std::string note;            ///< how the interval was found, and whether the data bound it
};

/// Whether a candidate's fitted values are physically plausible for the stated particles and materials
/// (reported for `ambiguous` verdicts, where the data alone cannot separate the candidates).
struct Plausibility {
    enum class Status { Plausible, Implausible, NoCriterion };
    Status status = Status::NoCriterion;
    std::string criterion;       ///< the test and its source, one sentence
    Json values = Json::object();  ///< the numbers it compared (e.g. the Bond number and its bound)
};

/// A measurement that separates two causes of one kind (docs/diagnose.md, the kinds' tables).
struct Separation {
    std::string a, b;            ///< the two causes (either order)
    std::string measurement;     ///< what to measure, and why it separates them
};

/// Fit of one model to one series (a drop, a track, a trial) with that series' nuisance parameters
/// profiled out. A kind derives from it to keep what its plots need (trajectories, time offsets).
struct SeriesFit {
    virtual ~SeriesFit() = default;
    double chi2 = 0;   ///< Σ r²/σ² [-]
    double sse = 0;    ///< Σ r² [m² or deg²]
    double n = 0;      ///< residuals counted
};
using SeriesFits = std::vector<std::shared_ptr<const SeriesFit>>;

/// A model to simulate: the baseline, or candidate `candidate` at search point u.
struct ModelPoint {
    static constexpr int kBaseline = -1;
    int candidate = kBaseline;
    std::vector<double> u;
};

/// Training and held-out series (indices into the problem's series, ascending) and how they were chosen.
struct Split {
    std::vector<size_t> train, heldout;
    std::string rule;  ///< one sentence for diagnosis.json
};

/// A candidate after fitting on the training series and scoring on the held-out ones.
struct FittedCandidate {
    Minimum best;                          ///< u at the training χ² minimum
    CurvatureSigmas sigmaU;                ///< 1σ of each u, or why there is none
    bool atBound = false;                  ///< a value at its bound, or the curvature's stencil crosses the box
    std::vector<ReportedValue> parameters;
    std::vector<ValueInterval> intervals;  ///< one per parameter (diagnosis_decision.h fillIntervals)
    SeriesFits heldout;                    ///< the held-out series at u
    CandidateScore score;
    double dofTrain = 0;                   ///< training residuals − nuisances − fitted parameters
    double wallTime = 0;                   ///< [s]
};

/// Everything the driver found, for the kind's report and plots.
struct DiagnosisResults {
    Split split;
    SeriesFits baseline;                   ///< every series under the baseline
    std::vector<Candidate> candidates;
    std::vector<FittedCandidate> fitted;   ///< one per candidate
    Verdict verdict;
    int extended = -1;  ///< candidate of the extended model: the winner, for `unexplained` the best; −1: none
    SeriesFits extendedAll;                ///< every series under the extended model (the baseline if none)
};

/// The kind's members of diagnosis.json; the driver places them around the shared ones in this order:
/// head, "baseline" (shared block, then `baseline`), "candidates", afterCandidates, "gain", "split",
/// afterSplit, then "wall_time_s" and "threads". plotData becomes diagnosis_plot_data.json.
struct KindReport {
    Json head = Json::object();            ///< kind, files, verdict, noise, numerical error, …
    Json baseline = Json::object();
    Json afterCandidates = Json::object();
    Json afterSplit = Json::object();
    Json plotData = Json::object();
};

/// One measurement of one kind, ready to fit: built by DiagnosisKind::open, which loads the scene,
/// builds the simulator, settles the noise and prepares the baseline (throwing InputError on bad input).
class DiagnosisProblem {
public:
    virtual ~DiagnosisProblem() = default;

    virtual size_t seriesCount() const = 0;
    virtual std::string seriesId(size_t i) const = 0;   ///< as written in the CSV
    virtual double residualCount(size_t i) const = 0;   ///< residuals of series i (samples × coordinates)
    virtual double nuisanceCount(size_t i) const = 0;   ///< parameters profiled per series, for every model alike
    virtual Split split() const = 0;

    /// The candidates for this split (drop_test's Thornton coordinates are centred on the training drops).
    virtual std::vector<Candidate> candidates(const Split& split) = 0;
    /// Fits of a model to the series `which`, in that order.
    virtual SeriesFits fit(const ModelPoint& model, const std::vector<size_t>& which) = 0;
    /// The reported values of candidate c at u, given the 1σ of each u.
    virtual std::vector<ReportedValue> parameters(int c, const std::vector<double>& u,
                                                  const std::vector<double>& sigmaU) const = 0;
    /// How many candidates may be fitted at once (fit is then called from that many threads).
    virtual int candidateThreads() const { return 1; }
    virtual int threads() const = 0;                    ///< worker threads, for diagnosis.json

    virtual KindReport report(const DiagnosisResults& r) = 0;
    /// The plausibility of candidate c with the fitted values `values` (its parameters()).
    virtual Plausibility plausibility(int c, const std::vector<ReportedValue>& values) const = 0;
};

/// A kind of measurement: the registry's entry (diagnosis_kinds.cpp).
struct DiagnosisKind {
    std::string name;            ///< `kind:` in the measurement file
    std::string seriesNoun;      ///< what the data are split and resampled by: "drops", "tracks", "trials"
    std::string noiseEstimate;   ///< how σ is estimated from the data when not stated: "second differences"
    DataFormat data;
    std::function<std::unique_ptr<DiagnosisProblem>(const Measurement&)> open;
    /// diagnosis.md: a paragraph after the baseline's (empty: none), and the plots (alt text, PNG file).
    std::function<std::string(const Json& diagnosis)> markdownNotes;
    std::vector<std::pair<std::string, std::string>> plots;
    /// For `ambiguous`: the measurement that separates each pair of this kind's causes.
    std::vector<Separation> separations;
};

/// The registered kind `name`, or nullptr.
const DiagnosisKind* findDiagnosisKind(const std::string& name);
/// The registered kinds' names, in registry order.
std::vector<std::string> diagnosisKindNames();

}  // namespace rasp
