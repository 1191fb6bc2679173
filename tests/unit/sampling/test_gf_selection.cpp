// Voronoi probabilities and the GF selection: the k-d tree assigns exactly as brute force does;
// probabilities are positive and sum to 1 and do not depend on the thread count; the steps' D_GF
// obey the identities of Eq. 10-11; too few integration points are refused.
#include "rubble/sampling/gf_selection.hpp"
#include "rubble/sampling/sampler.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

using namespace rubble::sampling;

namespace {
constexpr std::size_t kIntegration = std::size_t{1} << 15;
}

TEST(VoronoiProbabilities, KdTreeCountsEqualBruteForce) {
    const RandomVector x = studyVariables();
    const PointMatrix theta = toPhysical(latinHypercubePoints(60, 3, 4, LhsVariant::random), x);
    for (const VoronoiSpace space : {VoronoiSpace::standardised, VoronoiSpace::unit_cube}) {
        const Eigen::VectorXd p = VoronoiProbabilities(x, space, kIntegration)(theta);
        const PointMatrix u = sobolRange(std::uint64_t{1} << 20, kIntegration, 3);
        const PointMatrix cloud = space == VoronoiSpace::unit_cube ? u : toStandardised(toPhysical(u, x), x);
        const PointMatrix sites = space == VoronoiSpace::unit_cube ? toProbability(theta, x) : toStandardised(theta, x);
        Eigen::VectorXd expected = Eigen::VectorXd::Zero(theta.rows());
        for (const Eigen::Index q : nearestSiteBruteForce(sites, cloud)) expected(q) += 1.0 / static_cast<double>(kIntegration);
        EXPECT_LT((p - expected).cwiseAbs().maxCoeff(), 1e-15);
        EXPECT_NEAR(p.sum(), 1.0, 1e-12);
    }
}

TEST(VoronoiProbabilities, SameOnOneAndTwoThreads) {
    const RandomVector x = studyVariables();
    const PointMatrix theta = toPhysical(monteCarloPoints(100, 3, 8), x);
    const VoronoiProbabilities voronoi(x, VoronoiSpace::standardised, kIntegration);
    Eigen::VectorXd one, two;
    {
        tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
        one = voronoi(theta);
    }
    {
        tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
        two = voronoi(theta);
    }
    EXPECT_EQ(one, two);
}

TEST(GfSelection, StepsObeyTheirIdentitiesAndProbabilitiesArePositive) {
    const RandomVector x = studyVariables();
    GfOptions o;
    o.integration_points = kIntegration;
    const Eigen::Index n = 134;
    const GfSelection s = selectGfPoints(x, n, o);
    EXPECT_NEAR(s.d_gf_mid_rank, 0.5 / n, 1e-12);                 // Eq. 10
    EXPECT_NEAR(s.d_gf_assigned, 0.5 * s.assigned.maxCoeff(), 1e-12);  // Eq. 11 under its own P
    EXPECT_EQ(s.probability, s.recomputed);                        // the default
    for (const Eigen::VectorXd* p : {&s.assigned, &s.recomputed}) {
        EXPECT_GT(p->minCoeff(), 0.0);
        EXPECT_NEAR(p->sum(), 1.0, 1e-12);
    }
    EXPECT_GT(s.points.col(0).minCoeff(), 1.0);
    EXPECT_LT(s.points.col(0).maxCoeff(), 12.0);
    EXPECT_GT(s.points.col(1).minCoeff(), 1.0);
    EXPECT_LT(s.points.col(1).maxCoeff(), 5.9);
    o.final_probabilities = FinalProbabilities::kept;
    const GfSelection kept = selectGfPoints(x, n, o);
    EXPECT_EQ(kept.points, s.points);
    EXPECT_EQ(kept.probability, s.assigned);
}

TEST(GfSelection, RefusesTooFewIntegrationPointsAndTooFewPoints) {
    const RandomVector x = studyVariables();
    GfOptions o;
    o.integration_points = 64;  // 134 cells cannot all catch one of 64 points
    try {
        selectGfPoints(x, 134, o);
        FAIL() << "expected a refusal";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("integration points"), std::string::npos) << e.what();
    }
    o.integration_points = kIntegration;
    EXPECT_THROW(selectGfPoints(x, 1, o), std::invalid_argument);
    SampleRequest r;
    r.n = 1;
    r.method = Method::lhs;
    EXPECT_THROW(drawSample(x, r), std::invalid_argument);
    EXPECT_THROW(methodFromName("halton"), std::invalid_argument);
}

TEST(Sampler, BaselinesScoredBothWays) {
    const RandomVector x = studyVariables();
    SampleRequest r;
    r.method = Method::lhs;
    r.lhs = LhsVariant::centred;
    r.gf.integration_points = kIntegration;
    const Sample equal = drawSample(x, r);
    EXPECT_NEAR(equal.discrepancy.d_gf, 0.5 / 134.0, 1e-12);  // centred LHS: mid-quantiles, like Eq. 10
    EXPECT_EQ(equal.discrepancy.d_gf, equal.d_gf_equal);
    r.weights = BaselineWeights::voronoi;
    const Sample voronoi = drawSample(x, r);
    EXPECT_EQ(voronoi.points, equal.points);
    EXPECT_NEAR(voronoi.probability.sum(), 1.0, 1e-12);
    EXPECT_EQ(voronoi.d_gf_equal, equal.d_gf_equal);
}
