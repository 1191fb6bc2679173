// Intensity measures of a debris-avalanche case (PAPER.md §10): h, v, h v, h v^2, rho v^2 (kPa),
// h / h0, Froude-scaled Fr h / h0 and Fr h v / (h0 v0), with Fr = v / sqrt(g h).
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

namespace rubble::analysis {

enum class IntensityMeasure { h, v, hv, hv2, rhov2, h_h0, fr_h_h0, fr_hv_h0v0 };

/// Number of IntensityMeasure values (they are numbered 0 .. kIntensityMeasureCount - 1).
inline constexpr std::size_t kIntensityMeasureCount = 8;

/// The study's reference scales: h0 = building height 5.9 m, v0 = largest sampled speed 12 m/s.
struct ReferenceScales {
    double h0 = 5.9;
    double v0 = 12.0;
    double g = 9.81;
};

/// Name used in analysis.json and the CSV files: "h", "v", "hv", "hv2", "rhov2", "h_h0", "fr_h_h0", "fr_hv_h0v0".
std::string_view measureName(IntensityMeasure m);

/// The measure called `name` (as measureName writes it), or nothing.
std::optional<IntensityMeasure> measureFromName(std::string_view name);

/// Axis label with units, e.g. "h v^2 (m^3/s^2)", "rho v^2 (kPa)".
std::string_view measureLabel(IntensityMeasure m);

/// Value of the measure for one case (v in m/s, h in m, rho in kg/m^3; rho v^2 in kPa).
double intensity(IntensityMeasure m, double v, double h, double rho, const ReferenceScales& s = {});

}  // namespace rubble::analysis
