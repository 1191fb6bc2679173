// The whole analysis of a campaign's cases (PAPER.md §9-10): damage states and vulnerability values
// (Table 7), the six Weibull curves (Fig. 11), the LOESS surface (Fig. 12), exceedance curves (Fig. 13).
#pragma once

#include "rubble/analysis/damage_state.hpp"
#include "rubble/analysis/exceedance.hpp"
#include "rubble/analysis/impact_case.hpp"
#include "rubble/analysis/intensity_measures.hpp"
#include "rubble/analysis/loess_surface.hpp"
#include "rubble/analysis/vulnerability_curves.hpp"

#include <array>
#include <span>
#include <string>
#include <vector>

namespace rubble::analysis {

struct ExceedanceOptions {
    /// Interval width per measure (indexed by the enum value); defaults from defaultExceedanceWidth.
    std::array<double, kIntensityMeasureCount> widths = [] {
        std::array<double, kIntensityMeasureCount> w{};
        for (std::size_t i = 0; i < kIntensityMeasureCount; ++i)
            w[i] = defaultExceedanceWidth(static_cast<IntensityMeasure>(i));
        return w;
    }();
    CaseWeighting weighting = CaseWeighting::counts;
    IntervalPosition position = IntervalPosition::mean;
    double width(IntensityMeasure m) const { return widths[static_cast<std::size_t>(m)]; }
};

struct AnalysisOptions {
    SampledRange range;
    ReferenceScales scales;
    CurveOptions curves;
    ExceedanceOptions exceedance;
    LoessOptions loess;
    SurfaceGrid grid;
};

struct AssessedCase {
    ImpactCase input;
    DamageAssessment damage;
    std::array<double, kIntensityMeasureCount> intensity{};  ///< every measure, indexed by the enum value
};

struct SurfaceResult {
    LoessOptions options;
    SurfaceGrid grid;
    std::vector<double> values;  ///< values[j * nh + i] = V(h(i), v(j)); empty if the surface failed
    double loo_rmse = 0.0;
    double r2 = 0.0;
    std::string error;           ///< why the surface could not be computed, if it could not
};

struct CampaignAnalysis {
    AnalysisOptions options;
    std::vector<AssessedCase> cases;         ///< in input order
    std::vector<VulnerabilityCurve> curves;  ///< kCurveMeasures x {limit, suggested}
    std::vector<ExceedanceCurves> exceedance;  ///< kExceedanceMeasures
    SurfaceResult surface;
};

/// Analyses validated cases. Throws FitError when every case is intact (V = 0: no curve can be
/// determined); a curve, exceedance fit or surface that its own data cannot determine is recorded with
/// the reason instead. Throws std::invalid_argument for probability weighting with all P_q = 0.
CampaignAnalysis analyseCampaign(std::span<const ImpactCase> cases, const AnalysisOptions& options = {});

}  // namespace rubble::analysis
