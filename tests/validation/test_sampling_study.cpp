// The study's sampling claim (PAPER.md §3) at its n = 134: scored by Voronoi probabilities, the GF
// set's D_GF is below the median of LHS and of MCS over 50 seeds; scored with equal weights the
// comparison is reported too, and there LHS's known bound D < 1/n holds (sampling.md §2, §4).
#include "rubble/sampling/comparison.hpp"

#include <gtest/gtest.h>

using namespace rubble::sampling;

namespace {
const ComparisonRow& find(const std::vector<ComparisonRow>& rows, const std::string& method, const std::string& weights) {
    for (const auto& r : rows)
        if (r.method == method && r.weights == weights) return r;
    throw std::runtime_error("no row " + method + "/" + weights);
}
}  // namespace

TEST(SamplingStudy, GfBeatsTheMedianOfLhsAndMcsAtN134UnderVoronoiProbabilities) {
    ComparisonOptions o;
    o.n_values = {134};
    o.seeds = 50;
    const auto rows = compareMethods(studyVariables(), o);
    ASSERT_EQ(rows.size(), 8u);  // 4 methods x 2 weightings
    const double gf = find(rows, "gf", "recomputed").d_gf.median;
    EXPECT_LT(gf, find(rows, "lhs", "voronoi").d_gf.median);
    EXPECT_LT(gf, find(rows, "mcs", "voronoi").d_gf.median);
    EXPECT_EQ(find(rows, "lhs", "voronoi").draws, 50);
    // With the step-3 probabilities the GF set is at max P / 2 (sampling.md: 0.0056 at this n).
    EXPECT_LT(find(rows, "gf", "assigned").d_gf.median, gf);
    // Equal weights: every LHS draw has marginal discrepancy below 1/n (one point per stratum).
    EXPECT_LT(find(rows, "lhs", "equal").d_gf.p90, 1.0 / 134.0);
    EXPECT_GT(find(rows, "mcs", "equal").d_gf.median, find(rows, "lhs", "equal").d_gf.median);
}
