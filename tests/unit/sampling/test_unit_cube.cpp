// Unit-cube point sets from their defining properties: Sobol's first 2^m points (with the origin
// Boost skips) form a (0, m, 2)-net in dimensions 1-2 and stratify every dimension; the linear
// scramble keeps the 1-D strata; Latin hypercubes put one point per stratum of every column.
#include "rubble/sampling/unit_cube.hpp"

#include <gtest/gtest.h>

#include <set>

using namespace rubble::sampling;

TEST(Sobol, FirstPointsAreTheGrayCodeSequenceWithoutTheOrigin) {
    const PointMatrix u = sobolPoints(4, 2, {});
    // Joe-Kuo dimensions 1 (van der Corput) and 2 (x + 1) in Gray-code order, index 1 to 4.
    const double expected[4][2] = {{0.5, 0.5}, {0.75, 0.25}, {0.25, 0.75}, {0.375, 0.375}};
    for (int q = 0; q < 4; ++q)
        for (int j = 0; j < 2; ++j) EXPECT_EQ(u(q, j), expected[q][j]) << q << "," << j;
    SobolOptions skip;
    skip.skip = 2;
    EXPECT_EQ(sobolPoints(2, 2, skip).row(0), u.row(2));
    EXPECT_EQ(sobolRange(3, 2, 2), u.middleRows(2, 2));
}

TEST(Sobol, FirstTwoToTheMPointsAreANet) {
    constexpr int m = 8, n = 1 << m;
    PointMatrix u = PointMatrix::Zero(n, 3);
    u.bottomRows(n - 1) = sobolPoints(n - 1, 3, {});  // row 0: the origin
    for (int j = 0; j < 3; ++j) {
        std::set<long> strata;
        for (int q = 0; q < n; ++q) strata.insert(static_cast<long>(u(q, j) * n));
        EXPECT_EQ(strata.size(), static_cast<std::size_t>(n)) << "dimension " << j;
    }
    for (int a = 0; a <= m; ++a) {  // elementary boxes 2^-a x 2^-(m-a) in dimensions 1-2: one point each (t = 0)
        std::set<std::pair<long, long>> boxes;
        for (int q = 0; q < n; ++q)
            boxes.insert({static_cast<long>(u(q, 0) * (1 << a)), static_cast<long>(u(q, 1) * (1 << (m - a)))});
        EXPECT_EQ(boxes.size(), static_cast<std::size_t>(n)) << "boxes 2^-" << a << " x 2^-" << m - a;
    }
}

TEST(Sobol, ScrambleKeepsTheStrataAndDependsOnTheSeed) {
    constexpr int n = 255;
    SobolOptions o;
    o.scramble = true;
    o.seed = 42;
    const PointMatrix u = sobolPoints(n, 3, o);
    for (int j = 0; j < 3; ++j) {
        std::set<long> strata;
        for (int q = 0; q < n; ++q) {
            EXPECT_GT(u(q, j), 0.0);
            EXPECT_LT(u(q, j), 1.0);
            strata.insert(static_cast<long>(u(q, j) * (n + 1)));
        }
        EXPECT_EQ(strata.size(), static_cast<std::size_t>(n)) << "dimension " << j;  // at most one per stratum
    }
    EXPECT_EQ(sobolPoints(n, 3, o), u);
    o.seed = 43;
    EXPECT_NE(sobolPoints(n, 3, o), u);
}

TEST(LatinHypercube, OnePointPerStratumOfEveryColumn) {
    for (const LhsVariant variant : {LhsVariant::random, LhsVariant::centred}) {
        const Eigen::Index n = 134;
        const PointMatrix u = latinHypercubePoints(n, 3, 9, variant);
        for (Eigen::Index j = 0; j < 3; ++j) {
            std::set<long> strata;
            for (Eigen::Index q = 0; q < n; ++q) {
                const double scaled = u(q, j) * static_cast<double>(n);
                strata.insert(static_cast<long>(scaled));
                if (variant == LhsVariant::centred) {
                    EXPECT_NEAR(scaled - std::floor(scaled), 0.5, 1e-9);  // (k + 1/2) / n, times n
                }
            }
            EXPECT_EQ(strata.size(), static_cast<std::size_t>(n));
        }
    }
    EXPECT_EQ(latinHypercubePoints(50, 2, 1, LhsVariant::random), latinHypercubePoints(50, 2, 1, LhsVariant::random));
    EXPECT_NE(latinHypercubePoints(50, 2, 1, LhsVariant::random), latinHypercubePoints(50, 2, 2, LhsVariant::random));
}

TEST(MonteCarlo, UniformInTheOpenCube) {
    const Eigen::Index n = 40000;
    const PointMatrix u = monteCarloPoints(n, 2, 5);
    EXPECT_GT(u.minCoeff(), 0.0);
    EXPECT_LT(u.maxCoeff(), 1.0);
    for (Eigen::Index j = 0; j < 2; ++j)  // mean 1/2 with standard error 1/sqrt(12 n) = 0.0014: within 5 of them
        EXPECT_NEAR(u.col(j).mean(), 0.5, 5.0 / std::sqrt(12.0 * static_cast<double>(n)));
}
