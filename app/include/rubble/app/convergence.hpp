// `rubble convergence` (issue "error against run time"): one scene run at each value of a
// resolution knob (runs/NN/), the quantities of interest read from each summary.json by dotted
// path, their error against a given value, a reference run or the Richardson extrapolation of the
// three finest runs, the observed order, and the cheapest value within an error budget: written as
// convergence.csv, convergence.md, convergence.json and the plot convergence.png.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rubble::app {

struct ConvergenceOptions {
    std::filesystem::path scene;
    std::string param;                     ///< the knob, a dotted scene key
    std::vector<std::string> values;       ///< as written on the command line
    std::vector<std::string> quantities;   ///< dotted summary.json paths (default: the scene's responses)
    std::vector<std::string> sets;         ///< --set for every run
    /// --with KEY=FACTOR: keys that follow the knob, each set to FACTOR x its value in every run
    /// (particles.d_max = 2 x particles.d_min; the particle sizes with the element size)
    std::vector<std::pair<std::string, double>> tied;
    std::optional<double> reference;       ///< the exact value of every quantity
    std::filesystem::path reference_run;   ///< or a run directory whose summary.json gives them
    bool finer_larger = false;             ///< the knob refines as it grows (a penalty scale), not as it shrinks
    std::optional<double> budget;          ///< recommend the cheapest run within this relative error
    std::filesystem::path out = "out/convergence";
    int jobs = 1;                          ///< runs at once (their wall times then share the machine)
    int threads = 0;                       ///< in all (0: every core)
    bool quiet = false;
    bool plots = true;
};

/// One run of the study.
struct ConvergenceRun {
    std::string value;
    double h = 0.0;                   ///< the knob as a resolution: the value, or 1 / value when finer_larger
    double wall_seconds = 0.0;        ///< the run's summary.json wall_seconds (relaxation included)
    bool ok = false;                  ///< finished stably
    std::string failure;              ///< why not
    std::vector<double> quantity;     ///< per quantity
    std::vector<double> error;        ///< per quantity, relative (empty when !ok)
};

struct ConvergenceResult {
    std::vector<std::string> quantities;
    std::vector<ConvergenceRun> runs;      ///< in the order of --values
    std::vector<double> reference;         ///< per quantity
    std::vector<std::string> reference_kind;  ///< per quantity: "given", "reference run DIR", "Richardson of the three finest runs", ...
    std::vector<std::optional<double>> order;           ///< per quantity: slope of log error against log h
    std::vector<std::optional<double>> order_in_time;   ///< per quantity: slope of log error against log run time
    std::optional<std::size_t> recommended;             ///< index into runs, with a budget
};

/// Runs the study. Throws SceneError (exit 2) before any run for fewer than two values, a value
/// that is not a number, an unknown or output key (the knob's or a tied one's), a tied factor that
/// is not positive, a scene that refuses a value, a reference run
/// without a complete summary.json; and after the first run for a quantity it does not report.
ConvergenceResult runConvergence(const ConvergenceOptions& options);

/// "KEY=FACTOR" of --with as its key and factor; throws SceneError (exit 2) without "=" or a number.
std::pair<std::string, double> parseTie(const std::string& file, const std::string& text);

}  // namespace rubble::app
