// Eq. 10-11 by one sort per dimension; tied coordinates share the weight strictly below them.
#include "rubble/sampling/rearrangement.hpp"

#include "rubble/sampling/discrepancy.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace rubble::sampling {

PointMatrix weightedRearrangement(const PointMatrix& theta, const Eigen::VectorXd& p, const RandomVector& x) {
    if (p.size() != theta.rows()) throw std::invalid_argument("one probability per point is needed");
    PointMatrix u(theta.rows(), theta.cols());
    std::vector<Eigen::Index> order(static_cast<std::size_t>(theta.rows()));
    for (Eigen::Index j = 0; j < theta.cols(); ++j) {
        std::iota(order.begin(), order.end(), Eigen::Index{0});
        std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return theta(a, j) < theta(b, j); });
        double below = 0.0;
        for (std::size_t k = 0; k < order.size();) {
            std::size_t end = k;
            double tied = 0.0;
            for (; end < order.size() && theta(order[end], j) == theta(order[k], j); ++end) tied += p(order[end]);
            for (; k < end; ++k) u(order[k], j) = below + 0.5 * p(order[k]);
            below += tied;
        }
    }
    return toPhysical(u, x);
}

PointMatrix midRankRearrangement(const PointMatrix& theta, const RandomVector& x) {
    return weightedRearrangement(theta, equalWeights(theta.rows()), x);
}

}  // namespace rubble::sampling
