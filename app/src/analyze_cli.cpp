// `rubble analyze RESULTS [--out DIR]` (issue "Analysis"): Table 7 states and vulnerability values,
// Weibull curves, LOESS surface, exceedance curves, report.md and the Fig. 11-13 plots of a campaign.
#include "rubble/analysis/campaign_analysis.hpp"
#include "rubble/analysis/quote_number.hpp"
#include "rubble/analysis/fit_error.hpp"
#include "rubble/app/analyze_input.hpp"
#include "rubble/app/analyze_output.hpp"
#include "rubble/app/plot_script.hpp"
#include "rubble/app/scene_error.hpp"
#include "rubble/app/subcommand.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iostream>
#include <memory>

namespace rubble::app {

namespace {

namespace fs = std::filesystem;
using namespace rubble::analysis;

struct AnalyzeArguments {
    std::string results;
    std::string out;
    bool quiet = false;
    bool no_plots = false;
    std::string weights = "counts";
    std::string interval_x = "mean";
    std::vector<std::string> curve_widths;
    std::vector<std::string> exceedance_widths;
    double loess_span = LoessOptions{}.span;
    int loess_degree = LoessOptions{}.degree;
    std::string loess_normalise = std::string(normalisationName(LoessOptions{}.normalisation));
};

/// Applies "MEASURE=WIDTH" settings to `widths`, for the measures in `allowed`.
template <std::size_t N>
void applyWidths(const std::vector<std::string>& settings, const char* option,
                 const std::array<IntensityMeasure, N>& allowed, std::array<double, kIntensityMeasureCount>& widths) {
    for (const std::string& s : settings) {
        const std::size_t eq = s.find('=');
        std::string names;
        for (IntensityMeasure m : allowed) names += (names.empty() ? "" : ", ") + std::string(measureName(m));
        const auto m = measureFromName(s.substr(0, eq));
        if (eq == std::string::npos || !m || std::find(allowed.begin(), allowed.end(), *m) == allowed.end())
            throw SceneError(std::string(option) + " " + s + ": expected MEASURE=WIDTH with MEASURE one of " + names);
        double width = 0.0;
        const char* begin = s.data() + eq + 1;
        const auto [end, error] = std::from_chars(begin, s.data() + s.size(), width);
        if (error != std::errc() || end != s.data() + s.size() || !(width > 0.0) || !std::isfinite(width))
            throw SceneError(std::string(option) + " " + s + ": the width must be a positive number");
        widths[static_cast<std::size_t>(*m)] = width;
    }
}

AnalysisOptions analysisOptions(const AnalyzeArguments& a, bool has_probability, const std::string& input) {
    AnalysisOptions o;
    applyWidths(a.curve_widths, "--curve-width", kCurveMeasures, o.curves.widths);
    applyWidths(a.exceedance_widths, "--exceedance-width", kExceedanceMeasures, o.exceedance.widths);
    const IntervalPosition position = a.interval_x == "mean" ? IntervalPosition::mean : IntervalPosition::centre;
    o.curves.suggested_position = position;
    o.exceedance.position = position;
    o.exceedance.weighting = a.weights == "probability" ? CaseWeighting::probability : CaseWeighting::counts;
    if (o.exceedance.weighting == CaseWeighting::probability && !has_probability)
        throw SceneError(input + ": --weights probability: the input has no probability column (sample.probability)");
    o.loess.span = a.loess_span;
    o.loess.degree = a.loess_degree;
    o.loess.normalisation = *normalisationFromName(a.loess_normalise);
    return o;
}

/// A span too small for the degree with this many cases is an option error, refused before the analysis
/// (with too few cases for any span, the surface is skipped and the report says why).
void checkLoessSpan(const LoessOptions& loess, std::size_t cases) {
    const double minimum = loessMinimumSpan(loess.degree, cases);
    if (std::isfinite(minimum) && loess.span < minimum)
        throw SceneError("--loess-span " + quoteNumber(loess.span) + ": with " + std::to_string(cases) +
                         " cases, degree " + std::to_string(loess.degree) + " needs span >= " + quoteNumber(minimum));
}

int analyzeCommand(const AnalyzeArguments& a) {
    const AnalyzeInput input = loadAnalyzeInput(a.results);
    const AnalysisOptions options = analysisOptions(a, input.has_probability, a.results);
    checkLoessSpan(options.loess, input.cases.size());
    CampaignAnalysis analysis;
    try {
        analysis = analyseCampaign(input.cases, options);
    } catch (const FitError& e) {
        throw SceneError(a.results + ": " + e.what());
    }
    const fs::path out = a.out.empty() ? input.default_out : fs::path(a.out);
    writeAnalysisFiles(out, analysis, {a.results, input.notes});
    if (!a.no_plots) {
        if (showProgress(a.quiet)) std::cout << "rubble analyze: plotting Fig. 11-13 ...\n" << std::flush;
        runPlotScript("plot_analysis.py", {out.string()});
    }
    if (!a.quiet) {
        std::array<int, 5> count{};
        for (const AssessedCase& c : analysis.cases) ++count[static_cast<std::size_t>(c.damage.state) - 1];
        int fitted = 0;
        for (const VulnerabilityCurve& c : analysis.curves) fitted += c.fit ? 1 : 0;
        std::cout << "rubble analyze: " << analysis.cases.size() << " cases (L1 " << count[0] << ", L2 " << count[1]
                  << ", L3 " << count[2] << ", L4 " << count[3] << ", L5 " << count[4] << "), " << fitted << " of "
                  << analysis.curves.size() << " curves fitted";
        if (!analysis.surface.values.empty())
            std::cout << ", surface leave-one-out RMS " << analysis.surface.loo_rmse;
        std::cout << " -> " << out.string() << "\n";
    }
    return 0;
}

}  // namespace

Subcommand addAnalyzeCommand(CLI::App& app) {
    auto a = std::make_shared<AnalyzeArguments>();
    CLI::App* cli = app.add_subcommand("analyze", "damage states, vulnerability curves, surface, exceedance and plots from run results");
    cli->add_option("results", a->results, "results directory (RESULTS/*/summary.json, RESULTS/runs/*/summary.json) or a CSV "
                                           "with v,h,rho,drift_ratio_rear,d_wall,d_column[,probability]")
        ->required();
    cli->add_option("-o,--out", a->out, "output directory (default: RESULTS/analysis, or 'analysis' beside the CSV)");
    cli->add_option("--weights", a->weights, "exceedance probabilities from case counts or assigned probabilities")
        ->check(CLI::IsMember({"counts", "probability"}))
        ->capture_default_str();
    cli->add_option("--curve-width", a->curve_widths,
                    "interval width of a vulnerability curve, MEASURE=WIDTH (repeatable; defaults h=0.5 v=1 hv=5 hv2=50 "
                    "rhov2=20 h_h0=0.1)");
    cli->add_option("--exceedance-width", a->exceedance_widths,
                    "interval width of an exceedance curve, MEASURE=WIDTH (repeatable; defaults hv=3 hv2=12 fr_h_h0=0.1 "
                    "fr_hv_h0v0=0.15)");
    cli->add_option("--interval-x", a->interval_x, "where an interval's point sits: mean x of its cases or its centre")
        ->check(CLI::IsMember({"mean", "centre"}))
        ->capture_default_str();
    cli->add_option("--loess-span", a->loess_span, "LOESS span: fraction of the cases in each neighbourhood")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cli->add_option("--loess-degree", a->loess_degree, "LOESS local polynomial degree")
        ->check(CLI::IsMember({1, 2}))
        ->capture_default_str();
    cli->add_option("--loess-normalise", a->loess_normalise, "scaling of (h, v) before distances")
        ->check(CLI::IsMember({"std", "range", "none"}))
        ->capture_default_str();
    addNoPlotsFlag(cli, a->no_plots, "skip the PNG figures");
    cli->add_flag("-q,--quiet", a->quiet, "print nothing on success");
    return {cli, [a] { return analyzeCommand(*a); }};
}

}  // namespace rubble::app
