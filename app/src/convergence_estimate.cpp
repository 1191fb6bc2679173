// Richardson extrapolation with the observed order for any refinement ratios (Celik et al. 2008,
// Eqs. 1-4: p = |ln|e32/e21| + ln((r21^p - s)/(r32^p - s))| / ln r21 by fixed-point iteration),
// log-log slopes by least squares, and the cheapest run within an error budget.
#include "rubble/app/convergence_estimate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace rubble::app {

std::optional<Richardson> richardson(const std::vector<double>& h, const std::vector<double>& q) {
    if (h.size() != 3 || q.size() != 3) throw std::invalid_argument("richardson: needs exactly three runs");
    std::array<std::size_t, 3> by{0, 1, 2};
    std::sort(by.begin(), by.end(), [&](std::size_t a, std::size_t b) { return h[a] < h[b]; });
    const double h1 = h[by[0]], h2 = h[by[1]], h3 = h[by[2]];  // fine to coarse
    const double q1 = q[by[0]], q2 = q[by[1]], q3 = q[by[2]];
    if (!(h1 > 0.0 && h1 < h2 && h2 < h3)) return std::nullopt;
    const double e21 = q2 - q1, e32 = q3 - q2;
    if (e21 == 0.0 || e32 == 0.0 || (e21 > 0.0) != (e32 > 0.0)) return std::nullopt;  // converged or oscillatory
    const double r21 = h2 / h1, r32 = h3 / h2, ratio = std::abs(e32 / e21);
    double p = std::log(ratio) / std::log(r21);
    for (int it = 0; it < 200; ++it) {
        if (!(p > 0.05 && p < 20.0)) return std::nullopt;
        const double next = std::abs(std::log(ratio) + std::log((std::pow(r21, p) - 1.0) / (std::pow(r32, p) - 1.0))) / std::log(r21);
        if (std::abs(next - p) < 1e-12 * std::max(1.0, p)) {
            p = next;
            const double rp = std::pow(r21, p);
            return Richardson{(rp * q1 - q2) / (rp - 1.0), p};
        }
        p = next;
    }
    return std::nullopt;
}

std::optional<double> logLogSlope(const std::vector<double>& x, const std::vector<double>& y) {
    std::vector<double> lx, ly;
    for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i)
        if (x[i] > 0.0 && y[i] > 0.0) {
            lx.push_back(std::log(x[i]));
            ly.push_back(std::log(y[i]));
        }
    if (lx.size() < 2) return std::nullopt;
    const double n = static_cast<double>(lx.size());
    const double mx = std::accumulate(lx.begin(), lx.end(), 0.0) / n, my = std::accumulate(ly.begin(), ly.end(), 0.0) / n;
    double sxx = 0.0, sxy = 0.0;
    for (std::size_t i = 0; i < lx.size(); ++i) {
        sxx += (lx[i] - mx) * (lx[i] - mx);
        sxy += (lx[i] - mx) * (ly[i] - my);
    }
    if (sxx == 0.0) return std::nullopt;
    return sxy / sxx;
}

double relativeError(double q, double reference) {
    const double d = std::abs(q - reference);
    return reference == 0.0 ? d : d / std::abs(reference);
}

std::optional<std::size_t> cheapestWithin(const std::vector<double>& cost, const std::vector<std::vector<double>>& errors,
                                          double budget) {
    std::optional<std::size_t> best;
    for (std::size_t i = 0; i < std::min(cost.size(), errors.size()); ++i) {
        if (errors[i].empty()) continue;
        if (!std::all_of(errors[i].begin(), errors[i].end(), [&](double e) { return e <= budget; })) continue;
        if (!best || cost[i] < cost[*best]) best = i;
    }
    return best;
}

}  // namespace rubble::app
