// Point sets in the unit cube (0,1)^d, one row per point: Monte Carlo; Latin hypercube
// u_qj = (pi_j(q) - xi_qj) / n (McKay, Beckman & Conover 1979; xi = 1/2 when centred); Sobol in
// Gray-code order with Joe-Kuo 6.21201 direction numbers (Boost.Random), optionally scrambled by a
// random linear matrix scramble plus digital shift (Matousek 1998). Deterministic for a seed.
#pragma once

#include <Eigen/Core>

#include <cstdint>

namespace rubble::sampling {

/// Row-major n x d: one point per row.
using PointMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

PointMatrix monteCarloPoints(Eigen::Index n, int dimensions, std::uint64_t seed);

enum class LhsVariant { random, centred };
PointMatrix latinHypercubePoints(Eigen::Index n, int dimensions, std::uint64_t seed, LhsVariant variant);

struct SobolOptions {
    /// Points skipped after the origin. The origin (index 0) is always skipped, as Boost does, so
    /// the first point is index skip + 1: (1/2, 1/2, ...) when skip = 0.
    std::uint64_t skip = 0;
    bool scramble = false;  ///< linear matrix scramble + digital shift, drawn from `seed`
    std::uint64_t seed = 0;
};
PointMatrix sobolPoints(Eigen::Index n, int dimensions, const SobolOptions& options);

/// Sobol points with indices [first, first + n) (first >= 1), unscrambled: the integration points.
PointMatrix sobolRange(std::uint64_t first, Eigen::Index n, int dimensions);

}  // namespace rubble::sampling
