// One random variable's marginal distribution: uniform (min, max), normal (mean, sd) or lognormal
// given its mean and coefficient of variation (sigma_ln^2 = ln(1 + CoV^2), mu_ln = ln mean - sigma_ln^2/2),
// with CDF, inverse CDF (Eq. 9), PDF and the first four moments (Boost.Math).
#pragma once

#include <string>

namespace rubble::sampling {

enum class Family { uniform, normal, lognormal };

class Marginal {
public:
    static Marginal uniform(std::string name, double min, double max);
    static Marginal normal(std::string name, double mean, double sd);
    static Marginal lognormalMeanCov(std::string name, double mean, double cov);

    const std::string& name() const { return name_; }
    Family family() const { return family_; }
    /// Human-readable parameters, e.g. "uniform(1, 12)" or "lognormal(mean 1800, CoV 0.05)".
    std::string describe() const;

    double cdf(double x) const;
    double quantile(double u) const;  ///< inverse CDF, u in (0, 1); the support's ends at u = 0, 1
    double pdf(double x) const;

    double mean() const;
    double sd() const;
    double skewness() const;
    double excessKurtosis() const;

    /// Parameters as given: (min, max), (mean, sd) or (mean, CoV).
    double first() const { return a_; }
    double second() const { return b_; }

private:
    Marginal(std::string name, Family f, double a, double b);
    std::string name_;
    Family family_;
    double a_, b_;          // as given
    double loc_, scale_;    // Boost.Math's parameters: (min, max), (mean, sd), (mu_ln, sigma_ln)
};

}  // namespace rubble::sampling
