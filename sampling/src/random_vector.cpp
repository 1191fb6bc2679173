// Maps between physical, probability and standardised coordinates of independent marginals.
#include "rubble/sampling/random_vector.hpp"

#include <stdexcept>

namespace rubble::sampling {

namespace {
template <class F>
PointMatrix mapColumns(const PointMatrix& a, const RandomVector& x, F&& f) {
    if (a.cols() != static_cast<Eigen::Index>(x.size()))
        throw std::invalid_argument("point set has " + std::to_string(a.cols()) + " coordinates, the random vector " +
                                    std::to_string(x.size()));
    PointMatrix b(a.rows(), a.cols());
    for (Eigen::Index j = 0; j < a.cols(); ++j) {
        const Marginal& m = x[static_cast<std::size_t>(j)];
        for (Eigen::Index q = 0; q < a.rows(); ++q) b(q, j) = f(m, a(q, j));
    }
    return b;
}
}  // namespace

RandomVector studyVariables() {
    return {Marginal::uniform("v", 1.0, 12.0), Marginal::uniform("h", 1.0, 5.9),
            Marginal::lognormalMeanCov("rho", 1800.0, 0.05)};
}

PointMatrix toPhysical(const PointMatrix& u, const RandomVector& x) {
    return mapColumns(u, x, [](const Marginal& m, double v) { return m.quantile(v); });
}

PointMatrix toProbability(const PointMatrix& theta, const RandomVector& x) {
    return mapColumns(theta, x, [](const Marginal& m, double v) { return m.cdf(v); });
}

PointMatrix toStandardised(const PointMatrix& theta, const RandomVector& x) {
    return mapColumns(theta, x, [](const Marginal& m, double v) { return (v - m.mean()) / m.sd(); });
}

}  // namespace rubble::sampling
