// The GF strategy's rank rearrangements: Eq. 11, theta'_qj = F_j^-1( sum_k P_k I(theta_kj < theta_qj) + P_q / 2 ),
// with the point's own probability in the half-weight (the centre of the weighted ECDF's jump);
// Eq. 10 is the equal-weight case F_j^-1((rank - 1/2) / n). Ranks (the copula) are kept.
#pragma once

#include "rubble/sampling/random_vector.hpp"

namespace rubble::sampling {

PointMatrix weightedRearrangement(const PointMatrix& theta, const Eigen::VectorXd& probability, const RandomVector& x);

/// Eq. 10.
PointMatrix midRankRearrangement(const PointMatrix& theta, const RandomVector& x);

}  // namespace rubble::sampling
