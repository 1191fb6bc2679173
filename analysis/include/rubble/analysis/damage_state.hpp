// Damage state and vulnerability value of one case by Table 7 (PAPER.md §9): the rear column's drift
// ratio picks the interval, the local indicators D_wall and D_column the row; V = f(delta) or 0.66 f(v) + 0.34 f(h).
#pragma once

#include "rubble/analysis/impact_case.hpp"

#include <string_view>

namespace rubble::analysis {

enum class DamageState { L1 = 1, L2, L3, L4, L5 };

/// "L1" .. "L5".
std::string_view stateName(DamageState s);
/// "intact", "slight", "moderate", "heavy", "complete".
std::string_view stateDescription(DamageState s);

/// Table 7's thresholds: drift ratios of the rear column and foot displacements in metres.
struct Table7 {
    static constexpr double drift_slight = 1.0 / 550.0;
    static constexpr double drift_moderate = 1.0 / 100.0;
    static constexpr double drift_heavy = 1.0 / 50.0;
    static constexpr double drift_complete = 1.0 / 30.0;
    static constexpr double d_wall = 0.001;       ///< D_wall threshold of the first interval, m
    static constexpr double d_column_low = 0.01;  ///< D_column threshold of the first two intervals, m
    static constexpr double d_column_high = 0.40; ///< D_column threshold of the third and fourth intervals, m
    static constexpr double weight_v = 0.66;      ///< weights of f(v) and f(h): exponents of v and h in rho v^2 h
    static constexpr double weight_h = 0.34;
};

struct DamageAssessment {
    DamageState state = DamageState::L1;
    double vulnerability = 0.0;  ///< V in [0, 1]
    int table_row = 1;           ///< row of Table 7 (1 .. 10, top to bottom) that applied
};

/// Classifies one case. Conventions (documented in docs/physics.md, "Analysis"): the indicators are taken by magnitude;
/// a value exactly on a threshold belongs to the less damaged side (delta = 1/550 is in the first
/// interval, as Table 7 prints "<= 1/550"; each later interval is (lower, upper]; D_wall = 0.001 or
/// D_column = 0.01 / 0.40 does not exceed its threshold). Where both D_wall and D_column exceed in the
/// first interval, D_column governs (moderate). f(delta) interpolates linearly over the row's drift
/// interval ([0, 1/550] for the first), f(v) over [v_min, v_max], f(h) over [h_min, h_max] of `range`,
/// so the ends of each interval give the ends of the row's vulnerability range.
/// Throws std::domain_error if v or h lies outside `range` (checked at input by validateImpactCase).
DamageAssessment assessDamage(double drift_ratio_rear, double d_wall, double d_column, double v, double h,
                              const SampledRange& range = {});

inline DamageAssessment assessDamage(const ImpactCase& c, const SampledRange& range = {}) {
    return assessDamage(c.drift_ratio_rear, c.d_wall, c.d_column, c.v, c.h, range);
}

}  // namespace rubble::analysis
