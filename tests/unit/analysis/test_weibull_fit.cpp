// Weibull vulnerability curves V = 1 - exp(a x^b) (PAPER.md §10, Table 8): the published thresholds
// from the published (a, b), recovery from exact and noisy synthetic data, convergence from poor
// starts, standard errors, and refusal of data that cannot determine a curve.
#include "rubble/analysis/fit_error.hpp"
#include "rubble/analysis/published_values.hpp"
#include "rubble/analysis/weibull_fit.hpp"
#include "unit/analysis/synthetic_campaign.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace rubble::analysis;
using rubble::test::PortableRandom;

/// n intensities evenly spread over the rising part of the curve, V from 1 % to 99 %.
std::vector<double> risingPart(const WeibullCurve& c, int n) {
    const double lo = c.intensityAt(0.01), hi = c.intensityAt(0.99);
    std::vector<double> x(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) x[static_cast<std::size_t>(i)] = lo + (hi - lo) * i / (n - 1);
    return x;
}

std::vector<double> exactValues(const WeibullCurve& c, const std::vector<double>& x) {
    std::vector<double> V;
    for (double xi : x) V.push_back(c.vulnerability(xi));
    return V;
}

std::string nameOf(const PublishedCurve& p) {
    return std::string(measureName(p.measure)) + " " + std::string(curveKindName(p.kind));
}

TEST(WeibullPublished, ThresholdsAtPointEightMatchThePrintedDigits) {
    // The acceptance list: the study's (a, b) give its printed V = 0.8 thresholds to the printed digits
    // (two decimals: within half a unit of the last digit). rho v^2 is in kPa.
    struct Printed {
        IntensityMeasure m;
        CurveKind kind;
        double x;
    };
    const Printed printed[] = {
        {IntensityMeasure::h, CurveKind::limit, 2.36},          {IntensityMeasure::v, CurveKind::limit, 4.10},
        {IntensityMeasure::hv2, CurveKind::limit, 99.81},       {IntensityMeasure::rhov2, CurveKind::limit, 34.60},
        {IntensityMeasure::h_h0, CurveKind::limit, 0.43},       {IntensityMeasure::h, CurveKind::suggested, 4.57},
        {IntensityMeasure::v, CurveKind::suggested, 8.36},      {IntensityMeasure::hv2, CurveKind::suggested, 182.14},
        {IntensityMeasure::rhov2, CurveKind::suggested, 157.16}, {IntensityMeasure::h_h0, CurveKind::suggested, 0.78},
    };
    for (const Printed& p : printed) {
        const auto published = publishedCurve(p.m, p.kind);
        ASSERT_TRUE(published.has_value());
        const WeibullCurve curve{published->a, published->b};
        const double x = curve.intensityAt(0.8);
        EXPECT_LE(std::abs(x - p.x), 0.005 + 1e-12) << measureName(p.m) << " " << curveKindName(p.kind) << ": " << x;
        EXPECT_NEAR(curve.vulnerability(x), 0.8, 1e-12);
    }
}

TEST(WeibullFit, RecoversExactCurves) {
    for (const PublishedCurve& p : kPublishedCurves) {
        const WeibullCurve truth{p.a, p.b};
        const auto x = risingPart(truth, 40);
        const WeibullFit fit = weibullFit(x, exactValues(truth, x));
        EXPECT_NEAR(fit.curve.a / p.a, 1.0, 1e-6) << nameOf(p);
        EXPECT_NEAR(fit.curve.b / p.b, 1.0, 1e-6) << nameOf(p);
        EXPECT_GT(fit.r2, 1.0 - 1e-12) << nameOf(p);
        EXPECT_LT(fit.iterations, 60) << nameOf(p);
    }
}

TEST(WeibullFit, RecoversTheStudysCurvesFromTwoPercentNoise) {
    // V_i (1 + 0.02 N(0, 1)) at 500 intensities over the rising part, fitted with the weights
    // 1 / (0.02 V_i)^2 that make least squares the maximum-likelihood estimate for that noise. (Without
    // weights a is determined only to about mean(ln x) times the error of b: docs/physics.md, "Analysis".)
    for (const PublishedCurve& p : kPublishedCurves) {
        const WeibullCurve truth{p.a, p.b};
        const auto x = risingPart(truth, 500);
        const auto exact = exactValues(truth, x);
        for (std::uint32_t seed = 1; seed <= 10; ++seed) {
            PortableRandom random(seed);
            WeibullFitOptions options;
            std::vector<double> V;
            for (double e : exact) {
                V.push_back(e * (1.0 + 0.02 * random.normal()));
                options.weights.push_back(1.0 / ((0.02 * e) * (0.02 * e)));
            }
            const WeibullFit fit = weibullFit(x, V, options);
            EXPECT_LT(std::abs(fit.curve.a / p.a - 1.0), 0.03) << nameOf(p) << ", seed " << seed << ": a = " << fit.curve.a;
            EXPECT_LT(std::abs(fit.curve.b / p.b - 1.0), 0.03) << nameOf(p) << ", seed " << seed << ": b = " << fit.curve.b;
        }
    }
}

TEST(WeibullFit, StandardErrorsMatchTheScatterOfRepeatedFits) {
    // 200 unweighted fits of 134 points with noise of standard deviation 0.02 on V (the equal-variance
    // noise that the unweighted standard errors assume): the spread of a and b equals the standard
    // errors each fit reports from its Jacobian, within 20 % (four times the sampling error of a
    // spread estimated from 200 fits).
    for (const auto& [m, kind] : {std::pair{IntensityMeasure::h, CurveKind::limit}, std::pair{IntensityMeasure::hv2, CurveKind::suggested}}) {
        const PublishedCurve p = *publishedCurve(m, kind);
        const WeibullCurve truth{p.a, p.b};
        const auto x = risingPart(truth, 134);
        const auto exact = exactValues(truth, x);
        double sum_a = 0, sum_aa = 0, sum_b = 0, sum_bb = 0, se_a = 0, se_b = 0;
        const int fits = 200;
        for (int seed = 1; seed <= fits; ++seed) {
            PortableRandom random(static_cast<std::uint32_t>(1000 + seed));
            std::vector<double> V;
            for (double e : exact) V.push_back(e + 0.02 * random.normal());
            const WeibullFit fit = weibullFit(x, V);
            sum_a += fit.curve.a;
            sum_aa += fit.curve.a * fit.curve.a;
            sum_b += fit.curve.b;
            sum_bb += fit.curve.b * fit.curve.b;
            se_a += fit.se_a / fits;
            se_b += fit.se_b / fits;
        }
        const double sd_a = std::sqrt((sum_aa - sum_a * sum_a / fits) / (fits - 1));
        const double sd_b = std::sqrt((sum_bb - sum_b * sum_b / fits) / (fits - 1));
        EXPECT_NEAR(sd_a / se_a, 1.0, 0.2) << nameOf(p) << ": spread of a " << sd_a << ", reported " << se_a;
        EXPECT_NEAR(sd_b / se_b, 1.0, 0.2) << nameOf(p) << ": spread of b " << sd_b << ", reported " << se_b;
    }
}

TEST(WeibullFit, ConvergesFromPoorStarts) {
    // Starts with a off by 10^-3 .. 10^3 and b by a factor 2 either way, and the generic a = -1, b = 1.
    // Every start converges to the truth unless its curve is saturated (V = 1 to the last bit) at
    // nearly every point: such a start carries no gradient and must be refused, not reported.
    int converged = 0, refused = 0;
    for (const PublishedCurve& p : kPublishedCurves) {
        const WeibullCurve truth{p.a, p.b};
        const auto x = risingPart(truth, 40);
        const auto V = exactValues(truth, x);
        std::vector<WeibullCurve> starts{{-1.0, 1.0}};
        for (double fa : {1e-3, 1e-2, 1e-1, 1e1, 1e2, 1e3})
            for (double fb : {0.5, 2.0}) starts.push_back({p.a * fa, p.b * fb});
        for (const WeibullCurve& start : starts) {
            int informative = 0;
            for (double xi : x) informative += start.vulnerability(xi) < 1.0 - 1e-15 ? 1 : 0;
            WeibullFitOptions options;
            options.start = start;
            const std::string where = nameOf(p) + " from a = " + std::to_string(start.a) + ", b = " + std::to_string(start.b);
            try {
                const WeibullFit fit = weibullFit(x, V, options);
                EXPECT_NEAR(fit.curve.a / p.a, 1.0, 1e-6) << where;
                EXPECT_NEAR(fit.curve.b / p.b, 1.0, 1e-6) << where;
                EXPECT_LT(fit.iterations, 100) << where;
                ++converged;
            } catch (const FitError& e) {
                EXPECT_LE(informative, 2) << where << " has " << informative << " informative points but: " << e.what();
                EXPECT_NE(std::string(e.what()).find("did not converge"), std::string::npos) << e.what();
                ++refused;
            }
        }
    }
    EXPECT_EQ(converged + refused, 12 * 13);
    EXPECT_GE(converged, 12 * 13 - 8) << "only fully saturated starts may fail";
}

TEST(WeibullFit, RefusesAllZeroVulnerability) {
    const std::vector<double> x{1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, V(10, 0.0);
    try {
        weibullFit(x, V);
        FAIL() << "all-zero data were fitted";
    } catch (const FitError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("all 10 vulnerability values are 0"), std::string::npos) << message;
        EXPECT_NE(message.find("no damage"), std::string::npos) << message;
    }
}

TEST(WeibullFit, RefusesDataThatDoNotDetermineTheCurve) {
    const std::vector<double> x{1, 2, 3, 4};
    EXPECT_THROW(weibullFit(x, std::vector<double>{0.0, 0.0, 0.4, 1.0}), FitError);   // one point with 0 < V < 1
    EXPECT_THROW(weibullFit(x, std::vector<double>{0.5, 0.5, 0.5, 0.5}), FitError);   // constant
    EXPECT_THROW(weibullFit(x, std::vector<double>{0.8, 0.6, 0.4, 0.2}), FitError);   // falling
    EXPECT_THROW(weibullFit(x, std::vector<double>{1.0, 1.0, 1.0, 1.0}), FitError);   // saturated
    EXPECT_THROW(weibullFit(std::vector<double>{0.0, 1, 2, 3}, std::vector<double>{0.1, 0.2, 0.3, 0.4}),
                 std::invalid_argument);  // x = 0
    EXPECT_THROW(weibullFit(x, std::vector<double>{0.1, 0.2, 0.3}), std::invalid_argument);
    WeibullFitOptions bad_start;
    bad_start.start = WeibullCurve{0.5, 1.0};  // a must be negative
    EXPECT_THROW(weibullFit(x, std::vector<double>{0.1, 0.2, 0.3, 0.4}, bad_start), std::invalid_argument);
}

TEST(WeibullFit, InverseAndCurveAgree) {
    const WeibullCurve c{-2.23e-4, 1.93};
    for (double V : {0.05, 0.2, 0.5, 0.8, 0.95}) EXPECT_NEAR(c.vulnerability(c.intensityAt(V)), V, 1e-13);
}

}  // namespace
