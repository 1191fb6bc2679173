// Intensity measures of PAPER.md §10 for one case, computed by hand; rho v^2 in kPa.
#include "rubble/analysis/intensity_measures.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace rubble::analysis;

TEST(IntensityMeasures, ValuesOfOneCase) {
    const double v = 4.0, h = 2.5, rho = 1800.0;
    const double froude = 4.0 / std::sqrt(9.81 * 2.5);
    EXPECT_DOUBLE_EQ(intensity(IntensityMeasure::h, v, h, rho), 2.5);
    EXPECT_DOUBLE_EQ(intensity(IntensityMeasure::v, v, h, rho), 4.0);
    EXPECT_DOUBLE_EQ(intensity(IntensityMeasure::hv, v, h, rho), 10.0);
    EXPECT_DOUBLE_EQ(intensity(IntensityMeasure::hv2, v, h, rho), 40.0);
    EXPECT_DOUBLE_EQ(intensity(IntensityMeasure::rhov2, v, h, rho), 28.8);  // 1800 * 16 Pa = 28.8 kPa
    EXPECT_DOUBLE_EQ(intensity(IntensityMeasure::h_h0, v, h, rho), 2.5 / 5.9);
    EXPECT_DOUBLE_EQ(intensity(IntensityMeasure::fr_h_h0, v, h, rho), froude * 2.5 / 5.9);
    EXPECT_DOUBLE_EQ(intensity(IntensityMeasure::fr_hv_h0v0, v, h, rho), froude * 2.5 * 4.0 / (5.9 * 12.0));
}

TEST(IntensityMeasures, ImpactPressureInKilopascalMatchesThePublishedThreshold) {
    // reference/sampling.md §6: the rho v^2 limit threshold 34.60 kPa is v = 4.38 m/s at 1800 kg/m^3.
    const double v = std::sqrt(34.60e3 / 1800.0);
    EXPECT_NEAR(v, 4.38, 0.005);
    EXPECT_NEAR(intensity(IntensityMeasure::rhov2, v, 3.0, 1800.0), 34.60, 1e-12);
}

TEST(IntensityMeasures, NamesRoundTrip) {
    for (std::size_t i = 0; i < kIntensityMeasureCount; ++i) {
        const auto m = static_cast<IntensityMeasure>(i);
        EXPECT_EQ(measureFromName(measureName(m)), m);
        EXPECT_FALSE(measureLabel(m).empty());
    }
    EXPECT_FALSE(measureFromName("rho_v2").has_value());
}

}  // namespace
