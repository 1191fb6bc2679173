// Levenberg-Marquardt (Madsen, Nielsen & Tingleff 2004, Alg. 3.16, with Marquardt's diagonal scaling
// and MINPACK's scale-free gradient test).
#include "rubble/analysis/levenberg_marquardt.hpp"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>

namespace rubble::analysis {

namespace {

/// Full column rank after each column is scaled to unit length (a zero column is rank-deficient).
bool hasFullColumnRank(const Eigen::MatrixXd& J) {
    if (J.rows() < J.cols()) return false;
    Eigen::MatrixXd scaled = J;
    for (Eigen::Index j = 0; j < J.cols(); ++j) {
        const double norm = J.col(j).norm();
        if (!(norm > 0.0) || !std::isfinite(norm)) return false;
        scaled.col(j) /= norm;
    }
    const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(scaled).singularValues();
    return s(s.size() - 1) > 1e-10 * s(0);
}

/// max_j |J_j . r| / (|J_j| |r|): 0 at a stationary point whatever the scale of J.
double gradientCosine(const Eigen::MatrixXd& J, const Eigen::VectorXd& r, const Eigen::VectorXd& g) {
    const double r_norm = r.norm();
    double worst = 0.0;
    for (Eigen::Index j = 0; j < J.cols(); ++j) {
        const double column = J.col(j).norm();
        if (column > 0.0 && r_norm > 0.0) worst = std::max(worst, std::abs(g(j)) / (column * r_norm));
    }
    return worst;
}

}  // namespace

LmResult levenbergMarquardt(const ResidualModel& model, const Eigen::VectorXd& start, const LmOptions& options) {
    LmResult result;
    Eigen::VectorXd p = start;
    Eigen::VectorXd r;
    Eigen::MatrixXd J;
    model(p, r, J);
    result.evaluations = 1;
    double cost = 0.5 * r.squaredNorm();
    Eigen::MatrixXd A = J.transpose() * J;
    Eigen::VectorXd g = J.transpose() * r;
    auto atStationaryPoint = [&] { return cost == 0.0 || gradientCosine(J, r, g) <= options.gradient_tolerance; };
    // With Marquardt's scaling D = diag(J^T J) the damping mu is dimensionless.
    double mu = options.initial_damping;
    double nu = 2.0;
    bool converged = r.allFinite() && atStationaryPoint();
    result.stop = converged ? LmStop::gradient : LmStop::max_iterations;
    Eigen::VectorXd r_trial;
    Eigen::MatrixXd J_trial;
    while (!converged && result.iterations < options.max_iterations) {
        ++result.iterations;
        if (mu > 1e16) {
            // No step lowers the cost in floating point. That is convergence if the undamped
            // Gauss-Newton step is negligible too (the cost is flat at round-off there), not a plateau;
            // the step is then taken, since the cost cannot tell it from zero but the parameters can.
            const Eigen::VectorXd gauss_newton = J.colPivHouseholderQr().solve(-r);
            converged = gauss_newton.allFinite() &&
                        gauss_newton.norm() <= options.stall_tolerance * (p.norm() + options.stall_tolerance);
            if (converged) {
                p += gauss_newton;
                model(p, r, J);
                ++result.evaluations;
                cost = 0.5 * r.squaredNorm();
            }
            result.stop = converged ? LmStop::step : LmStop::stalled;
            break;
        }
        // Marquardt's scaling: damp each parameter by its own curvature (floored so that none is zero).
        Eigen::VectorXd D = A.diagonal().cwiseMax(1e-12 * A.diagonal().maxCoeff());
        if (!(D.maxCoeff() > 0.0)) D.setOnes();
        const Eigen::MatrixXd damped = A + mu * Eigen::MatrixXd(D.asDiagonal());
        Eigen::VectorXd step = damped.ldlt().solve(-g);
        if (options.max_step.size() == step.size()) {
            // Bounded steps: shorten the step (keeping its direction) to fit max_step in every parameter.
            double shrink = 1.0;
            for (Eigen::Index j = 0; j < step.size(); ++j)
                if (std::abs(step(j)) > options.max_step(j)) shrink = std::min(shrink, options.max_step(j) / std::abs(step(j)));
            step *= shrink;
        }
        if (!step.allFinite()) {
            mu *= nu;
            nu *= 2.0;
            continue;
        }
        const Eigen::VectorXd p_trial = p + step;
        model(p_trial, r_trial, J_trial);
        ++result.evaluations;
        const double cost_trial = r_trial.allFinite() ? 0.5 * r_trial.squaredNorm() : INFINITY;
        // Reduction the linear model predicts for this step (bounded or not): -s.g - s.A s / 2.
        const double predicted = -step.dot(g) - 0.5 * step.dot(A * step);
        const double gain = predicted > 0.0 ? (cost - cost_trial) / predicted : -1.0;
        if (std::isfinite(cost_trial) && gain > 0.0 && J_trial.allFinite()) {
            p = p_trial;
            r.swap(r_trial);
            J.swap(J_trial);
            cost = cost_trial;
            A = J.transpose() * J;
            g = J.transpose() * r;
            // A short step only means convergence when it is close to the Gauss-Newton step (mu <= 1),
            // not merely short because a large damping cut it down.
            const bool short_step =
                mu <= 1.0 && step.norm() <= options.step_tolerance * (p.norm() + options.step_tolerance);
            mu *= std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * gain - 1.0, 3));
            nu = 2.0;
            if (atStationaryPoint()) {
                result.stop = LmStop::gradient;
                converged = true;
            } else if (short_step) {
                result.stop = LmStop::step;
                converged = true;
            }
        } else {
            mu *= nu;
            nu *= 2.0;
        }
    }
    result.parameters = p;
    result.cost = cost;
    result.jacobian = J;
    result.converged = converged;
    if (converged && !hasFullColumnRank(J)) {
        result.converged = false;
        result.stop = LmStop::singular;
    }
    return result;
}

}  // namespace rubble::analysis
