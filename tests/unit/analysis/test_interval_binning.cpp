// Interval points of the vulnerability curves (PAPER.md §10): [k w, (k + 1) w) intervals, the limit
// point (largest V at its own x) and the suggested point (mean V at the mean x or the centre).
#include "rubble/analysis/interval_binning.hpp"
#include "rubble/analysis/vulnerability_curves.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace {

using namespace rubble::analysis;

TEST(AnalysisIntervals, AValueOnAnEdgeBelongsToTheIntervalAboveIt) {
    const std::vector<double> x{2.9, 3.0, 5.99, 6.0, 12.5};
    const auto intervals = intervalsOfWidth(x, 3.0);
    ASSERT_EQ(intervals.size(), 4u);
    EXPECT_EQ(intervals[0].lo, 0.0);
    EXPECT_EQ(intervals[0].members, (std::vector<std::size_t>{0}));
    EXPECT_EQ(intervals[1].lo, 3.0);
    EXPECT_EQ(intervals[1].members, (std::vector<std::size_t>{1, 2}));
    EXPECT_EQ(intervals[2].lo, 6.0);
    EXPECT_EQ(intervals[2].members, (std::vector<std::size_t>{3}));
    EXPECT_EQ(intervals[2].hi, 9.0);
    EXPECT_EQ(intervals[3].lo, 12.0);  // empty intervals in between are left out
    EXPECT_EQ(intervals[3].members, (std::vector<std::size_t>{4}));
    EXPECT_THROW(intervalsOfWidth(x, 0.0), std::invalid_argument);
}

TEST(AnalysisIntervals, LimitAndSuggestedPoints) {
    const std::vector<double> x{1.2, 1.4, 1.9, 2.6}, V{0.2, 0.5, 0.3, 0.7};
    const auto limit = limitPoints(x, V, 1.0);
    ASSERT_EQ(limit.size(), 2u);
    EXPECT_EQ(limit[0].x, 1.4);  // the case with the largest V, at its own x
    EXPECT_EQ(limit[0].V, 0.5);
    EXPECT_EQ(limit[0].cases, 3u);
    EXPECT_EQ(limit[1].x, 2.6);
    const auto mean = suggestedPoints(x, V, 1.0);
    EXPECT_NEAR(mean[0].x, 4.5 / 3.0, 1e-15);
    EXPECT_NEAR(mean[0].V, 1.0 / 3.0, 1e-15);
    const auto centre = suggestedPoints(x, V, 1.0, IntervalPosition::centre);
    EXPECT_EQ(centre[0].x, 1.5);
    EXPECT_EQ(centre[1].x, 2.5);
}

TEST(AnalysisIntervals, DefaultCurveWidthsGiveAboutTenIntervalsOverTheSampledRanges) {
    EXPECT_EQ(defaultCurveWidth(IntensityMeasure::h), 0.5);
    EXPECT_EQ(defaultCurveWidth(IntensityMeasure::v), 1.0);
    EXPECT_EQ(defaultCurveWidth(IntensityMeasure::hv), 5.0);
    EXPECT_EQ(defaultCurveWidth(IntensityMeasure::hv2), 50.0);
    EXPECT_EQ(defaultCurveWidth(IntensityMeasure::rhov2), 20.0);
    EXPECT_EQ(defaultCurveWidth(IntensityMeasure::h_h0), 0.1);
    EXPECT_EQ(CurveOptions{}.width(IntensityMeasure::hv2), 50.0);
}

}  // namespace
