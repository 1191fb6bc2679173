// Levenberg-Marquardt for small non-linear least-squares problems, min 1/2 |r(p)|^2 (Marquardt 1963,
// diagonal scaling; damping update of Nielsen 1999, as in Madsen, Nielsen & Tingleff 2004, Alg. 3.16).
#pragma once

#include <Eigen/Core>

#include <functional>

namespace rubble::analysis {

/// Fills the residuals r (size m) and their Jacobian J (m x n) at parameters p (size n).
using ResidualModel = std::function<void(const Eigen::VectorXd& p, Eigen::VectorXd& r, Eigen::MatrixXd& J)>;

struct LmOptions {
    int max_iterations = 500;
    /// Stop when the residual vector is orthogonal to every column of J to this cosine (MINPACK's gtol:
    /// max_j |J_j . r| / (|J_j| |r|)); scale-free, so a flat (saturated) start does not pass for a minimum.
    double gradient_tolerance = 1e-12;
    /// Stop when an accepted step taken with mu <= 1 (near Gauss-Newton) is shorter than this * (|p| + this);
    /// needed for zero-residual problems, where the gradient cosine does not vanish.
    double step_tolerance = 1e-12;
    /// When no step lowers the cost any more, converged if the Gauss-Newton step is shorter than
    /// this * (|p| + this); that last step is taken (the cost cannot resolve it, the parameters can).
    double stall_tolerance = 1e-6;
    /// mu_0 in (J^T J + mu diag(J^T J)) step = -J^T r: dimensionless, since the damping is scaled by
    /// each parameter's own curvature.
    double initial_damping = 1e-3;
    /// Largest change of each parameter in one step (empty: unbounded). A longer step is shortened along
    /// its direction, which keeps a far start from leaping onto a distant plateau of the cost.
    Eigen::VectorXd max_step;
};

/// Why the iteration ended: gradient or step test met (step also when the cost cannot fall further in
/// floating point and the Gauss-Newton step is negligible); the damping grew past 1e16 without a lower
/// cost while the Gauss-Newton step is not negligible (stalled on a plateau); the iteration limit; or a
/// rank-deficient Jacobian at the end.
enum class LmStop { gradient, step, stalled, max_iterations, singular };

struct LmResult {
    Eigen::VectorXd parameters;
    double cost = 0.0;       ///< 1/2 |r|^2 at the parameters
    int iterations = 0;      ///< accepted plus rejected trial steps
    int evaluations = 0;     ///< model evaluations
    bool converged = false;  ///< stopped on the gradient or step test with a Jacobian of full rank
    LmStop stop = LmStop::max_iterations;
    Eigen::MatrixXd jacobian;  ///< J at the parameters (for standard errors)
};

/// Minimises from `start`. Trial points where the model returns non-finite residuals are rejected like
/// steps that increase the cost. converged is true only for the gradient and step stops, and only with
/// a Jacobian of full column rank at the end (otherwise stop = singular: a parameter no longer moves
/// any residual).
LmResult levenbergMarquardt(const ResidualModel& model, const Eigen::VectorXd& start, const LmOptions& options = {});

}  // namespace rubble::analysis
