// Boundary checks of one case (Table 5 ranges, finite Table 7 indicators).
#include "rubble/analysis/impact_case.hpp"

#include "rubble/analysis/input_error.hpp"
#include "rubble/analysis/quote_number.hpp"

#include <cmath>

namespace rubble::analysis {

namespace {

std::string fieldName(const char* field, bool response, FieldNaming naming) {
    if (naming == FieldNaming::csv) return field;
    return std::string(response ? "response." : "sample.") + field;
}

[[noreturn]] void refuse(const ImpactCase& c, const std::string& field, double value, const std::string& why) {
    throw InputError(c.source + ": " + field + " = " + quoteNumber(value) + ": " + why);
}

void requireFinite(const ImpactCase& c, const char* field, bool response, double value, FieldNaming naming) {
    if (!std::isfinite(value))
        refuse(c, fieldName(field, response, naming), value,
               response ? "not a finite number (the run's response is missing or it diverged; rerun or drop the case)"
                        : "not a finite number");
}

}  // namespace

void validateImpactCase(const ImpactCase& c, const SampledRange& range, FieldNaming naming) {
    requireFinite(c, "v", false, c.v, naming);
    requireFinite(c, "h", false, c.h, naming);
    requireFinite(c, "rho", false, c.rho, naming);
    requireFinite(c, "drift_ratio_rear", true, c.drift_ratio_rear, naming);
    requireFinite(c, "d_wall", true, c.d_wall, naming);
    requireFinite(c, "d_column", true, c.d_column, naming);
    requireFinite(c, "probability", false, c.probability, naming);
    if (c.v < range.v_min || c.v > range.v_max)
        refuse(c, fieldName("v", false, naming), c.v,
               "outside the sampled range [" + quoteNumber(range.v_min) + ", " + quoteNumber(range.v_max) +
                   "] m/s (Table 5; Table 7's f(v) interpolates over it)");
    if (c.h < range.h_min || c.h > range.h_max)
        refuse(c, fieldName("h", false, naming), c.h,
               "outside the sampled range [" + quoteNumber(range.h_min) + ", " + quoteNumber(range.h_max) +
                   "] m (Table 5; Table 7's f(h) interpolates over it)");
    if (c.rho <= 0.0) refuse(c, fieldName("rho", false, naming), c.rho, "a density must be positive (kg/m^3)");
    if (c.probability < 0.0)
        refuse(c, fieldName("probability", false, naming), c.probability, "an assigned probability cannot be negative");
}

}  // namespace rubble::analysis
