// Intensity measures (PAPER.md §10); rho v^2 in kPa, as the study's thresholds require.
#include "rubble/analysis/intensity_measures.hpp"

#include <cmath>

namespace rubble::analysis {

std::string_view measureName(IntensityMeasure m) {
    switch (m) {
        case IntensityMeasure::h: return "h";
        case IntensityMeasure::v: return "v";
        case IntensityMeasure::hv: return "hv";
        case IntensityMeasure::hv2: return "hv2";
        case IntensityMeasure::rhov2: return "rhov2";
        case IntensityMeasure::h_h0: return "h_h0";
        case IntensityMeasure::fr_h_h0: return "fr_h_h0";
        case IntensityMeasure::fr_hv_h0v0: return "fr_hv_h0v0";
    }
    return "?";
}

std::optional<IntensityMeasure> measureFromName(std::string_view name) {
    for (std::size_t i = 0; i < kIntensityMeasureCount; ++i) {
        const auto m = static_cast<IntensityMeasure>(i);
        if (measureName(m) == name) return m;
    }
    return std::nullopt;
}

std::string_view measureLabel(IntensityMeasure m) {
    switch (m) {
        case IntensityMeasure::h: return "h (m)";
        case IntensityMeasure::v: return "v (m/s)";
        case IntensityMeasure::hv: return "h v (m^2/s)";
        case IntensityMeasure::hv2: return "h v^2 (m^3/s^2)";
        case IntensityMeasure::rhov2: return "rho v^2 (kPa)";
        case IntensityMeasure::h_h0: return "h / h0";
        case IntensityMeasure::fr_h_h0: return "Fr h / h0";
        case IntensityMeasure::fr_hv_h0v0: return "Fr h v / (h0 v0)";
    }
    return "?";
}

double intensity(IntensityMeasure m, double v, double h, double rho, const ReferenceScales& s) {
    const double froude = v / std::sqrt(s.g * h);
    switch (m) {
        case IntensityMeasure::h: return h;
        case IntensityMeasure::v: return v;
        case IntensityMeasure::hv: return h * v;
        case IntensityMeasure::hv2: return h * v * v;
        case IntensityMeasure::rhov2: return rho * v * v / 1000.0;
        case IntensityMeasure::h_h0: return h / s.h0;
        case IntensityMeasure::fr_h_h0: return froude * h / s.h0;
        case IntensityMeasure::fr_hv_h0v0: return froude * h * v / (s.h0 * s.v0);
    }
    return 0.0;
}

}  // namespace rubble::analysis
