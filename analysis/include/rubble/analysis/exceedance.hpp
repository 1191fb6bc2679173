// Exceedance probabilities per damage state over intensity intervals (PAPER.md §10, Table 9, Fig. 13):
// P(DS >= L_k | interval) from counts or assigned probabilities, a lognormal CDF per state, 0.8 thresholds.
#pragma once

#include "rubble/analysis/damage_state.hpp"
#include "rubble/analysis/intensity_measures.hpp"
#include "rubble/analysis/interval_binning.hpp"
#include "rubble/analysis/lognormal_fit.hpp"

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace rubble::analysis {

/// The measures of Fig. 13, in its order.
inline constexpr std::array<IntensityMeasure, 4> kExceedanceMeasures{IntensityMeasure::hv, IntensityMeasure::hv2,
                                                                    IntensityMeasure::fr_h_h0,
                                                                    IntensityMeasure::fr_hv_h0v0};

/// The study's interval widths: h v 3 m^2/s, h v^2 12 m^3/s^2, Fr h/h0 0.1, Fr h v/(h0 v0) 0.15; 0 otherwise.
double defaultExceedanceWidth(IntensityMeasure m);

/// The states whose exceedance is reported: P(DS >= L2) "slight" ... P(DS >= L5) "complete".
inline constexpr std::array<DamageState, 4> kExceededStates{DamageState::L2, DamageState::L3, DamageState::L4,
                                                            DamageState::L5};

enum class CaseWeighting { counts, probability };

struct ExceedanceInterval {
    double x_lo = 0.0, x_hi = 0.0;  ///< [x_lo, x_hi)
    double x = 0.0;                 ///< abscissa: mean x of the cases or the centre
    std::size_t cases = 0;
    double weight = 0.0;            ///< sum of the case weights (= cases for counts)
    std::array<double, 4> p{};      ///< p[k] = P(DS >= kExceededStates[k] | interval)
};

struct StateExceedance {
    DamageState state = DamageState::L2;
    std::optional<LognormalFit> fit;       ///< maximum likelihood over the cases (with their weights)
    std::string fit_error;                 ///< why, when fit is empty
    double r2 = 0.0;                       ///< of the fitted curve against the interval points, weighted by their cases
    std::optional<double> x_at_0_8;        ///< where the fitted curve reaches 0.8
    std::optional<double> x_at_0_8_empirical;  ///< first reach of 0.8 along the interval points (linear)
};

struct ExceedanceCurves {
    IntensityMeasure measure = IntensityMeasure::hv;
    double width = 0.0;
    CaseWeighting weighting = CaseWeighting::counts;
    std::vector<ExceedanceInterval> intervals;
    std::array<StateExceedance, 4> states;
};

/// Exceedance curves of one measure from the cases' intensities x, damage states and weights (the
/// assigned probabilities; ignored for counts). With probability weights an interval's probabilities
/// are weight shares: sum over the interval of w_q [DS_q >= L_k] / sum of w_q. The lognormal curve of
/// each state is fitted to the cases themselves (maximum likelihood, same weights), not to the
/// interval points, so it does not depend on the interval width.
ExceedanceCurves exceedanceCurves(IntensityMeasure measure, std::span<const double> x,
                                  std::span<const DamageState> states, std::span<const double> weights, double width,
                                  CaseWeighting weighting, IntervalPosition position = IntervalPosition::mean);

}  // namespace rubble::analysis
