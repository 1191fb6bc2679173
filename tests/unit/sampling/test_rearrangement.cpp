// Eq. 10 and Eq. 11 (sampling.md §2): after Eq. 10 with equal weights D_GF = 1/(2n); after Eq. 11
// with probabilities P, D_GF = max_q P_q / 2 under the same P; ranks are kept, so a second Eq. 11
// pass changes nothing; every point stays in the support.
#include "rubble/sampling/discrepancy.hpp"
#include "rubble/sampling/rearrangement.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace rubble::sampling;

namespace {
// F(F^-1(u)) round-trips to ~1e-15 (test_marginal), so identities in u hold to 1e-12 in D_GF.
constexpr double kRoundTrip = 1e-12;

Eigen::VectorXd randomProbabilities(Eigen::Index n, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    Eigen::VectorXd p(n);
    for (Eigen::Index q = 0; q < n; ++q) p(q) = 0.2 + static_cast<double>(rng() >> 11) * 0x1.0p-53;
    return p / p.sum();
}

std::vector<Eigen::Index> ranks(const PointMatrix& theta, Eigen::Index j) {
    std::vector<Eigen::Index> r(static_cast<std::size_t>(theta.rows()), 0);
    for (Eigen::Index q = 0; q < theta.rows(); ++q)
        for (Eigen::Index k = 0; k < theta.rows(); ++k) r[static_cast<std::size_t>(q)] += theta(k, j) < theta(q, j);
    return r;
}
}  // namespace

TEST(MidRankRearrangement, EqualWeightDiscrepancyIsOneOverTwoN) {
    const RandomVector x = studyVariables();
    for (Eigen::Index n : {2, 16, 134, 500}) {
        const PointMatrix theta = midRankRearrangement(toPhysical(monteCarloPoints(n, 3, 7), x), x);
        EXPECT_NEAR(gfDiscrepancy(theta, equalWeights(n), x).d_gf, 0.5 / static_cast<double>(n), kRoundTrip) << n;
    }
}

TEST(WeightedRearrangement, DiscrepancyIsHalfTheLargestProbability) {
    const RandomVector x = studyVariables();
    const Eigen::Index n = 134;
    const PointMatrix start = toPhysical(sobolPoints(n, 3, {}), x);
    const Eigen::VectorXd p = randomProbabilities(n, 3);
    const PointMatrix theta = weightedRearrangement(start, p, x);
    EXPECT_NEAR(gfDiscrepancy(theta, p, x).d_gf, 0.5 * p.maxCoeff(), kRoundTrip);
    for (Eigen::Index j = 0; j < 3; ++j) EXPECT_EQ(ranks(theta, j), ranks(start, j)) << "dimension " << j;
    // Ranks kept, so a second pass with the same P is a no-op.
    const PointMatrix again = weightedRearrangement(theta, p, x);
    EXPECT_LT((again - theta).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(WeightedRearrangement, PointsStayInTheSupport) {
    const RandomVector x = studyVariables();
    const Eigen::Index n = 300;
    const PointMatrix theta = weightedRearrangement(toPhysical(latinHypercubePoints(n, 3, 11, LhsVariant::random), x),
                                                    randomProbabilities(n, 5), x);
    EXPECT_GT(theta.col(0).minCoeff(), 1.0);
    EXPECT_LT(theta.col(0).maxCoeff(), 12.0);
    EXPECT_GT(theta.col(1).minCoeff(), 1.0);
    EXPECT_LT(theta.col(1).maxCoeff(), 5.9);
    EXPECT_GT(theta.col(2).minCoeff(), 0.0);
    EXPECT_TRUE(theta.allFinite());
}

TEST(WeightedRearrangement, TiedCoordinatesShareTheWeightBelowThem) {
    const RandomVector x{Marginal::uniform("u", 0.0, 1.0)};
    PointMatrix theta(3, 1);
    theta << 0.7, 0.2, 0.7;
    Eigen::VectorXd p(3);
    p << 0.25, 0.5, 0.25;
    const PointMatrix out = weightedRearrangement(theta, p, x);
    EXPECT_DOUBLE_EQ(out(1, 0), 0.25);        // 0 below + 0.5 / 2
    EXPECT_DOUBLE_EQ(out(0, 0), 0.5 + 0.125);  // 0.5 strictly below + own 0.25 / 2
    EXPECT_DOUBLE_EQ(out(2, 0), 0.5 + 0.125);
}
