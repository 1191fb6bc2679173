// Assigned probabilities (Eq. 3): P_q = mass of the Voronoi cell of theta_q under the joint PDF,
// estimated by sending integration points of the joint distribution to their nearest point
// (CGAL k-d tree). The cells live in the standardised space z = (theta - mu) / sigma (the authors'
// choice) or in the unit cube u = F(theta) (cell mass = cell volume). Integration points: Sobol
// indices [2^20, 2^20 + M) mapped by F^-1, so they never touch 0 or 1 and match SciPy's fast_forward(2^20).
#pragma once

#include "rubble/sampling/random_vector.hpp"

#include <Eigen/Core>

#include <cstddef>

namespace rubble::sampling {

enum class VoronoiSpace { standardised, unit_cube };

class VoronoiProbabilities {
public:
    VoronoiProbabilities(RandomVector x, VoronoiSpace space, std::size_t integration_points);

    /// P_q = (integration points nearest to theta_q) / M; a cell that catches none gets 0.
    Eigen::VectorXd operator()(const PointMatrix& theta) const;

    std::size_t integrationPoints() const { return static_cast<std::size_t>(cloud_.rows()); }
    VoronoiSpace space() const { return space_; }

private:
    PointMatrix toSpace(const PointMatrix& theta) const;
    RandomVector x_;
    VoronoiSpace space_;
    PointMatrix cloud_;  // integration points in the cell space, one per row
};

/// Index of the nearest site of each query by brute force (the reference the k-d tree is tested against).
std::vector<Eigen::Index> nearestSiteBruteForce(const PointMatrix& sites, const PointMatrix& queries);

}  // namespace rubble::sampling
