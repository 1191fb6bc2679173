// Weibull vulnerability curve V(x) = 1 - exp(a x^b), a < 0 (PAPER.md §10, Table 8), its inverse, and its
// least-squares fit on the V scale by Levenberg-Marquardt (reference/sampling.md §6).
#pragma once

#include "rubble/analysis/levenberg_marquardt.hpp"

#include <optional>
#include <span>
#include <vector>

namespace rubble::analysis {

struct WeibullCurve {
    double a = -1.0;  ///< < 0
    double b = 1.0;

    double vulnerability(double x) const;
    /// x at which the curve reaches V (0 < V < 1): (ln(1 - V) / a)^(1/b).
    double intensityAt(double V) const;
};

struct WeibullFitOptions {
    /// Start of the iteration; without one, the linearisation ln(-ln(1 - V)) = ln(-a) + b ln x fitted
    /// to the points with 0 < V < 1.
    std::optional<WeibullCurve> start;
    /// Least-squares weight of each point (e.g. 1/sigma_i^2); empty: all 1.
    std::vector<double> weights;
    /// Iteration settings; steps are bounded to 2 in k (u changes at most e^2-fold) and 1 in ln b (b at
    /// most e-fold), which keeps a far start from leaping onto the step-function plateau b -> infinity.
    LmOptions lm = [] {
        LmOptions o;
        o.max_step = Eigen::Vector2d(2.0, 1.0);
        return o;
    }();
};

struct WeibullFit {
    WeibullCurve curve;
    double r2 = 0.0;           ///< 1 - SS_res / SS_tot on V (unweighted)
    double rms = 0.0;          ///< root-mean-square residual on V
    /// Standard errors s^2 (J^T W J)^-1 from the Jacobian at the solution, s^2 = weighted SS / (n - 2):
    /// right when the weighted residuals have equal variance (NaN for 2 points).
    double se_a = 0.0;
    double se_b = 0.0;
    int iterations = 0;        ///< Levenberg-Marquardt iterations
    WeibullCurve start;        ///< where the iteration started
};

/// Fits V = 1 - exp(a x^b). The iteration runs in (k, ln b) with a = -exp(k - b m), m = mean ln x, which
/// keeps a < 0 < b and decorrelates the two parameters. Throws FitError when the data cannot determine
/// the curve (all V = 0; fewer than two points with 0 < V < 1 at different x; all V equal; V not rising
/// with x) or the iteration does not converge, and std::invalid_argument for x <= 0, non-finite values,
/// mismatched sizes or a start outside a < 0 < b.
WeibullFit weibullFit(std::span<const double> x, std::span<const double> V, const WeibullFitOptions& options = {});

}  // namespace rubble::analysis
