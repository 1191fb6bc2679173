// SYNTHETIC campaign for the analysis tests and the `rubble analyze` demo: the study's random variables
// (Table 5) with made-up responses (power laws in the impact load rho v^2 h times lognormal scatter).
// These are NOT simulation results; every table written from them says so in its first line.
#pragma once

#include "rubble/analysis/impact_case.hpp"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace rubble::test {

/// Uniform (0, 1) and standard normal draws from std::mt19937, whose output the standard fixes, so the
/// data are the same with any standard library.
class PortableRandom {
public:
    explicit PortableRandom(std::uint32_t seed) : engine_(seed) {}
    double uniform() { return (static_cast<double>(engine_()) + 0.5) / 4294967296.0; }
    double normal() {  // Box-Muller
        const double u1 = uniform(), u2 = uniform();
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
    }
    std::size_t below(std::size_t n) { return static_cast<std::size_t>(uniform() * static_cast<double>(n)); }

private:
    std::mt19937 engine_;
};

struct SyntheticCampaign {
    std::size_t cases = 134;   ///< the study's sample count
    std::uint32_t seed = 1;
    double scatter = 0.25;     ///< standard deviation of the lognormal scatter of each response
};

/// Latin-hypercube v ~ U(1, 12) m/s, h ~ U(1, 5.9) m, rho ~ lognormal(mean 1800, CoV 5 %), and responses
///   drift = 2.5e-5 (F / 1 kN/m)^1.05,  D_wall = 6e-5 v^2 h,  D_column = 2e-6 (v^2 h)^1.9   (SI units)
/// with F = rho v^2 h the impact load per metre of width, each times exp(scatter * N(0, 1)). The
/// constants put the Table 7 thresholds inside the sampled range, so every damage state occurs.
inline std::vector<analysis::ImpactCase> syntheticCampaign(const SyntheticCampaign& s = {}) {
    PortableRandom random(s.seed);
    const std::size_t n = s.cases;
    std::vector<std::size_t> rank_v(n), rank_h(n);
    for (std::size_t i = 0; i < n; ++i) rank_v[i] = rank_h[i] = i;
    for (std::vector<std::size_t>* ranks : {&rank_v, &rank_h})
        for (std::size_t i = n; i > 1; --i) std::swap((*ranks)[i - 1], (*ranks)[random.below(i)]);  // Fisher-Yates
    const double sigma_ln = std::sqrt(std::log(1.0 + 0.05 * 0.05)), mu_ln = std::log(1800.0) - 0.5 * sigma_ln * sigma_ln;
    std::vector<analysis::ImpactCase> cases(n);
    for (std::size_t i = 0; i < n; ++i) {
        analysis::ImpactCase& c = cases[i];
        c.v = 1.0 + 11.0 * (static_cast<double>(rank_v[i]) + random.uniform()) / static_cast<double>(n);
        c.h = 1.0 + 4.9 * (static_cast<double>(rank_h[i]) + random.uniform()) / static_cast<double>(n);
        c.rho = std::exp(mu_ln + sigma_ln * random.normal());
        const double load = c.rho * c.v * c.v * c.h / 1000.0;  // kN/m
        const double v2h = c.v * c.v * c.h;
        c.drift_ratio_rear = 2.5e-5 * std::pow(load, 1.05) * std::exp(s.scatter * random.normal());
        c.d_wall = 6e-5 * v2h * std::exp(s.scatter * random.normal());
        c.d_column = 2e-6 * std::pow(v2h, 1.9) * std::exp(s.scatter * random.normal());
        c.probability = 1.0 / static_cast<double>(n);
        c.id = "row " + std::to_string(i + 1);
        c.source = "synthetic row " + std::to_string(i + 1);
    }
    return cases;
}

/// The cases as the CSV that `rubble analyze` reads, headed by a comment that marks them synthetic.
inline std::string syntheticCampaignCsv(const std::vector<analysis::ImpactCase>& cases, bool with_probability = true) {
    std::ostringstream out;
    out.precision(17);
    out << "# SYNTHETIC test data, not simulation results: responses from made-up power laws in rho v^2 h "
           "(tests/unit/analysis/synthetic_campaign.hpp)\n";
    out << "v,h,rho,drift_ratio_rear,d_wall,d_column" << (with_probability ? ",probability" : "") << "\n";
    for (const auto& c : cases) {
        out << c.v << "," << c.h << "," << c.rho << "," << c.drift_ratio_rear << "," << c.d_wall << "," << c.d_column;
        if (with_probability) out << "," << c.probability;
        out << "\n";
    }
    return out.str();
}

}  // namespace rubble::test
