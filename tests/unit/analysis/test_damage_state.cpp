// Table 7 (PAPER.md §9): every row, the points on each threshold (the documented convention: a value
// on a threshold belongs to the less damaged side), and the interval ends giving the range ends.
#include "rubble/analysis/damage_state.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace {

using rubble::analysis::assessDamage;
using rubble::analysis::DamageState;
using rubble::analysis::Table7;

/// f(delta): linear over the drift interval [d_lo, d_hi] from V_lo to V_hi (Table 7).
double byDrift(double delta, double d_lo, double d_hi, double V_lo, double V_hi) {
    return V_lo + (V_hi - V_lo) * (delta - d_lo) / (d_hi - d_lo);
}
/// 0.66 f(v) + 0.34 f(h), f(v) over v in [1, 12], f(h) over h in [1, 5.9] (Table 7 with PAPER.md's note).
double byLocal(double v, double h, double V_lo, double V_hi) {
    return 0.66 * (V_lo + (V_hi - V_lo) * (v - 1.0) / 11.0) + 0.34 * (V_lo + (V_hi - V_lo) * (h - 1.0) / 4.9);
}

struct Row {
    int row;
    double delta, d_wall, d_column;
    DamageState state;
    double expected;
};

TEST(DamageState, EveryRowOfTable7) {
    const double v = 7.3, h = 2.2;
    const Row rows[] = {
        {1, 1.0e-3, 5e-4, 5e-3, DamageState::L1, 0.0},
        {2, 1.0e-3, 2e-3, 5e-3, DamageState::L2, byDrift(1.0e-3, 0.0, 1.0 / 550, 0.0, 0.1)},
        {3, 1.0e-3, 5e-4, 0.05, DamageState::L3, byLocal(v, h, 0.30, 0.35)},
        {4, 5.0e-3, 2e-3, 5e-3, DamageState::L2, byDrift(5.0e-3, 1.0 / 550, 1.0 / 100, 0.1, 0.3)},
        {5, 5.0e-3, 2e-3, 0.05, DamageState::L3, byLocal(v, h, 0.35, 0.40)},
        {6, 0.015, 2e-3, 0.20, DamageState::L3, byDrift(0.015, 1.0 / 100, 1.0 / 50, 0.4, 0.6)},
        {7, 0.015, 2e-3, 0.50, DamageState::L4, byLocal(v, h, 0.6, 0.7)},
        {8, 0.025, 2e-3, 0.20, DamageState::L4, byDrift(0.025, 1.0 / 50, 1.0 / 30, 0.7, 0.8)},
        {9, 0.025, 2e-3, 0.50, DamageState::L5, byLocal(v, h, 0.8, 0.9)},
        {10, 0.05, 2e-3, 0.50, DamageState::L5, 1.0},
    };
    for (const Row& r : rows) {
        const auto d = assessDamage(r.delta, r.d_wall, r.d_column, v, h);
        EXPECT_EQ(d.table_row, r.row);
        EXPECT_EQ(d.state, r.state) << "row " << r.row;
        EXPECT_NEAR(d.vulnerability, r.expected, 1e-15) << "row " << r.row;
    }
}

TEST(DamageState, DriftOnAThresholdBelongsToTheLessDamagedInterval) {
    const double v = 5.0, h = 3.0;
    // delta = 1/550 is in the first interval ("<= 1/550"): intact with small local indicators.
    EXPECT_EQ(assessDamage(Table7::drift_slight, 5e-4, 5e-3, v, h).table_row, 1);
    EXPECT_EQ(assessDamage(std::nextafter(Table7::drift_slight, 1.0), 5e-4, 5e-3, v, h).table_row, 4);
    // Each later interval is (lower, upper].
    EXPECT_EQ(assessDamage(Table7::drift_moderate, 0.0, 5e-3, v, h).table_row, 4);
    EXPECT_EQ(assessDamage(std::nextafter(Table7::drift_moderate, 1.0), 0.0, 5e-3, v, h).table_row, 6);
    EXPECT_EQ(assessDamage(Table7::drift_heavy, 0.0, 5e-3, v, h).table_row, 6);
    EXPECT_EQ(assessDamage(std::nextafter(Table7::drift_heavy, 1.0), 0.0, 5e-3, v, h).table_row, 8);
    EXPECT_EQ(assessDamage(Table7::drift_complete, 0.0, 5e-3, v, h).table_row, 8);
    EXPECT_EQ(assessDamage(Table7::drift_complete, 0.0, 5e-3, v, h).state, DamageState::L4);
    EXPECT_EQ(assessDamage(std::nextafter(Table7::drift_complete, 1.0), 0.0, 5e-3, v, h).table_row, 10);
}

TEST(DamageState, LocalIndicatorOnAThresholdDoesNotExceedIt) {
    const double v = 5.0, h = 3.0, small = 1e-3;
    // D_wall = 0.001 m in the first interval: still intact; just above: slight.
    EXPECT_EQ(assessDamage(small, Table7::d_wall, 0.0, v, h).state, DamageState::L1);
    EXPECT_EQ(assessDamage(small, std::nextafter(Table7::d_wall, 1.0), 0.0, v, h).state, DamageState::L2);
    // D_column = 0.01 m in the first two intervals.
    EXPECT_EQ(assessDamage(small, 0.0, Table7::d_column_low, v, h).table_row, 1);
    EXPECT_EQ(assessDamage(small, 0.0, std::nextafter(Table7::d_column_low, 1.0), v, h).table_row, 3);
    EXPECT_EQ(assessDamage(5e-3, 0.0, Table7::d_column_low, v, h).table_row, 4);
    EXPECT_EQ(assessDamage(5e-3, 0.0, std::nextafter(Table7::d_column_low, 1.0), v, h).table_row, 5);
    // D_column = 0.40 m in the third and fourth.
    EXPECT_EQ(assessDamage(0.015, 0.0, Table7::d_column_high, v, h).table_row, 6);
    EXPECT_EQ(assessDamage(0.015, 0.0, std::nextafter(Table7::d_column_high, 1.0), v, h).table_row, 7);
    EXPECT_EQ(assessDamage(0.025, 0.0, Table7::d_column_high, v, h).table_row, 8);
    EXPECT_EQ(assessDamage(0.025, 0.0, std::nextafter(Table7::d_column_high, 1.0), v, h).table_row, 9);
}

TEST(DamageState, ColumnGovernsTheWallInTheFirstInterval) {
    const auto d = assessDamage(1e-3, 0.005, 0.05, 5.0, 3.0);  // both local indicators exceed
    EXPECT_EQ(d.state, DamageState::L3);
    EXPECT_EQ(d.table_row, 3);
}

TEST(DamageState, IndicatorsAreTakenByMagnitude) {
    const auto positive = assessDamage(0.025, 0.002, 0.5, 6.0, 4.0);
    const auto negative = assessDamage(-0.025, -0.002, -0.5, 6.0, 4.0);
    EXPECT_EQ(negative.state, positive.state);
    EXPECT_EQ(negative.vulnerability, positive.vulnerability);
}

TEST(DamageState, DriftInterpolationGivesTheRangeEndsAtTheIntervalEnds) {
    const double v = 6.0, h = 3.0;
    // Upper ends are in their interval: exactly the upper range value.
    EXPECT_EQ(assessDamage(Table7::drift_slight, 0.002, 0.0, v, h).vulnerability, 0.1);
    EXPECT_EQ(assessDamage(Table7::drift_moderate, 0.0, 0.0, v, h).vulnerability, 0.3);
    EXPECT_EQ(assessDamage(Table7::drift_heavy, 0.0, 0.0, v, h).vulnerability, 0.6);
    EXPECT_EQ(assessDamage(Table7::drift_complete, 0.0, 0.0, v, h).vulnerability, 0.8);
    // Lower ends: delta = 0 in the first interval, and the limit from above for the others.
    EXPECT_EQ(assessDamage(0.0, 0.002, 0.0, v, h).vulnerability, 0.0);
    EXPECT_NEAR(assessDamage(std::nextafter(Table7::drift_slight, 1.0), 0.0, 0.0, v, h).vulnerability, 0.1, 1e-13);
    EXPECT_NEAR(assessDamage(std::nextafter(Table7::drift_moderate, 1.0), 0.0, 0.0, v, h).vulnerability, 0.4, 1e-13);
    EXPECT_NEAR(assessDamage(std::nextafter(Table7::drift_heavy, 1.0), 0.0, 0.0, v, h).vulnerability, 0.7, 1e-13);
}

TEST(DamageState, LocalInterpolationGivesTheRangeEndsAtTheSampledRangeEnds) {
    struct Local {
        double delta, d_column, V_lo, V_hi;
    };
    const Local rows[] = {{1e-3, 0.05, 0.30, 0.35}, {5e-3, 0.05, 0.35, 0.40}, {0.015, 0.5, 0.6, 0.7}, {0.025, 0.5, 0.8, 0.9}};
    for (const Local& r : rows) {
        EXPECT_EQ(assessDamage(r.delta, 0.0, r.d_column, 1.0, 1.0).vulnerability, r.V_lo);
        EXPECT_EQ(assessDamage(r.delta, 0.0, r.d_column, 12.0, 5.9).vulnerability, r.V_hi);
        // v alone at its top carries 0.66 of the range, h alone 0.34.
        EXPECT_NEAR(assessDamage(r.delta, 0.0, r.d_column, 12.0, 1.0).vulnerability, r.V_lo + 0.66 * (r.V_hi - r.V_lo), 1e-15);
        EXPECT_NEAR(assessDamage(r.delta, 0.0, r.d_column, 1.0, 5.9).vulnerability, r.V_lo + 0.34 * (r.V_hi - r.V_lo), 1e-15);
    }
}

TEST(DamageState, VulnerabilityNeverFallsAsTheDriftGrows) {
    // With fixed local indicators, sweeping delta walks down Table 7's rows: V and the state never drop.
    for (const double d_column : {0.005, 0.2, 0.6}) {
        double last_V = -1.0;
        int last_state = 0;
        for (int i = 0; i <= 5000; ++i) {
            const double delta = 0.05 * i / 5000.0;
            const auto d = assessDamage(delta, 0.002, d_column, 8.0, 4.0);
            EXPECT_GE(d.vulnerability, last_V) << "delta " << delta << ", D_column " << d_column;
            EXPECT_GE(static_cast<int>(d.state), last_state);
            EXPECT_GE(d.vulnerability, 0.0);
            EXPECT_LE(d.vulnerability, 1.0);
            last_V = d.vulnerability;
            last_state = static_cast<int>(d.state);
        }
    }
}

TEST(DamageState, SpeedOrHeightOutsideTheSampledRangeIsADomainError) {
    EXPECT_THROW(assessDamage(0.025, 0.0, 0.5, 12.5, 3.0), std::domain_error);
    EXPECT_THROW(assessDamage(0.025, 0.0, 0.5, 5.0, 0.9), std::domain_error);
}

}  // namespace
