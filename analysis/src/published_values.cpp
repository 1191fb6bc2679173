// Look-ups and the self-consistency check of the published Weibull curves (reference/sampling.md §6).
#include "rubble/analysis/published_values.hpp"

#include "rubble/analysis/weibull_fit.hpp"

#include <algorithm>
#include <cmath>

namespace rubble::analysis {

std::optional<PublishedCurve> publishedCurve(IntensityMeasure m, CurveKind kind) {
    for (const PublishedCurve& c : kPublishedCurves)
        if (c.measure == m && c.kind == kind) return c;
    return std::nullopt;
}

std::optional<double> publishedExceedance(IntensityMeasure m, DamageState state) {
    for (const PublishedExceedance& e : kPublishedExceedance)
        if (e.measure == m && e.state == state) return e.x_at_0_8;
    return std::nullopt;
}

CurveConsistency checkPublishedCurve(const PublishedCurve& c) {
    const double half_a = 0.5 * std::pow(10.0, std::floor(std::log10(std::abs(c.a))) - 2.0);
    const double half_b = 0.005;
    CurveConsistency out;
    out.computed = WeibullCurve{c.a, c.b}.intensityAt(0.8);
    out.lo = INFINITY;
    out.hi = -INFINITY;
    for (double sa : {-1.0, 1.0})
        for (double sb : {-1.0, 1.0}) {
            // x(0.8) is monotone in a and in b, so the corners bound it.
            const double x = WeibullCurve{c.a + sa * half_a, c.b + sb * half_b}.intensityAt(0.8);
            out.lo = std::min(out.lo, x);
            out.hi = std::max(out.hi, x);
        }
    const double half_x = 0.5 * std::pow(10.0, -c.x_decimals);
    out.consistent = c.x_at_0_8 + half_x >= out.lo && c.x_at_0_8 - half_x <= out.hi;
    return out;
}

}  // namespace rubble::analysis
