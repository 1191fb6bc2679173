// One pass over a campaign's cases: Table 7 per case, then curves, surface and exceedance (PAPER.md §9-10).
#include "rubble/analysis/campaign_analysis.hpp"

#include "rubble/analysis/fit_error.hpp"

#include <algorithm>
#include <stdexcept>

namespace rubble::analysis {

CampaignAnalysis analyseCampaign(std::span<const ImpactCase> cases, const AnalysisOptions& options) {
    CampaignAnalysis out;
    out.options = options;
    std::array<std::vector<double>, kIntensityMeasureCount> x;
    std::vector<double> V, h, v, weights;
    std::vector<DamageState> states;
    for (const ImpactCase& c : cases) {
        AssessedCase a{c, assessDamage(c, options.range), {}};
        for (std::size_t m = 0; m < kIntensityMeasureCount; ++m) {
            a.intensity[m] = intensity(static_cast<IntensityMeasure>(m), c.v, c.h, c.rho, options.scales);
            x[m].push_back(a.intensity[m]);
        }
        V.push_back(a.damage.vulnerability);
        h.push_back(c.h);
        v.push_back(c.v);
        weights.push_back(c.probability);
        states.push_back(a.damage.state);
        out.cases.push_back(std::move(a));
    }
    if (std::all_of(V.begin(), V.end(), [](double value) { return value == 0.0; }))
        throw FitError("all " + std::to_string(V.size()) +
                       " cases are intact (L1, V = 0): no vulnerability curve, surface or exceedance can be fitted");
    if (options.exceedance.weighting == CaseWeighting::probability &&
        std::all_of(weights.begin(), weights.end(), [](double w) { return w == 0.0; }))
        throw std::invalid_argument("probability weighting: every case has probability 0");

    out.curves = vulnerabilityCurves(x, V, options.curves);

    out.surface.options = options.loess;
    out.surface.grid = options.grid;
    try {
        const LoessSurface surface(h, v, V, options.loess);
        out.surface.values = evaluateOnGrid(surface, options.grid);
        out.surface.loo_rmse = surface.leaveOneOutRmse();
        out.surface.r2 = surface.fittedR2();
    } catch (const FitError& e) {
        out.surface.values.clear();
        out.surface.error = e.what();
    } catch (const std::invalid_argument& e) {
        out.surface.values.clear();
        out.surface.error = e.what();
    }

    for (IntensityMeasure m : kExceedanceMeasures)
        out.exceedance.push_back(exceedanceCurves(m, x[static_cast<std::size_t>(m)], states, weights,
                                                  options.exceedance.width(m), options.exceedance.weighting,
                                                  options.exceedance.position));
    return out;
}

}  // namespace rubble::analysis
