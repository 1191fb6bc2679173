// The study's published Weibull pairs checked against their own thresholds (reference/sampling.md §6):
// only the h v limit pair contradicts its printed V = 0.8 threshold.
#include "rubble/analysis/published_values.hpp"

#include <gtest/gtest.h>

namespace {

using namespace rubble::analysis;

TEST(AnalysisPublished, OnlyTheHvLimitPairIsInconsistent) {
    int inconsistent = 0;
    for (const PublishedCurve& p : kPublishedCurves) {
        const CurveConsistency c = checkPublishedCurve(p);
        EXPECT_LE(c.lo, c.computed);
        EXPECT_GE(c.hi, c.computed);
        if (p.measure == IntensityMeasure::hv && p.kind == CurveKind::limit) {
            EXPECT_FALSE(c.consistent);
            EXPECT_NEAR(c.computed, 21.18, 0.005);  // printed: 21.8
            EXPECT_LT(c.hi, 21.75);                  // not even the rounding of a and b reaches it
        } else {
            EXPECT_TRUE(c.consistent) << measureName(p.measure) << " " << curveKindName(p.kind) << ": " << c.computed;
        }
        inconsistent += c.consistent ? 0 : 1;
    }
    EXPECT_EQ(inconsistent, 1);
}

TEST(AnalysisPublished, LookUps) {
    EXPECT_EQ(publishedCurve(IntensityMeasure::rhov2, CurveKind::suggested)->b, 0.72);
    EXPECT_FALSE(publishedCurve(IntensityMeasure::fr_h_h0, CurveKind::limit).has_value());
    EXPECT_EQ(publishedExceedance(IntensityMeasure::hv2, DamageState::L3), 180.0);
    EXPECT_EQ(publishedExceedance(IntensityMeasure::fr_hv_h0v0, DamageState::L4), 0.8);
    EXPECT_FALSE(publishedExceedance(IntensityMeasure::hv, DamageState::L5).has_value());
}

}  // namespace
