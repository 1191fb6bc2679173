// Maximum-likelihood lognormal fragility curves (probit on ln x by Fisher scoring; PAPER.md §10, Fig. 13).
#include "rubble/analysis/lognormal_fit.hpp"

#include "rubble/analysis/fit_error.hpp"
#include "rubble/analysis/quote_number.hpp"

#include <boost/math/distributions/normal.hpp>

#include <Eigen/Core>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace rubble::analysis {

namespace {

double normalCdf(double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }
double normalPdf(double z) { return std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi); }

/// ln Phi(z) and ln(1 - Phi(z)) without cancellation in either tail.
double logCdf(double z) { return std::log(0.5 * std::erfc(-z / std::numbers::sqrt2)); }
double logSurvival(double z) { return std::log(0.5 * std::erfc(z / std::numbers::sqrt2)); }

/// The probit index is clamped where Phi(z) underflows; beyond |z| = 37 a case is certain either way.
double clampIndex(double z) { return std::clamp(z, -37.0, 37.0); }

}  // namespace

double normalQuantile(double p) { return boost::math::quantile(boost::math::normal_distribution<double>(), p); }

double LognormalCurve::probability(double x) const { return normalCdf((std::log(x) - mu) / sigma); }

double LognormalCurve::intensityAt(double p) const { return std::exp(mu + sigma * normalQuantile(p)); }

LognormalFit lognormalFit(std::span<const double> x, std::span<const double> y, std::span<const double> weights) {
    if (x.size() != y.size() || x.size() != weights.size())
        throw std::invalid_argument("lognormalFit: x, y and weights differ in length");
    const std::size_t n = x.size();
    std::vector<double> t(n);
    double sum_w = 0.0, sum_wy = 0.0, lo = INFINITY, hi = -INFINITY;
    for (std::size_t i = 0; i < n; ++i) {
        if (!(x[i] > 0.0) || !std::isfinite(x[i]))
            throw std::invalid_argument("lognormalFit: x[" + std::to_string(i) + "] = " + quoteNumber(x[i]) + ": needs x > 0");
        if (!(y[i] >= 0.0 && y[i] <= 1.0))
            throw std::invalid_argument("lognormalFit: y[" + std::to_string(i) + "] = " + quoteNumber(y[i]) + ": not in [0, 1]");
        if (!(weights[i] >= 0.0) || !std::isfinite(weights[i]))
            throw std::invalid_argument("lognormalFit: weight[" + std::to_string(i) + "] = " + quoteNumber(weights[i]));
        t[i] = std::log(x[i]);
        sum_w += weights[i];
        sum_wy += weights[i] * y[i];
        if (weights[i] > 0.0) {
            lo = std::min(lo, t[i]);
            hi = std::max(hi, t[i]);
        }
    }
    if (!(sum_w > 0.0) || sum_wy <= 0.0 || sum_wy >= sum_w)
        throw FitError(std::string("lognormalFit: ") +
                       (!(sum_w > 0.0) ? "no case has weight" : sum_wy <= 0.0 ? "no case reached the state" : "every case reached the state") +
                       ": the curve is not determined");
    if (!(hi > lo)) throw FitError("lognormalFit: every case has the same intensity: the spread is not determined");
    auto logLikelihood = [&](const Eigen::Vector2d& theta) {
        double sum = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            if (weights[i] == 0.0) continue;
            const double z = clampIndex(theta(0) + theta(1) * t[i]);
            sum += weights[i] * (y[i] * logCdf(z) + (1.0 - y[i]) * logSurvival(z));
        }
        return sum;
    };
    // Start: median at the weighted mean ln x, spread a quarter of the range.
    double mean_t = 0.0;
    for (std::size_t i = 0; i < n; ++i) mean_t += weights[i] * t[i] / sum_w;
    const double sigma0 = 0.25 * (hi - lo);
    Eigen::Vector2d theta(-mean_t / sigma0, 1.0 / sigma0);
    double ll = logLikelihood(theta);
    LognormalFit fit;
    Eigen::Matrix2d information = Eigen::Matrix2d::Identity();
    // Beyond this slope the curve is a step narrower than 1e-6 of the intensity range: separation.
    const double beta_max = 1e6 / (hi - lo);
    bool converged = false;
    for (int iteration = 0; iteration < 200 && !converged; ++iteration) {
        fit.iterations = iteration + 1;
        Eigen::Vector2d score = Eigen::Vector2d::Zero();
        information.setZero();
        for (std::size_t i = 0; i < n; ++i) {
            if (weights[i] == 0.0) continue;
            const double z = clampIndex(theta(0) + theta(1) * t[i]);
            const double P = normalCdf(z), Q = 0.5 * std::erfc(z / std::numbers::sqrt2), phi = normalPdf(z);
            if (!(P > 0.0 && Q > 0.0)) continue;  // at the clamp: no information
            const Eigen::Vector2d row(1.0, t[i]);
            score += weights[i] * (y[i] - P) * phi / (P * Q) * row;
            information += weights[i] * phi * phi / (P * Q) * row * row.transpose();
        }
        const Eigen::Vector2d step = information.inverse() * score;
        if (!step.allFinite()) break;
        // Within 1e-6 of the maximum the likelihood no longer resolves the steps (it is flat there to
        // round-off), but the scoring step still points at the maximum: take it and stop.
        if (step.norm() <= 1e-6 * (1.0 + theta.norm())) {
            theta += step;
            ll = logLikelihood(theta);
            converged = true;
            break;
        }
        double scale = 1.0;
        Eigen::Vector2d next = theta + step;
        double ll_next = logLikelihood(next);
        while (!(ll_next >= ll) && scale > 1e-10) {  // step halving: the likelihood never falls
            scale *= 0.5;
            next = theta + scale * step;
            ll_next = logLikelihood(next);
        }
        if (!(ll_next >= ll)) break;
        theta = next;
        ll = ll_next;
        if (std::abs(theta(1)) > beta_max) break;
    }
    if (std::abs(theta(1)) > beta_max || !converged)
        throw FitError("lognormalFit: the cases separate perfectly at x = " + quoteNumber(std::exp(-theta(0) / theta(1))) +
                       " (none on one side reaches the state, all on the other do), so the spread sigma -> 0 is not "
                       "determined");
    if (!(theta(1) > 0.0))
        throw FitError("lognormalFit: the share of cases reaching the state falls as x grows: no lognormal curve fits");
    fit.curve = {-theta(0) / theta(1), 1.0 / theta(1)};
    fit.log_likelihood = ll;
    // Delta method from (alpha, beta) to (mu, sigma) = (-alpha / beta, 1 / beta).
    const Eigen::Matrix2d cov = information.inverse();
    Eigen::Matrix2d jac;
    jac << -1.0 / theta(1), theta(0) / (theta(1) * theta(1)), 0.0, -1.0 / (theta(1) * theta(1));
    const Eigen::Matrix2d cov_ms = jac * cov * jac.transpose();
    fit.se_mu = std::sqrt(cov_ms(0, 0));
    fit.se_sigma = std::sqrt(cov_ms(1, 1));
    return fit;
}

}  // namespace rubble::analysis
