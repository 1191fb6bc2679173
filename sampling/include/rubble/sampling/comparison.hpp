// The study's claim put to the test (PAPER.md §3): D_GF, moment errors and time of GF, Sobol, LHS
// and MCS over n, MCS and LHS over many seeds (median and 10th-90th percentiles), every set scored
// both with its natural weights and with Voronoi probabilities.
#pragma once

#include "rubble/sampling/sampler.hpp"

#include <string>
#include <vector>

namespace rubble::sampling {

struct ComparisonOptions {
    std::vector<Eigen::Index> n_values{16, 32, 64, 128, 134, 256, 512};
    int seeds = 50;  ///< MCS and LHS draws per n (GF and unscrambled Sobol are deterministic)
    std::size_t integration_points = std::size_t{1} << 17;
    VoronoiSpace space = VoronoiSpace::standardised;
    LhsVariant lhs = LhsVariant::random;
};

/// Percentiles over the draws of one (method, weights, n).
struct Spread {
    double median = 0.0, p10 = 0.0, p90 = 0.0;
};

struct ComparisonRow {
    std::string method;   ///< gf, sobol, lhs, mcs
    std::string weights;  ///< equal | voronoi (GF: assigned = kept from step 3 | recomputed)
    Eigen::Index n = 0;
    int draws = 0;
    Spread d_gf;
    /// Largest |error| over the marginals, per moment (mean, sd relative; skewness, excess kurtosis absolute).
    Spread mean_error, sd_error, skewness_error, kurtosis_error;
    Spread seconds;  ///< drawing the set and its Voronoi probabilities
};

std::vector<ComparisonRow> compareMethods(const RandomVector& x, const ComparisonOptions& options);

/// The same with an integrator built once by the caller (its space and integration points are used).
std::vector<ComparisonRow> compareMethods(const RandomVector& x, const ComparisonOptions& options,
                                          const VoronoiProbabilities& voronoi);

}  // namespace rubble::sampling
