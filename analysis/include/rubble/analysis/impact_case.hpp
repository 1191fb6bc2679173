// One simulated case of the study (PAPER.md §2, §9): the sampled debris (v, h, rho), the building's
// response indicators of Table 7, its assigned probability, and where it was read from.
#pragma once

#include <string>

namespace rubble::analysis {

struct ImpactCase {
    double v = 0.0;                 ///< impact velocity, m/s
    double h = 0.0;                 ///< flow height, m
    double rho = 0.0;               ///< flow density, kg/m^3
    double drift_ratio_rear = 0.0;  ///< inter-storey drift ratio of the rear (far-end) column, -
    double d_wall = 0.0;            ///< displacement of the foot of the first-hit wall, m
    double d_column = 0.0;          ///< displacement of the foot of the first-hit column, m
    double probability = 1.0;       ///< assigned probability P_q (GF-discrepancy), 1 where none is given
    std::string source;             ///< where it was read, for messages: "FILE: row R (line L)" or "RUN/summary.json"
    std::string id;                 ///< short name in the outputs: "row R" or the run directory ("runs/0007")
};

/// The sampled ranges of Table 5: v ~ U(1, 12) m/s, h ~ U(1, 5.9) m (rho is lognormal: only rho > 0).
/// f(v) and f(h) of Table 7 interpolate over these ranges.
struct SampledRange {
    double v_min = 1.0, v_max = 12.0;
    double h_min = 1.0, h_max = 5.9;
};

/// How the fields of a case are called where it was read ("v" in a CSV, "sample.v" in summary.json).
enum class FieldNaming { csv, summary_json };

/// Throws InputError "SOURCE: FIELD = VALUE: WHY" when a value is not finite, v or h lies outside the
/// sampled range, rho <= 0 or the probability is negative.
void validateImpactCase(const ImpactCase& c, const SampledRange& range = {}, FieldNaming naming = FieldNaming::csv);

}  // namespace rubble::analysis
