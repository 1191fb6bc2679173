// Interval points of the limit and suggested vulnerability curves (PAPER.md §10).
#include "rubble/analysis/interval_binning.hpp"

#include "rubble/analysis/quote_number.hpp"

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace rubble::analysis {

std::vector<Interval> intervalsOfWidth(std::span<const double> x, double width, double origin) {
    if (!(width > 0.0) || !std::isfinite(width))
        throw std::invalid_argument("interval width " + quoteNumber(width) + ": must be positive");
    std::map<long long, std::vector<std::size_t>> by_index;
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (!std::isfinite(x[i])) throw std::invalid_argument("interval of x = " + quoteNumber(x[i]) + ": not finite");
        by_index[static_cast<long long>(std::floor((x[i] - origin) / width))].push_back(i);
    }
    std::vector<Interval> intervals;
    intervals.reserve(by_index.size());
    for (auto& [k, members] : by_index)
        intervals.push_back({origin + static_cast<double>(k) * width, origin + static_cast<double>(k + 1) * width,
                             std::move(members)});
    return intervals;
}

std::vector<CurvePoint> limitPoints(std::span<const double> x, std::span<const double> V, double width) {
    if (x.size() != V.size()) throw std::invalid_argument("limitPoints: x and V differ in length");
    std::vector<CurvePoint> points;
    for (const Interval& in : intervalsOfWidth(x, width)) {
        std::size_t best = in.members.front();
        for (std::size_t i : in.members)
            if (V[i] > V[best]) best = i;
        points.push_back({in.lo, in.hi, x[best], V[best], in.members.size()});
    }
    return points;
}

std::vector<CurvePoint> suggestedPoints(std::span<const double> x, std::span<const double> V, double width,
                                        IntervalPosition position) {
    if (x.size() != V.size()) throw std::invalid_argument("suggestedPoints: x and V differ in length");
    std::vector<CurvePoint> points;
    for (const Interval& in : intervalsOfWidth(x, width)) {
        double sum_x = 0.0, sum_V = 0.0;
        for (std::size_t i : in.members) {
            sum_x += x[i];
            sum_V += V[i];
        }
        const double count = static_cast<double>(in.members.size());
        const double at = position == IntervalPosition::mean ? sum_x / count : 0.5 * (in.lo + in.hi);
        points.push_back({in.lo, in.hi, at, sum_V / count, in.members.size()});
    }
    return points;
}

}  // namespace rubble::analysis
