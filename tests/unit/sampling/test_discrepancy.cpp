// D_GF of hand-made weighted sets against hand-computed values: both one-sided limits of the
// weighted empirical CDF count, ties merge into one jump, the largest dimension wins.
#include "rubble/sampling/discrepancy.hpp"

#include <gtest/gtest.h>

using namespace rubble::sampling;

namespace {
const RandomVector kUnit{Marginal::uniform("u", 0.0, 1.0)};

PointMatrix column(std::initializer_list<double> v) {
    PointMatrix m(static_cast<Eigen::Index>(v.size()), 1);
    Eigen::Index q = 0;
    for (double x : v) m(q++, 0) = x;
    return m;
}
Eigen::VectorXd weights(std::initializer_list<double> v) {
    Eigen::VectorXd p(static_cast<Eigen::Index>(v.size()));
    Eigen::Index q = 0;
    for (double x : v) p(q++) = x;
    return p;
}
}  // namespace

TEST(GfDiscrepancy, TwoMidpointsOfTheUnitInterval) {
    // F_emp jumps 0 -> 1/2 at 1/4 and 1/2 -> 1 at 3/4: |F - F_emp| = 1/4 at both limits of both jumps.
    EXPECT_DOUBLE_EQ(gfDiscrepancy(column({0.25, 0.75}), weights({0.5, 0.5}), kUnit).d_gf, 0.25);
}

TEST(GfDiscrepancy, RightLimitGovernsWhenTheWeightAboveIsLarge) {
    // At 0.5 the right limit is 1 against F = 0.5: D = 0.5 (the left limits alone give 0.2).
    EXPECT_DOUBLE_EQ(gfDiscrepancy(column({0.2, 0.5}), weights({0.3, 0.7}), kUnit).d_gf, 0.5);
}

TEST(GfDiscrepancy, LeftLimitGovernsWhenTheFirstJumpComesLate) {
    // At 0.5 the left limit is 0 against F = 0.5: D = 0.5 (the right limits alone give 0.2).
    EXPECT_DOUBLE_EQ(gfDiscrepancy(column({0.5, 0.8}), weights({0.5, 0.5}), kUnit).d_gf, 0.5);
}

TEST(GfDiscrepancy, TiedCoordinatesMakeOneJump) {
    // Three points at 0.3: F_emp jumps 0 -> 1 there, so D = max(0.3, 0.7).
    EXPECT_DOUBLE_EQ(gfDiscrepancy(column({0.3, 0.3, 0.3}), weights({0.2, 0.3, 0.5}), kUnit).d_gf, 0.7);
    // Ties among others: jumps 0.5 at 0.4 and 0.5 at 0.9 -> max(|0.4 - 0|, |0.5 - 0.4|, |0.9 - 0.5|, |1 - 0.9|).
    EXPECT_NEAR(gfDiscrepancy(column({0.4, 0.9, 0.4}), weights({0.2, 0.5, 0.3}), kUnit).d_gf, 0.4, 1e-15);
}

TEST(GfDiscrepancy, WeightsShortOfOneLeaveATailGap) {
    // Total weight 0.1: every limit at the points is within 0.05 of F, but beyond the last point
    // F -> 1 while F_emp stays at 0.1.
    EXPECT_NEAR(gfDiscrepancy(column({0.05, 0.1}), weights({0.05, 0.05}), kUnit).d_gf, 0.9, 1e-15);
}

TEST(GfDiscrepancy, LargestDimensionWins) {
    const RandomVector x{Marginal::uniform("a", 0.0, 1.0), Marginal::uniform("b", 0.0, 2.0)};
    PointMatrix theta(2, 2);
    theta << 0.25, 0.2, 0.75, 1.0;  // b ~ U(0, 2): F = 0.1 and 0.5 at the points
    const Discrepancy d = gfDiscrepancy(theta, weights({0.5, 0.5}), x);
    ASSERT_EQ(d.per_dimension.size(), 2u);
    EXPECT_DOUBLE_EQ(d.per_dimension[0], 0.25);
    EXPECT_DOUBLE_EQ(d.per_dimension[1], 0.5);  // at b = 1: right limit 1 against F = 0.5
    EXPECT_DOUBLE_EQ(d.d_gf, 0.5);
}

TEST(MomentErrors, SymmetricSetOfAUniformHasExactMeanAndKnownSpread) {
    // Points 0 and 1 with 1/2 each: mean 1/2 (exact), sd 1/2 against 1/sqrt(12), skewness 0,
    // kurtosis 1 (excess -2) against excess -1.2.
    const auto e = momentErrors(column({0.0, 1.0}), weights({0.5, 0.5}), kUnit);
    ASSERT_EQ(e.size(), 1u);
    EXPECT_DOUBLE_EQ(e[0].mean, 0.0);
    EXPECT_NEAR(e[0].sd, 0.5 * std::sqrt(12.0) - 1.0, 1e-15);
    EXPECT_NEAR(e[0].skewness, 0.0, 1e-15);
    EXPECT_NEAR(e[0].excess_kurtosis, -2.0 + 1.2, 1e-14);
    EXPECT_NEAR(e[0].largest(), 0.8, 1e-14);
}
