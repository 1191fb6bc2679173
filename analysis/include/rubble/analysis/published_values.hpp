// The study's published results (Pu et al. 2023, Table 8 and Sec. 6, as PAPER.md §10 prints them):
// Weibull a, b, R^2 and V = 0.8 thresholds of each curve, exceedance-0.8 thresholds per damage state.
#pragma once

#include "rubble/analysis/damage_state.hpp"
#include "rubble/analysis/intensity_measures.hpp"
#include "rubble/analysis/vulnerability_curves.hpp"

#include <array>
#include <optional>
#include <span>

namespace rubble::analysis {

struct PublishedCurve {
    IntensityMeasure measure;
    CurveKind kind;
    double a, b;
    double r2;             ///< as a fraction (97.72 % -> 0.9772)
    double x_at_0_8;       ///< the printed V = 0.8 threshold (rho v^2 in kPa)
    int x_decimals;        ///< decimals it is printed with
};

inline constexpr std::array<PublishedCurve, 12> kPublishedCurves{{
    {IntensityMeasure::h, CurveKind::limit, -1.21e-1, 3.01, 0.9772, 2.36, 2},
    {IntensityMeasure::h, CurveKind::suggested, -9.96e-2, 1.83, 0.9152, 4.57, 2},
    {IntensityMeasure::v, CurveKind::limit, -1.24e-2, 3.45, 0.9836, 4.10, 2},
    {IntensityMeasure::v, CurveKind::suggested, -4.00e-2, 1.74, 0.9672, 8.36, 2},
    {IntensityMeasure::hv, CurveKind::limit, -3.68e-5, 3.50, 0.9846, 21.8, 1},
    {IntensityMeasure::hv, CurveKind::suggested, -5.19e-5, 3.35, 0.9966, 21.92, 2},
    {IntensityMeasure::hv2, CurveKind::limit, -2.23e-4, 1.93, 0.9734, 99.81, 2},
    {IntensityMeasure::hv2, CurveKind::suggested, -5.90e-4, 1.52, 0.9977, 182.14, 2},
    {IntensityMeasure::rhov2, CurveKind::limit, -2.83e-3, 1.79, 0.9659, 34.60, 2},
    {IntensityMeasure::rhov2, CurveKind::suggested, -4.22e-2, 0.72, 0.9181, 157.16, 2},
    {IntensityMeasure::h_h0, CurveKind::limit, -16.7, 2.74, 0.9464, 0.43, 2},
    {IntensityMeasure::h_h0, CurveKind::suggested, -2.56, 1.83, 0.9173, 0.78, 2},
}};

struct PublishedExceedance {
    IntensityMeasure measure;
    DamageState state;  ///< P(DS >= state) = 0.8 there
    double x_at_0_8;
};

inline constexpr std::array<PublishedExceedance, 12> kPublishedExceedance{{
    {IntensityMeasure::hv, DamageState::L2, 16.5},
    {IntensityMeasure::hv2, DamageState::L2, 120.0},
    {IntensityMeasure::fr_h_h0, DamageState::L2, 0.57},
    {IntensityMeasure::fr_hv_h0v0, DamageState::L2, 0.34},
    {IntensityMeasure::hv, DamageState::L3, 23.5},
    {IntensityMeasure::hv2, DamageState::L3, 180.0},
    {IntensityMeasure::fr_h_h0, DamageState::L3, 0.725},
    {IntensityMeasure::fr_hv_h0v0, DamageState::L3, 0.565},
    {IntensityMeasure::hv, DamageState::L4, 30.0},
    {IntensityMeasure::hv2, DamageState::L4, 260.0},
    {IntensityMeasure::fr_h_h0, DamageState::L4, 0.9},
    {IntensityMeasure::fr_hv_h0v0, DamageState::L4, 0.8},
}};

std::optional<PublishedCurve> publishedCurve(IntensityMeasure m, CurveKind kind);
std::optional<double> publishedExceedance(IntensityMeasure m, DamageState state);

/// Whether a printed curve is self-consistent: the threshold x(0.8) that a and b imply, the range it
/// spans when a and b vary over their rounding intervals (a to 3 significant figures, b to 2 decimals),
/// and whether the printed threshold's own rounding interval overlaps that range.
struct CurveConsistency {
    double computed = 0.0;
    double lo = 0.0, hi = 0.0;
    bool consistent = false;
};
CurveConsistency checkPublishedCurve(const PublishedCurve& c);

}  // namespace rubble::analysis
