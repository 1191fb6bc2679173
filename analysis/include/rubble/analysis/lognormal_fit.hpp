// Lognormal fragility curve P(x) = Phi((ln x - mu) / sigma) fitted to the cases by maximum likelihood
// (probit regression on ln x, Fisher scoring; Baker 2015, Earthq. Spectra 31:579) — the curves of Fig. 13.
#pragma once

#include <span>

namespace rubble::analysis {

struct LognormalCurve {
    double mu = 0.0;     ///< median ln x
    double sigma = 1.0;  ///< > 0

    double probability(double x) const;
    /// x at which the curve reaches p (0 < p < 1): exp(mu + sigma Phi^-1(p)).
    double intensityAt(double p) const;
};

struct LognormalFit {
    LognormalCurve curve;
    double log_likelihood = 0.0;
    double se_mu = 0.0, se_sigma = 0.0;  ///< from the inverse Fisher information
    int iterations = 0;
};

/// Maximises sum_i w_i [y_i ln P(x_i) + (1 - y_i) ln(1 - P(x_i))]: y_i = 1 where case i reached the
/// state (fractions in [0, 1] are allowed), w_i its weight (1, or its assigned probability). In
/// (alpha, beta) = (-mu / sigma, 1 / sigma) the log-likelihood is concave, so Fisher scoring with step
/// halving climbs to the maximum from any start. Throws FitError when the cases do not determine the
/// curve: all y equal, or cases that separate perfectly (every case below some x is 0, every case
/// above it 1, so sigma -> 0); std::invalid_argument for x <= 0, y outside [0, 1] or negative weights.
LognormalFit lognormalFit(std::span<const double> x, std::span<const double> y, std::span<const double> weights);

/// Phi^-1(p), the standard normal quantile.
double normalQuantile(double p);

}  // namespace rubble::analysis
