// Table 7 (PAPER.md §9): drift interval and local indicators -> damage state, and the row's
// interpolation f(delta) or 0.66 f(v) + 0.34 f(h) -> vulnerability value.
#include "rubble/analysis/damage_state.hpp"

#include "rubble/analysis/quote_number.hpp"

#include <cmath>
#include <stdexcept>

namespace rubble::analysis {

std::string_view stateName(DamageState s) {
    switch (s) {
        case DamageState::L1: return "L1";
        case DamageState::L2: return "L2";
        case DamageState::L3: return "L3";
        case DamageState::L4: return "L4";
        case DamageState::L5: return "L5";
    }
    return "?";
}

std::string_view stateDescription(DamageState s) {
    switch (s) {
        case DamageState::L1: return "intact";
        case DamageState::L2: return "slight";
        case DamageState::L3: return "moderate";
        case DamageState::L4: return "heavy";
        case DamageState::L5: return "complete";
    }
    return "?";
}

namespace {

/// lo at t = 0 and hi at t = 1 exactly.
double between(double lo, double hi, double t) { return lo * (1.0 - t) + hi * t; }

/// A row interpolated by f(delta) over the drift interval [d_lo, d_hi].
DamageAssessment byDrift(int row, DamageState state, double v_lo, double v_hi, double delta, double d_lo, double d_hi) {
    return {state, between(v_lo, v_hi, (delta - d_lo) / (d_hi - d_lo)), row};
}

}  // namespace

DamageAssessment assessDamage(double drift_ratio_rear, double d_wall, double d_column, double v, double h,
                              const SampledRange& range) {
    if (!(v >= range.v_min && v <= range.v_max) || !(h >= range.h_min && h <= range.h_max))
        throw std::domain_error("assessDamage: v = " + quoteNumber(v) + " m/s, h = " + quoteNumber(h) +
                                " m outside the sampled range that f(v), f(h) interpolate over");
    const double delta = std::abs(drift_ratio_rear);
    const double dw = std::abs(d_wall);
    const double dc = std::abs(d_column);
    const double t_local = Table7::weight_v * (v - range.v_min) / (range.v_max - range.v_min) +
                           Table7::weight_h * (h - range.h_min) / (range.h_max - range.h_min);
    auto byLocal = [t_local](int row, DamageState state, double v_lo, double v_hi) {
        return DamageAssessment{state, between(v_lo, v_hi, t_local), row};
    };
    if (delta <= Table7::drift_slight) {
        if (dc > Table7::d_column_low) return byLocal(3, DamageState::L3, 0.30, 0.35);
        if (dw > Table7::d_wall) return byDrift(2, DamageState::L2, 0.0, 0.1, delta, 0.0, Table7::drift_slight);
        return {DamageState::L1, 0.0, 1};
    }
    if (delta <= Table7::drift_moderate) {
        if (dc > Table7::d_column_low) return byLocal(5, DamageState::L3, 0.35, 0.40);
        return byDrift(4, DamageState::L2, 0.1, 0.3, delta, Table7::drift_slight, Table7::drift_moderate);
    }
    if (delta <= Table7::drift_heavy) {
        if (dc > Table7::d_column_high) return byLocal(7, DamageState::L4, 0.6, 0.7);
        return byDrift(6, DamageState::L3, 0.4, 0.6, delta, Table7::drift_moderate, Table7::drift_heavy);
    }
    if (delta <= Table7::drift_complete) {
        if (dc > Table7::d_column_high) return byLocal(9, DamageState::L5, 0.8, 0.9);
        return byDrift(8, DamageState::L4, 0.7, 0.8, delta, Table7::drift_heavy, Table7::drift_complete);
    }
    return {DamageState::L5, 1.0, 10};
}

}  // namespace rubble::analysis
