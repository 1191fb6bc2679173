// LOESS (Cleveland 1979; Cleveland & Devlin 1988): tricube weights over the q = floor(span n) nearest
// cases, local weighted least squares of degree 1 or 2 solved by column-pivoted QR, centred at the point.
#include "rubble/analysis/loess_surface.hpp"

#include "rubble/analysis/fit_error.hpp"
#include "rubble/analysis/quote_number.hpp"

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace rubble::analysis {

std::string_view normalisationName(LoessNormalisation n) {
    switch (n) {
        case LoessNormalisation::none: return "none";
        case LoessNormalisation::std_dev: return "std";
        case LoessNormalisation::range: return "range";
    }
    return "?";
}

std::optional<LoessNormalisation> normalisationFromName(std::string_view name) {
    for (LoessNormalisation n : {LoessNormalisation::none, LoessNormalisation::std_dev, LoessNormalisation::range})
        if (normalisationName(n) == name) return n;
    return std::nullopt;
}

namespace {

int termCount(int degree) { return degree == 1 ? 3 : 6; }

/// Neighbours in a neighbourhood of `n` cases with span alpha (the q-th nearest gets weight 0); the
/// relative 1e-12 keeps span = q / n from rounding down to q - 1.
std::size_t neighbourhoodSize(double span, std::size_t n) {
    if (span >= 1.0) return n;
    return static_cast<std::size_t>(std::floor(span * static_cast<double>(n) * (1.0 + 1e-12)));
}

std::size_t neededNeighbours(int degree) { return static_cast<std::size_t>(termCount(degree)) + 1; }

double scaleOf(std::span<const double> x, LoessNormalisation normalisation, const char* name) {
    if (normalisation == LoessNormalisation::none) return 1.0;
    double s = 0.0;
    if (normalisation == LoessNormalisation::range) {
        const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
        s = *hi - *lo;
    } else {
        const double mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
        double ss = 0.0;
        for (double value : x) ss += (value - mean) * (value - mean);
        s = std::sqrt(ss / static_cast<double>(x.size() - 1));
    }
    if (!(s > 0.0))
        throw std::invalid_argument(std::string("LOESS: every case has the same ") + name +
                                    ": cannot normalise it (use normalisation none, or vary it)");
    return s;
}

}  // namespace

double loessMinimumSpan(int degree, std::size_t cases) {
    const std::size_t needed = neededNeighbours(degree);
    if (cases < 2 || cases - 1 < needed) return INFINITY;
    return static_cast<double>(needed) / static_cast<double>(cases - 1);
}

LoessSurface::LoessSurface(std::span<const double> h, std::span<const double> v, std::span<const double> values,
                           const LoessOptions& options)
    : values_(values.begin(), values.end()), options_(options) {
    if (h.size() != v.size() || h.size() != values.size())
        throw std::invalid_argument("LOESS: h, v and values differ in length");
    if (options.degree != 1 && options.degree != 2)
        throw std::invalid_argument("LOESS: degree " + std::to_string(options.degree) + ": must be 1 or 2");
    if (!(options.span > 0.0) || !std::isfinite(options.span))
        throw std::invalid_argument("LOESS: span " + quoteNumber(options.span) + ": must be positive");
    for (std::size_t i = 0; i < h.size(); ++i)
        if (!std::isfinite(h[i]) || !std::isfinite(v[i]) || !std::isfinite(values[i]))
            throw std::invalid_argument("LOESS: case " + std::to_string(i) + " is not finite");
    const std::size_t n = h.size();
    const std::size_t needed = neededNeighbours(options.degree);
    // Leave-one-out fits use n - 1 cases, so that is what has to suffice.
    const std::size_t q = n < 2 ? 0 : neighbourhoodSize(options.span, n - 1);
    if (q < needed) {
        const double minimum = loessMinimumSpan(options.degree, n);
        throw std::invalid_argument("LOESS: span " + quoteNumber(options.span) + " of " + std::to_string(n) +
                                    " cases gives neighbourhoods of " + std::to_string(q) + "; degree " +
                                    std::to_string(options.degree) + " needs at least " + std::to_string(needed) +
                                    (std::isfinite(minimum) ? " (span >= " + quoteNumber(minimum) + ")"
                                                            : " (more cases, or degree 1)"));
    }
    scale_ = {scaleOf(h, options.normalisation, "h"), scaleOf(v, options.normalisation, "v")};
    points_.reserve(n);
    for (std::size_t i = 0; i < n; ++i) points_.emplace_back(h[i] / scale_(0), v[i] / scale_(1));
}

std::vector<double> LoessSurface::weightsAt(const Eigen::Vector2d& at, std::optional<std::size_t> excluded) const {
    const std::size_t n = points_.size();
    std::vector<double> distance(n);
    std::vector<double> sorted;
    sorted.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        distance[i] = (points_[i] - at).norm();
        if (i != excluded) sorted.push_back(distance[i]);
    }
    const std::size_t q = neighbourhoodSize(options_.span, sorted.size());
    double d_max = 0.0;
    if (options_.span >= 1.0) {
        d_max = *std::max_element(sorted.begin(), sorted.end()) * std::sqrt(options_.span);
    } else {
        std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(q - 1), sorted.end());
        d_max = sorted[q - 1];
    }
    std::vector<double> w(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        if (i == excluded || !(distance[i] < d_max)) continue;
        const double u = distance[i] / d_max;
        const double one_minus = 1.0 - u * u * u;
        w[i] = one_minus * one_minus * one_minus;
    }
    return w;
}

double LoessSurface::fitAt(const Eigen::Vector2d& at, std::optional<std::size_t> excluded) const {
    const std::vector<double> w = weightsAt(at, excluded);
    const int terms = termCount(options_.degree);
    std::vector<std::size_t> used;
    for (std::size_t i = 0; i < w.size(); ++i)
        if (w[i] > 0.0) used.push_back(i);
    Eigen::MatrixXd X(static_cast<Eigen::Index>(used.size()), terms);
    Eigen::VectorXd y(static_cast<Eigen::Index>(used.size()));
    for (std::size_t r = 0; r < used.size(); ++r) {
        const std::size_t i = used[r];
        const double sw = std::sqrt(w[i]);
        const double dx = points_[i](0) - at(0), dy = points_[i](1) - at(1);
        const auto row = static_cast<Eigen::Index>(r);
        X(row, 0) = sw;
        X(row, 1) = sw * dx;
        X(row, 2) = sw * dy;
        if (terms == 6) {
            X(row, 3) = sw * dx * dx;
            X(row, 4) = sw * dx * dy;
            X(row, 5) = sw * dy * dy;
        }
        y(row) = sw * values_[i];
    }
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X);
    qr.setThreshold(1e-10);
    if (qr.rank() < terms)
        throw FitError("LOESS: the neighbourhood of (h, v) = (" + quoteNumber(at(0) * scale_(0)) + ", " +
                       quoteNumber(at(1) * scale_(1)) + ") is degenerate for degree " + std::to_string(options_.degree) +
                       " (" + std::to_string(used.size()) + " cases with weight > 0): raise the span");
    // Centred at the point, the fit's value there is the constant term.
    return qr.solve(y)(0);
}

double LoessSurface::evaluate(double h, double v) const { return fitAt({h / scale_(0), v / scale_(1)}, std::nullopt); }

std::vector<double> LoessSurface::weights(double h, double v) const {
    return weightsAt({h / scale_(0), v / scale_(1)}, std::nullopt);
}

double LoessSurface::leaveOneOutRmse() const {
    double ss = 0.0;
    for (std::size_t i = 0; i < points_.size(); ++i) {
        const double e = fitAt(points_[i], i) - values_[i];
        ss += e * e;
    }
    return std::sqrt(ss / static_cast<double>(points_.size()));
}

double LoessSurface::fittedR2() const {
    const double mean = std::accumulate(values_.begin(), values_.end(), 0.0) / static_cast<double>(values_.size());
    double ss_res = 0.0, ss_tot = 0.0;
    for (std::size_t i = 0; i < points_.size(); ++i) {
        const double e = fitAt(points_[i], std::nullopt) - values_[i];
        ss_res += e * e;
        ss_tot += (values_[i] - mean) * (values_[i] - mean);
    }
    return 1.0 - ss_res / ss_tot;
}

std::vector<double> evaluateOnGrid(const LoessSurface& surface, const SurfaceGrid& grid) {
    std::vector<double> values(static_cast<std::size_t>(grid.nh) * static_cast<std::size_t>(grid.nv));
    for (int j = 0; j < grid.nv; ++j)
        for (int i = 0; i < grid.nh; ++i)
            values[static_cast<std::size_t>(j) * static_cast<std::size_t>(grid.nh) + static_cast<std::size_t>(i)] =
                surface.evaluate(grid.h(i), grid.v(j));
    return values;
}

}  // namespace rubble::analysis
