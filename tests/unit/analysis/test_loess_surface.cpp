// LOESS surface (Cleveland 1979; reference/sampling.md §5): exact reproduction of polynomials of the
// fit's degree, tricube weights over the span's nearest cases, leave-one-out error, refusals.
#include "rubble/analysis/loess_surface.hpp"
#include "unit/analysis/synthetic_campaign.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace rubble::analysis;
using rubble::test::PortableRandom;

struct Scatter {
    std::vector<double> h, v;
};

/// n cases scattered uniformly over the sampled (h, v) rectangle of Table 5.
Scatter scatter(std::size_t n, std::uint32_t seed) {
    PortableRandom random(seed);
    Scatter s;
    for (std::size_t i = 0; i < n; ++i) {
        s.h.push_back(1.0 + 4.9 * random.uniform());
        s.v.push_back(1.0 + 11.0 * random.uniform());
    }
    return s;
}

double quadratic(double h, double v) { return 0.1 + 0.05 * h - 0.02 * v + 0.01 * h * h + 0.004 * h * v + 0.003 * v * v; }
double plane(double h, double v) { return -0.2 + 0.08 * h + 0.05 * v; }

std::vector<double> valuesOf(const Scatter& s, double (*f)(double, double)) {
    std::vector<double> out;
    for (std::size_t i = 0; i < s.h.size(); ++i) out.push_back(f(s.h[i], s.v[i]));
    return out;
}

TEST(LoessSurface, DegreeTwoReproducesAQuadraticSurfaceExactly) {
    const Scatter s = scatter(134, 11);
    const auto V = valuesOf(s, quadratic);
    for (LoessNormalisation n : {LoessNormalisation::none, LoessNormalisation::std_dev, LoessNormalisation::range})
        for (double span : {0.1, 0.5, 1.5}) {
            const LoessSurface surface(s.h, s.v, V, {span, 2, n});
            const SurfaceGrid grid;
            const auto values = evaluateOnGrid(surface, grid);
            double worst = 0.0;
            for (int j = 0; j < grid.nv; ++j)
                for (int i = 0; i < grid.nh; ++i)
                    worst = std::max(worst, std::abs(values[static_cast<std::size_t>(j * grid.nh + i)] - quadratic(grid.h(i), grid.v(j))));
            EXPECT_LT(worst, 1e-11) << "span " << span << ", normalisation " << normalisationName(n);
            EXPECT_LT(surface.leaveOneOutRmse(), 1e-11);
            EXPECT_GT(surface.fittedR2(), 1.0 - 1e-12);
        }
}

TEST(LoessSurface, DegreeOneReproducesAPlaneButNotACurvedSurface) {
    const Scatter s = scatter(134, 12);
    const LoessSurface flat(s.h, s.v, valuesOf(s, plane), {0.3, 1, LoessNormalisation::std_dev});
    EXPECT_NEAR(flat.evaluate(3.3, 7.7), plane(3.3, 7.7), 1e-12);
    EXPECT_NEAR(flat.evaluate(1.2, 11.5), plane(1.2, 11.5), 1e-12);
    const LoessSurface curved(s.h, s.v, valuesOf(s, quadratic), {0.3, 1, LoessNormalisation::std_dev});
    EXPECT_GT(curved.leaveOneOutRmse(), 1e-3) << "a local plane cannot follow the curvature";
}

TEST(LoessSurface, WeightsFollowTheTricubeOverTheSpansNearestCases) {
    const Scatter s = scatter(134, 13);
    const auto V = valuesOf(s, quadratic);
    const double span = 0.3, h0 = 3.1, v0 = 6.4;
    for (LoessNormalisation n : {LoessNormalisation::none, LoessNormalisation::std_dev}) {
        // Scales computed here independently: 1, or the sample standard deviations.
        double sh = 1.0, sv = 1.0;
        if (n == LoessNormalisation::std_dev) {
            auto sd = [](const std::vector<double>& x) {
                double mean = 0.0, ss = 0.0;
                for (double xi : x) mean += xi / static_cast<double>(x.size());
                for (double xi : x) ss += (xi - mean) * (xi - mean);
                return std::sqrt(ss / static_cast<double>(x.size() - 1));
            };
            sh = sd(s.h);
            sv = sd(s.v);
        }
        std::vector<double> d;
        for (std::size_t i = 0; i < s.h.size(); ++i) d.push_back(std::hypot((s.h[i] - h0) / sh, (s.v[i] - v0) / sv));
        std::vector<double> sorted = d;
        std::sort(sorted.begin(), sorted.end());
        const std::size_t q = static_cast<std::size_t>(std::floor(span * 134.0));  // 40
        const double d_max = sorted[q - 1];
        const LoessSurface surface(s.h, s.v, V, {span, 2, n});
        const auto w = surface.weights(h0, v0);
        std::size_t positive = 0;
        for (std::size_t i = 0; i < d.size(); ++i) {
            const double u = d[i] / d_max;
            const double tricube = u < 1.0 ? std::pow(1.0 - u * u * u, 3) : 0.0;
            EXPECT_NEAR(w[i], tricube, 1e-13) << "case " << i;
            positive += w[i] > 0.0 ? 1 : 0;
        }
        EXPECT_EQ(positive, q - 1) << "the q-th nearest case sits on d_max and gets weight 0";
    }
    // At a case itself its weight is 1.
    const LoessSurface surface(s.h, s.v, V, {span, 2, LoessNormalisation::none});
    EXPECT_DOUBLE_EQ(surface.weights(s.h[5], s.v[5])[5], 1.0);
}

TEST(LoessSurface, SpanAboveOneWeighsEveryCaseWithAWiderRadius) {
    const Scatter s = scatter(50, 14);
    const auto V = valuesOf(s, quadratic);
    const LoessSurface surface(s.h, s.v, V, {2.0, 2, LoessNormalisation::none});
    const auto w = surface.weights(3.0, 6.0);
    double d_far = 0.0;
    for (std::size_t i = 0; i < s.h.size(); ++i) d_far = std::max(d_far, std::hypot(s.h[i] - 3.0, s.v[i] - 6.0));
    const double d_max = std::sqrt(2.0) * d_far;  // alpha^(1/p), p = 2 predictors
    for (std::size_t i = 0; i < s.h.size(); ++i) {
        const double u = std::hypot(s.h[i] - 3.0, s.v[i] - 6.0) / d_max;
        EXPECT_NEAR(w[i], std::pow(1.0 - u * u * u, 3), 1e-13);
        EXPECT_GT(w[i], 0.0);
    }
}

TEST(LoessSurface, LeaveOneOutErrorEqualsRefittingWithoutEachCase) {
    const Scatter s = scatter(60, 15);
    PortableRandom noise(16);
    std::vector<double> V = valuesOf(s, quadratic);
    for (double& value : V) value += 0.03 * noise.normal();
    const LoessOptions options{0.5, 2, LoessNormalisation::none};  // no data-dependent scaling to differ
    const LoessSurface surface(s.h, s.v, V, options);
    double ss = 0.0;
    for (std::size_t k = 0; k < V.size(); ++k) {
        std::vector<double> h, v, values;
        for (std::size_t i = 0; i < V.size(); ++i)
            if (i != k) {
                h.push_back(s.h[i]);
                v.push_back(s.v[i]);
                values.push_back(V[i]);
            }
        const double e = LoessSurface(h, v, values, options).evaluate(s.h[k], s.v[k]) - V[k];
        ss += e * e;
    }
    EXPECT_NEAR(surface.leaveOneOutRmse(), std::sqrt(ss / static_cast<double>(V.size())), 1e-12);
    // Predicting unseen cases, the error is at least the noise.
    EXPECT_GT(surface.leaveOneOutRmse(), 0.03 * 0.8);
}

TEST(LoessSurface, RefusesASpanTooSmallForTheDegree) {
    const Scatter s = scatter(134, 17);
    const auto V = valuesOf(s, quadratic);
    try {
        LoessSurface(s.h, s.v, V, {0.04, 2, LoessNormalisation::std_dev});
        FAIL() << "a span of 5 neighbours was accepted for 6 terms";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("span >="), std::string::npos) << e.what();
    }
    EXPECT_NO_THROW(LoessSurface(s.h, s.v, V, {0.04, 1, LoessNormalisation::std_dev}));  // 5 neighbours: enough for 3 terms
    // The smallest span that works: 7 neighbours of the 133 a leave-one-out fit sees.
    const double minimum = loessMinimumSpan(2, 134);
    EXPECT_NEAR(minimum, 7.0 / 133.0, 1e-15);
    EXPECT_NO_THROW(LoessSurface(s.h, s.v, V, {minimum, 2, LoessNormalisation::std_dev}));
    EXPECT_THROW(LoessSurface(s.h, s.v, V, {0.99 * minimum, 2, LoessNormalisation::std_dev}), std::invalid_argument);
    EXPECT_TRUE(std::isinf(loessMinimumSpan(2, 7)));
    EXPECT_THROW(LoessSurface(s.h, s.v, V, {0.5, 3, LoessNormalisation::std_dev}), std::invalid_argument);
    EXPECT_THROW(LoessSurface(s.h, s.v, V, {0.0, 2, LoessNormalisation::std_dev}), std::invalid_argument);
}

TEST(LoessSurface, NormalisationNamesRoundTrip) {
    for (LoessNormalisation n : {LoessNormalisation::none, LoessNormalisation::std_dev, LoessNormalisation::range})
        EXPECT_EQ(normalisationFromName(normalisationName(n)), n);
    EXPECT_FALSE(normalisationFromName("zscore").has_value());
}

}  // namespace
