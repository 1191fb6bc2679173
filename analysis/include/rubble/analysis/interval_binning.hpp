// Intensity intervals of fixed width [origin + k w, origin + (k + 1) w) and the per-interval points of
// the vulnerability curves (PAPER.md §10, Fig. 11): the limit point (largest V) and the suggested one (mean V).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace rubble::analysis {

struct Interval {
    double lo = 0.0, hi = 0.0;         ///< [lo, hi)
    std::vector<std::size_t> members;  ///< indices of the values in it, ascending
};

/// The non-empty intervals of `width` holding the values of x, in ascending order (a value on an edge
/// belongs to the interval above it). Throws std::invalid_argument for width <= 0 or non-finite x.
std::vector<Interval> intervalsOfWidth(std::span<const double> x, double width, double origin = 0.0);

/// Where an interval's point sits along x: the mean x of its members, or its centre.
enum class IntervalPosition { mean, centre };

struct CurvePoint {
    double x_lo = 0.0, x_hi = 0.0;  ///< the interval
    double x = 0.0;                 ///< abscissa of the point
    double V = 0.0;                 ///< ordinate: largest or mean vulnerability
    std::size_t cases = 0;          ///< members of the interval
};

/// Per interval, the case with the largest V (ties: the first in input order) at its own x.
std::vector<CurvePoint> limitPoints(std::span<const double> x, std::span<const double> V, double width);

/// Per interval, the mean V at the mean x of its members (or the interval centre).
std::vector<CurvePoint> suggestedPoints(std::span<const double> x, std::span<const double> V, double width,
                                        IntervalPosition position = IntervalPosition::mean);

}  // namespace rubble::analysis
