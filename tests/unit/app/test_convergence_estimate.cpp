// The estimates behind `rubble convergence` against exact series: Richardson recovers q0 and p of
// q0 + C h^p for equal and unequal refinement ratios and declines oscillatory or flat data; the
// log-log slope of a power law; the cheapest run within a budget.
#include "rubble/app/convergence_estimate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace rubble::app;

TEST(ConvergenceEstimate, RichardsonRecoversTheLimitAndOrderOfAPowerLaw) {
    const auto x = richardson({0.4, 0.2, 0.1}, {2.0 + 3.0 * 0.16, 2.0 + 3.0 * 0.04, 2.0 + 3.0 * 0.01});
    ASSERT_TRUE(x.has_value());
    EXPECT_NEAR(x->value, 2.0, 1e-12);
    EXPECT_NEAR(x->order, 2.0, 1e-10);
    // Unequal ratios (1.5 and 1.667), given in any order, order 1.5, converging from below.
    const auto q = [](double h) { return 1.0 - 0.5 * std::pow(h, 1.5); };
    const auto y = richardson({0.12, 0.3, 0.2}, {q(0.12), q(0.3), q(0.2)});
    ASSERT_TRUE(y.has_value());
    EXPECT_NEAR(y->value, 1.0, 1e-10);
    EXPECT_NEAR(y->order, 1.5, 1e-8);
}

TEST(ConvergenceEstimate, RichardsonDeclinesOscillatingFlatOrDivergingData) {
    EXPECT_FALSE(richardson({0.4, 0.2, 0.1}, {1.0, 2.0, 1.5}).has_value()) << "oscillatory";
    EXPECT_FALSE(richardson({0.4, 0.2, 0.1}, {1.0, 1.0, 1.0}).has_value()) << "no difference";
    EXPECT_FALSE(richardson({0.4, 0.2, 0.1}, {1.0, 1.1, 1.4}).has_value()) << "differences grow with refinement";
    EXPECT_FALSE(richardson({0.2, 0.2, 0.1}, {1.0, 1.1, 1.2}).has_value()) << "two equal h";
    EXPECT_THROW(richardson({0.4, 0.2}, {1.0, 1.1}), std::invalid_argument);
}

TEST(ConvergenceEstimate, LogLogSlopeOfAPowerLawAndItsDegenerateCases) {
    const auto s = logLogSlope({1.0, 2.0, 4.0, 8.0}, {5.0, 1.25, 0.3125, 0.078125});
    ASSERT_TRUE(s.has_value());
    EXPECT_NEAR(*s, -2.0, 1e-12);
    EXPECT_FALSE(logLogSlope({1.0, 2.0}, {0.0, 1.0}).has_value()) << "a zero error is not on a log scale";
    EXPECT_FALSE(logLogSlope({2.0, 2.0}, {1.0, 3.0}).has_value());
}

TEST(ConvergenceEstimate, CheapestRunWithinTheBudgetOnEveryQuantity) {
    const std::vector<double> cost{1.0, 4.0, 16.0, 2.0};
    const std::vector<std::vector<double>> errors{{0.2, 0.01}, {0.04, 0.03}, {0.001, 0.002}, {}};
    EXPECT_EQ(cheapestWithin(cost, errors, 0.05), std::optional<std::size_t>(1));
    EXPECT_EQ(cheapestWithin(cost, errors, 0.25), std::optional<std::size_t>(0));
    EXPECT_EQ(cheapestWithin(cost, errors, 0.0005), std::nullopt);
    EXPECT_NEAR(relativeError(1.1, 1.0), 0.1, 1e-15);
    EXPECT_DOUBLE_EQ(relativeError(0.25, 0.0), 0.25);
}
