// The value checks and the options that several commands share (sandbox/cli/command_options.h).
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "sandbox/cli/command_options.h"

namespace rasp::cli {

namespace {

std::string found(const std::string& text) { return ", found '" + text + "'"; }

/// Plain decimal digits with an optional sign: CLI11's own integer reading takes "010" as octal and
/// "0x10" as hex, which nobody means on this command line.
bool decimalInteger(const std::string& s, bool allowSign) {
    size_t k = 0;
    if (allowSign && k < s.size() && (s[k] == '-' || s[k] == '+')) ++k;
    if (k == s.size()) return false;
    for (; k < s.size(); ++k)
        if (s[k] < '0' || s[k] > '9') return false;
    return true;
}

/// A finite number written in full (strtod must use every character).
bool finite(const std::string& s, double& x) {
    if (s.empty()) return false;
    char* end = nullptr;
    x = std::strtod(s.c_str(), &end);
    return *end == '\0' && std::isfinite(x);
}

}  // namespace

CLI::Validator integerAtLeast(long long lo) {
    return CLI::Validator(
        [lo](std::string& s) -> std::string {
            const std::string want = "expected an integer >= " + std::to_string(lo);
            if (!decimalInteger(s, true)) return want + found(s);
            errno = 0;
            const long long x = std::strtoll(s.c_str(), nullptr, 10);
            // The options are ints: a count past a billion is a typo, not a request.
            if (errno == ERANGE || x < lo || x > 1000000000LL) return want + found(s);
            s = std::to_string(x);  // what CLI11 then converts: "010" is ten
            return {};
        },
        "", "integer >= " + std::to_string(lo));
}

CLI::Validator unsignedInteger() {
    return CLI::Validator(
        [](std::string& s) -> std::string {
            if (!decimalInteger(s, false)) return "expected an integer >= 0" + found(s);
            errno = 0;
            const unsigned long long x = std::strtoull(s.c_str(), nullptr, 10);
            if (errno == ERANGE) return "expected an integer < 2^64" + found(s);
            s = std::to_string(x);
            return {};
        },
        "", "unsigned integer");
}

CLI::Validator finiteNumber() {
    return CLI::Validator(
        [](std::string& s) -> std::string {
            double x = 0;
            return finite(s, x) ? std::string() : "expected a number" + found(s);
        },
        "", "number");
}

CLI::Validator positiveNumber() {
    return CLI::Validator(
        [](std::string& s) -> std::string {
            double x = 0;
            return finite(s, x) && x > 0 ? std::string() : "expected a number > 0" + found(s);
        },
        "", "number > 0");
}

CLI::Validator numberAtLeastZero() {
    return CLI::Validator(
        [](std::string& s) -> std::string {
            double x = 0;
            return finite(s, x) && x >= 0 ? std::string() : "expected a number >= 0" + found(s);
        },
        "", "number >= 0");
}

CLI::Option* addOut(CLI::App& cmd, std::string& dir, const std::string& what) {
    return cmd.add_option("-o,--out", dir, what)->type_name("OUT");
}

CLI::Option* addSets(CLI::App& cmd, std::vector<std::string>& sets, const std::string& what) {
    // One word per --set (also --set=K=V), repeatable: a scene path after it is not taken as a second value.
    return cmd.add_option("--set", sets, what)
        ->type_name("KEY=VALUE")
        ->allow_extra_args(false)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

CLI::Option* addQuiet(CLI::App& cmd, bool& quiet) { return cmd.add_flag("--quiet", quiet, "no progress lines"); }

CLI::Option* addJobs(CLI::App& cmd, int& jobs, const std::string& what) {
    return cmd.add_option("-j,--jobs", jobs, what)->type_name("N")->transform(integerAtLeast(1))->capture_default_str();
}

CLI::Option* addResamples(CLI::App& cmd, int& resamples) {
    // Fewer resamples than 100 make the bootstrap's 2.5 and 97.5 percentiles meaningless.
    return cmd.add_option("--resamples", resamples, "bootstrap resamples of the confidence intervals")
        ->type_name("N")
        ->transform(integerAtLeast(100))
        ->capture_default_str();
}

CLI::Option* addSeed(CLI::App& cmd, std::uint64_t& seed) {
    return cmd.add_option("--seed", seed, "seed of the bootstrap resampling")
        ->type_name("S")
        ->transform(unsignedInteger())
        ->capture_default_str();
}

CLI::Option* addNoPlots(CLI::App& cmd, bool& plots) {
    return cmd.add_flag_callback("--no-plots", [&plots] { plots = false; }, "write no PNG plots");
}

void badCommandLine(const std::string& message) { throw CLI::ValidationError(message); }

}  // namespace rasp::cli
