// The Levenberg-Marquardt solver on textbook problems: Rosenbrock's valley (Madsen, Nielsen &
// Tingleff 2004, Example 3.13), a linear least-squares problem, and a rank-deficient model.
#include "rubble/analysis/levenberg_marquardt.hpp"

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

namespace {

using namespace rubble::analysis;

TEST(AnalysisLevenbergMarquardt, SolvesRosenbrocksValley) {
    // r = (10 (p1 - p0^2), 1 - p0): minimum 0 at (1, 1), from the classic start (-1.2, 1).
    const ResidualModel rosenbrock = [](const Eigen::VectorXd& p, Eigen::VectorXd& r, Eigen::MatrixXd& J) {
        r.resize(2);
        J.resize(2, 2);
        r << 10.0 * (p(1) - p(0) * p(0)), 1.0 - p(0);
        J << -20.0 * p(0), 10.0, -1.0, 0.0;
    };
    const LmResult result = levenbergMarquardt(rosenbrock, Eigen::Vector2d(-1.2, 1.0));
    ASSERT_TRUE(result.converged);
    EXPECT_NEAR(result.parameters(0), 1.0, 1e-10);
    EXPECT_NEAR(result.parameters(1), 1.0, 1e-10);
    EXPECT_LT(result.cost, 1e-20);
    EXPECT_LT(result.iterations, 100);
}

TEST(AnalysisLevenbergMarquardt, LinearProblemGivesTheLeastSquaresSolution) {
    // A quadratic through six points: the minimum solves the normal equations A^T A p = A^T y.
    const double t[6] = {0.5, 1.0, 1.5, 2.0, 2.5, 3.0}, y[6] = {0.9, 2.1, 2.9, 4.2, 4.8, 6.1};
    const ResidualModel linear = [&](const Eigen::VectorXd& p, Eigen::VectorXd& r, Eigen::MatrixXd& J) {
        r.resize(6);
        J.resize(6, 3);
        for (int i = 0; i < 6; ++i) {
            J(i, 0) = 1.0;
            J(i, 1) = t[i];
            J(i, 2) = t[i] * t[i];
            r(i) = p(0) + p(1) * t[i] + p(2) * t[i] * t[i] - y[i];
        }
    };
    const LmResult result = levenbergMarquardt(linear, Eigen::Vector3d::Zero());
    ASSERT_TRUE(result.converged);
    Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for (int i = 0; i < 6; ++i) {
        const Eigen::Vector3d row(1.0, t[i], t[i] * t[i]);
        normal += row * row.transpose();
        rhs += row * y[i];
    }
    const Eigen::Vector3d expected = normal.ldlt().solve(rhs);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(result.parameters(k), expected(k), 1e-9);
}

TEST(AnalysisLevenbergMarquardt, RankDeficientModelIsNotReportedAsConverged) {
    // Only p0 + p1 enters the residuals: the minimum is a line, the parameters are not determined.
    const ResidualModel degenerate = [](const Eigen::VectorXd& p, Eigen::VectorXd& r, Eigen::MatrixXd& J) {
        r.resize(3);
        J.resize(3, 2);
        const double s = p(0) + p(1);
        r << s - 1.0, 2.0 * s - 2.1, 3.0 * s - 2.9;
        J << 1.0, 1.0, 2.0, 2.0, 3.0, 3.0;
    };
    const LmResult result = levenbergMarquardt(degenerate, Eigen::Vector2d(0.0, 0.0));
    EXPECT_FALSE(result.converged);
    EXPECT_EQ(result.stop, LmStop::singular);
}

}  // namespace
