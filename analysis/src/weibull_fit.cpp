// Weibull vulnerability curves (PAPER.md §10): V = 1 - exp(a x^b) by Levenberg-Marquardt, R^2 on V.
#include "rubble/analysis/weibull_fit.hpp"

#include "rubble/analysis/fit_error.hpp"
#include "rubble/analysis/quote_number.hpp"

#include <Eigen/LU>

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

namespace rubble::analysis {

double WeibullCurve::vulnerability(double x) const { return 1.0 - std::exp(a * std::pow(x, b)); }

double WeibullCurve::intensityAt(double V) const { return std::pow(std::log1p(-V) / a, 1.0 / b); }

namespace {

void checkInput(std::span<const double> x, std::span<const double> V, const WeibullFitOptions& options) {
    if (x.size() != V.size())
        throw std::invalid_argument("weibullFit: " + std::to_string(x.size()) + " intensities but " +
                                    std::to_string(V.size()) + " vulnerability values");
    if (!options.weights.empty() && options.weights.size() != x.size())
        throw std::invalid_argument("weibullFit: " + std::to_string(options.weights.size()) + " weights for " +
                                    std::to_string(x.size()) + " points");
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (!std::isfinite(x[i]) || x[i] <= 0.0)
            throw std::invalid_argument("weibullFit: intensity x[" + std::to_string(i) + "] = " + quoteNumber(x[i]) +
                                        ": V = 1 - exp(a x^b) needs x > 0");
        if (!std::isfinite(V[i]))
            throw std::invalid_argument("weibullFit: V[" + std::to_string(i) + "] = " + quoteNumber(V[i]) + " is not finite");
        if (!options.weights.empty() && !(options.weights[i] > 0.0 && std::isfinite(options.weights[i])))
            throw std::invalid_argument("weibullFit: weight[" + std::to_string(i) + "] = " + quoteNumber(options.weights[i]) +
                                        " must be positive");
    }
}

/// Refuses data that cannot determine a and b, saying why.
void checkDetermined(std::span<const double> x, std::span<const double> V) {
    const std::string n = std::to_string(V.size());
    bool all_zero = true, all_equal = true;
    std::set<double> interior_x;
    for (std::size_t i = 0; i < V.size(); ++i) {
        all_zero = all_zero && V[i] == 0.0;
        all_equal = all_equal && V[i] == V[0];
        if (V[i] > 0.0 && V[i] < 1.0) interior_x.insert(x[i]);
    }
    if (V.empty()) throw FitError("weibullFit: no points to fit");
    if (all_zero)
        throw FitError("weibullFit: all " + n +
                       " vulnerability values are 0 (no damage), so V = 1 - exp(a x^b) does not determine a and b; "
                       "the data need damaged cases (0 < V < 1)");
    if (all_equal)
        throw FitError("weibullFit: all " + n + " vulnerability values equal " + quoteNumber(V[0]) +
                       ", so a and b are not determined");
    if (interior_x.size() < 2)
        throw FitError("weibullFit: only " + std::to_string(interior_x.size()) + " of " + n +
                       " points have 0 < V < 1 (at different x); a and b need at least two");
}

/// Linearised start: ln(-ln(1 - V)) = ln(-a) + b ln x by least squares over the points with 0 < V < 1.
WeibullCurve linearisedStart(std::span<const double> x, std::span<const double> V) {
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (!(V[i] > 0.0 && V[i] < 1.0)) continue;
        const double lx = std::log(x[i]), ly = std::log(-std::log1p(-V[i]));
        n += 1;
        sx += lx;
        sy += ly;
        sxx += lx * lx;
        sxy += lx * ly;
    }
    const double b = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    const double ln_minus_a = (sy - b * sx) / n;
    return {-std::exp(ln_minus_a), b};
}

}  // namespace

WeibullFit weibullFit(std::span<const double> x, std::span<const double> V, const WeibullFitOptions& options) {
    checkInput(x, V, options);
    checkDetermined(x, V);
    const std::size_t n = x.size();
    Eigen::VectorXd log_x(n), sqrt_w = Eigen::VectorXd::Ones(n);
    for (std::size_t i = 0; i < n; ++i) {
        log_x(i) = std::log(x[i]);
        if (!options.weights.empty()) sqrt_w(i) = std::sqrt(options.weights[i]);
    }
    const double m = log_x.mean();
    const WeibullCurve start = options.start ? *options.start : linearisedStart(x, V);
    if (!options.start && !(start.b > 0.0))
        throw FitError("weibullFit: the vulnerability values do not rise with x (linearised b = " + quoteNumber(start.b) +
                       "), so no curve V = 1 - exp(a x^b) with b > 0 fits them");
    if (!(start.a < 0.0) || !(start.b > 0.0) || !std::isfinite(start.a) || !std::isfinite(start.b))
        throw std::invalid_argument("weibullFit: start a = " + quoteNumber(start.a) + ", b = " + quoteNumber(start.b) +
                                    ": needs a < 0 < b, both finite");
    // p = (k, ln b): u_i = exp(k + b (ln x_i - m)) = -a x_i^b;  V_i = 1 - exp(-u_i).
    const ResidualModel model = [&](const Eigen::VectorXd& p, Eigen::VectorXd& r, Eigen::MatrixXd& J) {
        r.resize(n);
        J.resize(n, 2);
        const double b = std::exp(p(1));
        for (std::size_t i = 0; i < n; ++i) {
            const double t = log_x(i) - m;
            const double u = std::exp(p(0) + b * t);
            const double survival = std::exp(-u);
            r(i) = sqrt_w(i) * ((1.0 - survival) - V[i]);
            J(i, 0) = sqrt_w(i) * survival * u;
            J(i, 1) = sqrt_w(i) * survival * u * t * b;
        }
    };
    Eigen::VectorXd p0(2);
    p0 << std::log(-start.a) + start.b * m, std::log(start.b);
    const LmResult lm = levenbergMarquardt(model, p0, options.lm);
    if (!lm.converged)
        throw FitError("weibullFit: Levenberg-Marquardt did not converge from a = " + quoteNumber(start.a) +
                       ", b = " + quoteNumber(start.b) + " (" +
                       (lm.stop == LmStop::singular ? std::string("the curve saturates: a parameter no longer moves it")
                                                    : std::to_string(lm.iterations) + " iterations") +
                       "); start nearer the data or leave the start to the linearisation");
    const double k = lm.parameters(0), b = std::exp(lm.parameters(1));
    WeibullFit fit;
    fit.curve = {-std::exp(k - b * m), b};
    fit.start = start;
    fit.iterations = lm.iterations;
    double mean_V = 0.0;
    for (double value : V) mean_V += value;
    mean_V /= static_cast<double>(n);
    double ss_res = 0.0, ss_tot = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double e = fit.curve.vulnerability(x[i]) - V[i];
        ss_res += e * e;
        ss_tot += (V[i] - mean_V) * (V[i] - mean_V);
    }
    fit.r2 = 1.0 - ss_res / ss_tot;
    fit.rms = std::sqrt(ss_res / static_cast<double>(n));
    // Covariance of the parameters: s^2 (J^T J)^-1 with s^2 = weighted SS / (n - 2), mapped to (a, b).
    if (n > 2) {
        const double s2 = 2.0 * lm.cost / static_cast<double>(n - 2);
        const Eigen::Matrix2d cov = s2 * (lm.jacobian.transpose() * lm.jacobian).inverse();
        // (k, beta = ln b): ln(-a) = k - m e^beta, b = e^beta.
        const double a = fit.curve.a, mb = m * b;
        fit.se_a = std::abs(a) * std::sqrt(cov(0, 0) - 2.0 * mb * cov(0, 1) + mb * mb * cov(1, 1));
        fit.se_b = b * std::sqrt(cov(1, 1));
    } else {
        fit.se_a = fit.se_b = std::nan("");
    }
    return fit;
}

}  // namespace rubble::analysis
