// Marginals: the lognormal from mean and CoV has that mean and CoV (sampling.md §1 values), the
// inverse CDFs round-trip, and impossible parameters are refused.
#include "rubble/sampling/random_vector.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using rubble::sampling::Marginal;

TEST(Marginal, LognormalHasTheRequestedMeanAndCoefficientOfVariation) {
    const Marginal rho = Marginal::lognormalMeanCov("rho", 1800.0, 0.05);
    EXPECT_NEAR(rho.mean(), 1800.0, 1800.0 * 1e-13);
    EXPECT_NEAR(rho.sd() / rho.mean(), 0.05, 1e-13);
    // sigma_ln = sqrt(ln 1.0025), skewness (e^s2 + 2) sqrt(e^s2 - 1), excess kurtosis e^4s2 + 2e^3s2 + 3e^2s2 - 6
    const double s2 = std::log1p(0.0025);
    EXPECT_NEAR(rho.skewness(), (std::exp(s2) + 2.0) * std::sqrt(std::expm1(s2)), 1e-12);
    EXPECT_NEAR(rho.excessKurtosis(), std::exp(4 * s2) + 2 * std::exp(3 * s2) + 3 * std::exp(2 * s2) - 6.0, 1e-12);
    EXPECT_NEAR(rho.skewness(), 0.150125, 1e-6);  // sampling.md §1
    EXPECT_NEAR(rho.excessKurtosis(), 0.040094, 1e-6);
    // Median exp(mu_ln) with mu_ln = ln 1800 - s2 / 2 = 7.494294 (sampling.md §1).
    EXPECT_NEAR(std::log(rho.quantile(0.5)), 7.494294, 1e-6);
}

TEST(Marginal, UniformAndNormalMoments) {
    const Marginal v = Marginal::uniform("v", 1.0, 12.0);
    EXPECT_DOUBLE_EQ(v.mean(), 6.5);
    EXPECT_NEAR(v.sd(), 11.0 / std::sqrt(12.0), 1e-14);
    EXPECT_NEAR(v.excessKurtosis(), -1.2, 1e-14);
    const Marginal z = Marginal::normal("z", 2.0, 3.0);
    EXPECT_DOUBLE_EQ(z.mean(), 2.0);
    EXPECT_DOUBLE_EQ(z.sd(), 3.0);
    EXPECT_NEAR(z.cdf(2.0 + 3.0 * 1.959963984540054), 0.975, 1e-14);
}

TEST(Marginal, InverseCdfsRoundTripTo1e12) {
    for (const Marginal& m : {Marginal::uniform("v", 1.0, 12.0), Marginal::normal("z", -4.0, 0.5),
                              Marginal::lognormalMeanCov("rho", 1800.0, 0.05), Marginal::lognormalMeanCov("w", 3.0, 1.5)}) {
        for (double u = 1e-6; u < 1.0; u += 0.0137) {
            EXPECT_NEAR(m.cdf(m.quantile(u)), u, 1e-12) << m.describe() << " at u = " << u;
            const double x = m.quantile(u);
            EXPECT_NEAR(m.quantile(m.cdf(x)), x, 1e-12 * std::max(1.0, std::abs(x))) << m.describe();
        }
    }
}

TEST(Marginal, CdfAndPdfOutsideTheSupport) {
    const Marginal v = Marginal::uniform("v", 1.0, 12.0);
    EXPECT_EQ(v.cdf(0.5), 0.0);
    EXPECT_EQ(v.cdf(13.0), 1.0);
    EXPECT_EQ(v.pdf(13.0), 0.0);
    EXPECT_EQ(v.quantile(0.0), 1.0);
    EXPECT_EQ(v.quantile(1.0), 12.0);
    const Marginal rho = Marginal::lognormalMeanCov("rho", 1800.0, 0.05);
    EXPECT_EQ(rho.cdf(-1.0), 0.0);
    EXPECT_EQ(rho.pdf(-1.0), 0.0);
}

TEST(Marginal, RefusesImpossibleParameters) {
    EXPECT_THROW(Marginal::uniform("v", 12.0, 12.0), std::invalid_argument);
    EXPECT_THROW(Marginal::uniform("v", 12.0, 1.0), std::invalid_argument);
    EXPECT_THROW(Marginal::normal("z", 0.0, 0.0), std::invalid_argument);
    EXPECT_THROW(Marginal::lognormalMeanCov("rho", 1800.0, 0.0), std::invalid_argument);
    EXPECT_THROW(Marginal::lognormalMeanCov("rho", 1800.0, -0.05), std::invalid_argument);
    EXPECT_THROW(Marginal::lognormalMeanCov("rho", -1800.0, 0.05), std::invalid_argument);
    try {
        Marginal::lognormalMeanCov("rho", 1800.0, 0.0);
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("CoV"), std::string::npos) << e.what();
    }
}
