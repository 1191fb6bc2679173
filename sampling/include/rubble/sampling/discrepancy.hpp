// Generalized F-discrepancy (Eq. 5-6): D_GF = max_j sup_x |sum_q P_q I(theta_qj <= x) - F_j(x)|,
// computed exactly from both one-sided limits of the weighted empirical CDF at every distinct
// coordinate (tied coordinates merge into one jump); and the errors of each marginal's first four
// moments under the weights.
#pragma once

#include "rubble/sampling/random_vector.hpp"

#include <Eigen/Core>

#include <vector>

namespace rubble::sampling {

struct Discrepancy {
    double d_gf = 0.0;                  ///< max over dimensions
    std::vector<double> per_dimension;  ///< sup_x |F_emp,j - F_j|
};

Discrepancy gfDiscrepancy(const PointMatrix& theta, const Eigen::VectorXd& probability, const RandomVector& x);

/// Weighted moments of one marginal against the true ones: mean and standard deviation as relative
/// errors (estimate / true - 1), skewness and excess kurtosis as differences (estimate - true).
struct MomentErrors {
    double mean = 0.0, sd = 0.0, skewness = 0.0, excess_kurtosis = 0.0;
    double largest() const;  ///< max of the four absolute values
};

std::vector<MomentErrors> momentErrors(const PointMatrix& theta, const Eigen::VectorXd& probability,
                                       const RandomVector& x);

/// 1/n each.
Eigen::VectorXd equalWeights(Eigen::Index n);

}  // namespace rubble::sampling
