// Marginal distributions through Boost.Math (uniform, normal, lognormal from mean and CoV).
#include "rubble/sampling/marginal.hpp"

#include <boost/math/distributions/lognormal.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/uniform.hpp>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace rubble::sampling {

namespace bm = boost::math;

namespace {
// Out-of-support arguments give the CDF's limits and the PDF zero instead of Boost's domain errors.
using Policy = bm::policies::policy<bm::policies::domain_error<bm::policies::ignore_error>,
                                    bm::policies::overflow_error<bm::policies::ignore_error>>;
using Uniform = bm::uniform_distribution<double, Policy>;
using Normal = bm::normal_distribution<double, Policy>;
using Lognormal = bm::lognormal_distribution<double, Policy>;

template <class F>
auto visit(Family f, double loc, double scale, F&& fn) {
    switch (f) {
        case Family::uniform: return fn(Uniform(loc, scale));
        case Family::normal: return fn(Normal(loc, scale));
        case Family::lognormal: break;
    }
    return fn(Lognormal(loc, scale));
}

std::string number(double x) {
    std::ostringstream s;
    s << x;
    return s.str();
}
}  // namespace

Marginal::Marginal(std::string name, Family f, double a, double b) : name_(std::move(name)), family_(f), a_(a), b_(b) {
    switch (f) {
        case Family::uniform:
            if (!(std::isfinite(a) && std::isfinite(b) && b > a))
                throw std::invalid_argument(name_ + ": uniform needs finite min < max (got min = " + number(a) +
                                            ", max = " + number(b) + ")");
            loc_ = a, scale_ = b;
            break;
        case Family::normal:
            if (!(std::isfinite(a) && std::isfinite(b) && b > 0))
                throw std::invalid_argument(name_ + ": normal needs a finite mean and sd > 0 (got mean = " + number(a) +
                                            ", sd = " + number(b) + ")");
            loc_ = a, scale_ = b;
            break;
        case Family::lognormal:
            if (!(std::isfinite(a) && a > 0))
                throw std::invalid_argument(name_ + ": lognormal needs a finite mean > 0 (got mean = " + number(a) + ")");
            if (!(std::isfinite(b) && b > 0))
                throw std::invalid_argument(name_ + ": lognormal needs a finite CoV > 0 (got cov = " + number(b) + ")");
            scale_ = std::sqrt(std::log1p(b * b));
            loc_ = std::log(a) - 0.5 * scale_ * scale_;
            break;
    }
}

Marginal Marginal::uniform(std::string name, double min, double max) { return {std::move(name), Family::uniform, min, max}; }
Marginal Marginal::normal(std::string name, double mean, double sd) { return {std::move(name), Family::normal, mean, sd}; }
Marginal Marginal::lognormalMeanCov(std::string name, double mean, double cov) {
    return {std::move(name), Family::lognormal, mean, cov};
}

std::string Marginal::describe() const {
    switch (family_) {
        case Family::uniform: return "uniform(" + number(a_) + ", " + number(b_) + ")";
        case Family::normal: return "normal(mean " + number(a_) + ", sd " + number(b_) + ")";
        case Family::lognormal: break;
    }
    return "lognormal(mean " + number(a_) + ", CoV " + number(b_) + ")";
}

double Marginal::cdf(double x) const {
    return visit(family_, loc_, scale_, [x](const auto& d) {
        const auto [lo, hi] = bm::support(d);
        return x <= lo ? 0.0 : x >= hi ? 1.0 : bm::cdf(d, x);
    });
}

double Marginal::quantile(double u) const {
    return visit(family_, loc_, scale_, [u](const auto& d) {
        const auto [lo, hi] = bm::support(d);
        return u <= 0.0 ? lo : u >= 1.0 ? hi : bm::quantile(d, u);
    });
}

double Marginal::pdf(double x) const {
    return visit(family_, loc_, scale_, [x](const auto& d) {
        const auto [lo, hi] = bm::support(d);
        return x < lo || x > hi ? 0.0 : bm::pdf(d, x);
    });
}

double Marginal::mean() const { return visit(family_, loc_, scale_, [](const auto& d) { return bm::mean(d); }); }
double Marginal::sd() const { return visit(family_, loc_, scale_, [](const auto& d) { return bm::standard_deviation(d); }); }
double Marginal::skewness() const { return visit(family_, loc_, scale_, [](const auto& d) { return bm::skewness(d); }); }
double Marginal::excessKurtosis() const {
    return visit(family_, loc_, scale_, [](const auto& d) { return bm::kurtosis_excess(d); });
}

}  // namespace rubble::sampling
