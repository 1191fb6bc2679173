// report.md (issue "Analysis", item 7): Table 8/9 comparison and the consistency check of the published
// Weibull pairs (reference/sampling.md §6).
#include "rubble/analysis/campaign_report.hpp"

#include "rubble/analysis/published_values.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace rubble::analysis {

namespace {

std::string format(const char* spec, double x) {
    if (!std::isfinite(x)) return "—";
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, spec, x);
    return buffer;
}

std::string optionalNumber(const std::optional<double>& x, const char* spec = "%.4g") {
    return x ? format(spec, *x) : std::string("—");
}

std::string weightingName(CaseWeighting w) { return w == CaseWeighting::counts ? "counts" : "assigned probabilities"; }

void writeCases(std::ostringstream& out, const CampaignAnalysis& analysis, const std::string& input) {
    std::array<int, 5> count{};
    for (const AssessedCase& c : analysis.cases) ++count[static_cast<std::size_t>(c.damage.state) - 1];
    out << "Input: `" << input << "`, " << analysis.cases.size() << " cases. Damage states (Table 7): ";
    for (std::size_t k = 0; k < 5; ++k) {
        const auto s = static_cast<DamageState>(k + 1);
        out << (k ? ", " : "") << stateName(s) << " " << stateDescription(s) << " " << count[k];
    }
    out << ".\n\n";
}

void writeCurves(std::ostringstream& out, const CampaignAnalysis& analysis) {
    out << "## Vulnerability curves V = 1 - exp(a x^b) (Fig. 11, Table 8)\n\n"
           "Limit curve: the case with the largest V in each interval; suggested curve: the mean V at the "
           "interval's "
        << (analysis.options.curves.suggested_position == IntervalPosition::mean ? "mean x" : "centre")
        << ". rho v^2 is in kPa (the only unit in which the published threshold 34.60 follows from its a, b).\n\n"
           "| x | curve | width | points | a | b | R^2 | x(V=0.8) | published a | published b | published R^2 | "
           "published x(0.8) |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    bool extrapolated_any = false;
    for (const VulnerabilityCurve& c : analysis.curves) {
        const auto p = publishedCurve(c.measure, c.kind);
        out << "| " << measureLabel(c.measure) << " | " << curveKindName(c.kind) << " | " << format("%g", c.width)
            << " | " << c.points.size() << " | ";
        double x_data = 0.0;
        for (const AssessedCase& a : analysis.cases) x_data = std::max(x_data, a.intensity[static_cast<std::size_t>(c.measure)]);
        const bool extrapolated = c.fit && c.fit->curve.intensityAt(0.8) > x_data;
        extrapolated_any = extrapolated_any || extrapolated;
        if (c.fit)
            out << format("%.3e", c.fit->curve.a) << " | " << format("%.3f", c.fit->curve.b) << " | "
                << format("%.2f %%", 100.0 * c.fit->r2) << " | " << format("%.4g", c.fit->curve.intensityAt(0.8))
                << (extrapolated ? " *" : "");
        else
            out << "not fitted | — | — | —";
        out << " | " << format("%.3g", p->a) << " | " << format("%.2f", p->b) << " | " << format("%.2f %%", 100.0 * p->r2)
            << " | " << format(p->x_decimals == 1 ? "%.1f" : "%.2f", p->x_at_0_8) << " |\n";
    }
    if (extrapolated_any) out << "\n\\* beyond the largest intensity of the cases: an extrapolation of the curve.\n";
    for (const VulnerabilityCurve& c : analysis.curves)
        if (!c.fit) out << "\n- " << measureName(c.measure) << " " << curveKindName(c.kind) << ": " << c.fit_error;
    out << "\n";
}

void writePublishedCheck(std::ostringstream& out) {
    out << "## Are the published pairs consistent? (reference/sampling.md §6)\n\n"
           "x(0.8) = (ln 0.2 / a)^(1/b) from each printed (a, b), and the range it spans over their rounding "
           "intervals (a to 3 significant figures, b to 2 decimals):\n\n"
           "| x | curve | a | b | x(0.8) from a, b | range | printed | verdict |\n|---|---|---|---|---|---|---|---|\n";
    for (const PublishedCurve& p : kPublishedCurves) {
        const CurveConsistency c = checkPublishedCurve(p);
        out << "| " << measureLabel(p.measure) << " | " << curveKindName(p.kind) << " | " << format("%.3g", p.a) << " | "
            << format("%.2f", p.b) << " | " << format("%.4g", c.computed) << " | " << format("%.4g", c.lo) << " – "
            << format("%.4g", c.hi) << " | " << format(p.x_decimals == 1 ? "%.1f" : "%.2f", p.x_at_0_8) << " | "
            << (c.consistent ? "consistent" : "**INCONSISTENT**") << " |\n";
    }
    out << "\n";
    for (const PublishedCurve& p : kPublishedCurves) {
        const CurveConsistency c = checkPublishedCurve(p);
        if (c.consistent) continue;
        out << "**Flag:** the published " << curveKindName(p.kind) << " pair for " << measureLabel(p.measure)
            << " (a = " << format("%.3g", p.a) << ", b = " << format("%.2f", p.b) << ") gives x(0.8) = "
            << format("%.4g", c.computed) << ", outside " << format("%.4g", c.lo) << " – " << format("%.4g", c.hi)
            << ", but the paper prints " << format(p.x_decimals == 1 ? "%.1f" : "%.2f", p.x_at_0_8)
            << ": a digit of a, b or the threshold is garbled in print.\n";
    }
    const auto h_lim = publishedCurve(IntensityMeasure::h, CurveKind::limit);
    const auto v_lim = publishedCurve(IntensityMeasure::v, CurveKind::limit);
    const auto h_sug = publishedCurve(IntensityMeasure::h, CurveKind::suggested);
    const auto v_sug = publishedCurve(IntensityMeasure::v, CurveKind::suggested);
    const auto hv_lim = publishedCurve(IntensityMeasure::hv, CurveKind::limit);
    const auto hv_sug = publishedCurve(IntensityMeasure::hv, CurveKind::suggested);
    out << "Cross-check of the h v row: the h and v thresholds multiply to "
        << format("%.3g", h_lim->x_at_0_8 * v_lim->x_at_0_8) << " (limit) and "
        << format("%.3g", h_sug->x_at_0_8 * v_sug->x_at_0_8) << " (suggested) m^2/s, while the printed h v thresholds are "
        << format("%.1f", hv_lim->x_at_0_8) << " (limit) and " << format("%.2f", hv_sug->x_at_0_8)
        << " (suggested), nearly equal; for every other measure the limit threshold is well below the suggested one. "
           "Treat the published h v curves as unreliable.\n\n";
}

void writeSurface(std::ostringstream& out, const CampaignAnalysis& analysis) {
    const SurfaceResult& s = analysis.surface;
    out << "## Vulnerability surface V(h, v) (Fig. 12)\n\nLOESS, tricube weights, degree " << s.options.degree
        << ", span " << format("%g", s.options.span) << ", predictors normalised: "
        << normalisationName(s.options.normalisation) << "; grid " << s.grid.nh << " x " << s.grid.nv << " over h "
        << format("%g", s.grid.h_min) << "–" << format("%g", s.grid.h_max) << " m, v " << format("%g", s.grid.v_min)
        << "–" << format("%g", s.grid.v_max) << " m/s.\n\n";
    if (s.values.empty())
        out << "Not computed: " << s.error << "\n\n";
    else
        out << "Fitted R^2 " << format("%.4f", s.r2) << ", leave-one-out RMS error " << format("%.4f", s.loo_rmse)
            << " (in V).\n\n";
}

void writeExceedance(std::ostringstream& out, const CampaignAnalysis& analysis) {
    out << "## Exceedance probabilities (Fig. 13, Table 9)\n\nP(DS >= state) per interval from "
        << weightingName(analysis.options.exceedance.weighting)
        << "; lognormal CDF fitted to the cases by maximum likelihood (probit on ln x, same weights). Where it "
           "reaches 0.8, and where the interval points first do (linearly between them):\n\n"
           "| x | width | state | x(0.8) fitted | x(0.8) along the intervals | published |\n|---|---|---|---|---|---|\n";
    for (const ExceedanceCurves& e : analysis.exceedance)
        for (const StateExceedance& s : e.states)
            out << "| " << measureLabel(e.measure) << " | " << format("%g", e.width) << " | >= " << stateName(s.state)
                << " " << stateDescription(s.state) << " | " << optionalNumber(s.x_at_0_8) << " | "
                << optionalNumber(s.x_at_0_8_empirical) << " | "
                << optionalNumber(publishedExceedance(e.measure, s.state), "%g") << " |\n";
    out << "\n";
}

}  // namespace

std::string campaignReport(const CampaignAnalysis& analysis, const std::string& input,
                           const std::vector<std::string>& notes) {
    std::ostringstream out;
    out << "# rubble analyze: vulnerability report\n\n";
    for (const std::string& note : notes) out << "> " << note << "\n";
    if (!notes.empty()) out << "\n";
    writeCases(out, analysis, input);
    writeCurves(out, analysis);
    writePublishedCheck(out);
    writeSurface(out, analysis);
    writeExceedance(out, analysis);
    out << "## Conventions\n\nTable 7 (PAPER.md §9): indicators by magnitude; a value exactly on a threshold "
           "belongs to the less damaged side (delta <= 1/550 as printed, then (lower, upper] intervals; D_wall = "
           "0.001 m, D_column = 0.01 m or 0.40 m do not exceed); in the first interval D_column > 0.01 m governs "
           "over D_wall. f(v) over v in [1, 12] m/s, f(h) over h in [1, 5.9] m, V = 0.66 f(v) + 0.34 f(h). "
           "Intervals are [k w, (k + 1) w).\n";
    return out.str();
}

}  // namespace rubble::analysis
