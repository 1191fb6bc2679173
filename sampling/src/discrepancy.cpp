// D_GF (Eq. 6) from both one-sided limits of the weighted empirical CDF; weighted moment errors.
#include "rubble/sampling/discrepancy.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace rubble::sampling {

namespace {
void checkWeights(const PointMatrix& theta, const Eigen::VectorXd& p, const RandomVector& x) {
    if (p.size() != theta.rows()) throw std::invalid_argument("one probability per point is needed");
    if (theta.cols() != static_cast<Eigen::Index>(x.size()))
        throw std::invalid_argument("point set and random vector differ in dimension");
}
}  // namespace

Discrepancy gfDiscrepancy(const PointMatrix& theta, const Eigen::VectorXd& p, const RandomVector& x) {
    checkWeights(theta, p, x);
    const Eigen::Index n = theta.rows();
    Discrepancy d;
    std::vector<Eigen::Index> order(static_cast<std::size_t>(n));
    for (Eigen::Index j = 0; j < theta.cols(); ++j) {
        const Marginal& m = x[static_cast<std::size_t>(j)];
        std::iota(order.begin(), order.end(), Eigen::Index{0});
        std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return theta(a, j) < theta(b, j); });
        double below = 0.0, sup = 0.0;  // below: weight of the points left of the current coordinate
        for (std::size_t k = 0; k < order.size();) {
            const double at = theta(order[k], j);
            double jump = 0.0;
            for (; k < order.size() && theta(order[k], j) == at; ++k) jump += p(order[k]);
            const double f = m.cdf(at);
            sup = std::max({sup, std::abs(f - below), std::abs(below + jump - f)});  // left and right limits
            below += jump;
        }
        sup = std::max(sup, std::abs(below - 1.0));  // beyond the last point F -> 1
        d.per_dimension.push_back(sup);
        d.d_gf = std::max(d.d_gf, sup);
    }
    return d;
}

double MomentErrors::largest() const {
    return std::max({std::abs(mean), std::abs(sd), std::abs(skewness), std::abs(excess_kurtosis)});
}

std::vector<MomentErrors> momentErrors(const PointMatrix& theta, const Eigen::VectorXd& p, const RandomVector& x) {
    checkWeights(theta, p, x);
    double total = 0.0;
    for (Eigen::Index q = 0; q < p.size(); ++q) total += p(q);
    std::vector<MomentErrors> errors;
    for (Eigen::Index j = 0; j < theta.cols(); ++j) {
        const Marginal& m = x[static_cast<std::size_t>(j)];
        double mean = 0.0;
        for (Eigen::Index q = 0; q < theta.rows(); ++q) mean += p(q) * theta(q, j);
        mean /= total;
        double m2 = 0.0, m3 = 0.0, m4 = 0.0;
        for (Eigen::Index q = 0; q < theta.rows(); ++q) {
            const double e = theta(q, j) - mean, e2 = e * e;
            m2 += p(q) * e2;
            m3 += p(q) * e2 * e;
            m4 += p(q) * e2 * e2;
        }
        m2 /= total, m3 /= total, m4 /= total;
        const double sd = std::sqrt(m2);
        errors.push_back({mean / m.mean() - 1.0, sd / m.sd() - 1.0, m3 / (m2 * sd) - m.skewness(),
                          m4 / (m2 * m2) - 3.0 - m.excessKurtosis()});
    }
    return errors;
}

Eigen::VectorXd equalWeights(Eigen::Index n) { return Eigen::VectorXd::Constant(n, 1.0 / static_cast<double>(n)); }

}  // namespace rubble::sampling
