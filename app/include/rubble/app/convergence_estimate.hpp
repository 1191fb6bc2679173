// Error against resolution for `rubble convergence`: the Richardson extrapolation of the three
// finest runs with the observed order from their differences (Celik et al. 2008, J. Fluids Eng.
// 130, 078001, Eqs. 1-4, for any refinement ratios), the least-squares slopes of log |error|
// against log h and against log run time, and the cheapest run within an error budget.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace rubble::app {

/// Richardson extrapolation of q(h) from three runs, h_fine < h_mid < h_coarse.
struct Richardson {
    double value = 0.0;  ///< the extrapolated q at h -> 0
    double order = 0.0;  ///< observed order p of q(h) = q0 + C h^p
};

/// The extrapolation from (h, q) of three runs in any order. Empty when it does not apply: the
/// differences change sign (oscillatory convergence), one of them is zero, two h are equal, or the
/// order iteration does not settle in (0.05, 20). Throws std::invalid_argument for sizes other than 3.
std::optional<Richardson> richardson(const std::vector<double>& h, const std::vector<double>& q);

/// Least-squares slope of log y against log x over the points with x > 0 and y > 0; empty with
/// fewer than two such points or all x equal.
std::optional<double> logLogSlope(const std::vector<double>& x, const std::vector<double>& y);

/// |q - reference| / |reference|, or |q - reference| when the reference is 0.
double relativeError(double q, double reference);

/// Index of the run with the least cost whose errors (one row per run, one column per quantity)
/// are all within budget; empty when none is. Runs with an empty error row (failed) never count.
std::optional<std::size_t> cheapestWithin(const std::vector<double>& cost, const std::vector<std::vector<double>>& errors,
                                          double budget);

}  // namespace rubble::app
