// Exceedance probabilities per damage state (PAPER.md §10, Table 9): P_exceed = 1 - sum of the lower
// states' shares in each interval, and their lognormal fits.
#include "rubble/analysis/exceedance.hpp"

#include "rubble/analysis/fit_error.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rubble::analysis {

double defaultExceedanceWidth(IntensityMeasure m) {
    switch (m) {
        case IntensityMeasure::hv: return 3.0;
        case IntensityMeasure::hv2: return 12.0;
        case IntensityMeasure::fr_h_h0: return 0.1;
        case IntensityMeasure::fr_hv_h0v0: return 0.15;
        default: return 0.0;
    }
}

namespace {

/// First x along the points where p reaches `level`, interpolating linearly between neighbours.
std::optional<double> firstReach(const std::vector<ExceedanceInterval>& intervals, std::size_t k, double level) {
    for (std::size_t i = 0; i < intervals.size(); ++i) {
        if (intervals[i].p[k] < level) continue;
        if (i == 0) return intervals[0].x;
        const ExceedanceInterval &a = intervals[i - 1], &b = intervals[i];
        return a.x + (level - a.p[k]) / (b.p[k] - a.p[k]) * (b.x - a.x);
    }
    return std::nullopt;
}

}  // namespace

ExceedanceCurves exceedanceCurves(IntensityMeasure measure, std::span<const double> x,
                                  std::span<const DamageState> states, std::span<const double> weights, double width,
                                  CaseWeighting weighting, IntervalPosition position) {
    if (x.size() != states.size() || x.size() != weights.size())
        throw std::invalid_argument("exceedanceCurves: x, states and weights differ in length");
    ExceedanceCurves out;
    out.measure = measure;
    out.width = width;
    out.weighting = weighting;
    for (const Interval& in : intervalsOfWidth(x, width)) {
        ExceedanceInterval e;
        e.x_lo = in.lo;
        e.x_hi = in.hi;
        e.cases = in.members.size();
        // Weight per state, then the exceedances as 1 - the cumulative share of the lower states.
        std::array<double, 5> by_state{};
        double sum_x = 0.0;
        for (std::size_t i : in.members) {
            const double w = weighting == CaseWeighting::counts ? 1.0 : weights[i];
            by_state[static_cast<std::size_t>(states[i]) - 1] += w;
            e.weight += w;
            sum_x += x[i];
        }
        e.x = position == IntervalPosition::mean ? sum_x / static_cast<double>(e.cases) : 0.5 * (in.lo + in.hi);
        double below = 0.0;
        for (std::size_t k = 0; k < 4; ++k) {
            below += by_state[k];
            e.p[k] = e.weight > 0.0 ? std::max(0.0, 1.0 - below / e.weight) : 0.0;
        }
        out.intervals.push_back(e);
    }
    for (std::size_t k = 0; k < 4; ++k) {
        StateExceedance& s = out.states[k];
        s.state = kExceededStates[k];
        std::vector<double> reached(x.size()), w(x.size());
        for (std::size_t i = 0; i < x.size(); ++i) {
            reached[i] = states[i] >= s.state ? 1.0 : 0.0;
            w[i] = weighting == CaseWeighting::counts ? 1.0 : weights[i];
        }
        try {
            s.fit = lognormalFit(x, reached, w);
            s.x_at_0_8 = s.fit->curve.intensityAt(0.8);
            double cases = 0.0, mean = 0.0, ss_res = 0.0, ss_tot = 0.0;
            for (const ExceedanceInterval& e : out.intervals) {
                cases += static_cast<double>(e.cases);
                mean += static_cast<double>(e.cases) * e.p[k];
            }
            mean /= cases;
            for (const ExceedanceInterval& e : out.intervals) {
                const double r = s.fit->curve.probability(e.x) - e.p[k];
                ss_res += static_cast<double>(e.cases) * r * r;
                ss_tot += static_cast<double>(e.cases) * (e.p[k] - mean) * (e.p[k] - mean);
            }
            s.r2 = ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : std::nan("");
        } catch (const FitError& error) {
            s.fit_error = error.what();
        }
        s.x_at_0_8_empirical = firstReach(out.intervals, k, 0.8);
    }
    return out;
}

}  // namespace rubble::analysis
