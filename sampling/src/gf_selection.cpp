// GF-discrepancy point selection: one Eq. 10 pass, one Eq. 11 pass, as the authors' codes do
// (a second Eq. 11 pass with the same probabilities changes nothing: the ranks are kept).
#include "rubble/sampling/gf_selection.hpp"

#include "rubble/sampling/discrepancy.hpp"
#include "rubble/sampling/rearrangement.hpp"

#include <stdexcept>
#include <string>

namespace rubble::sampling {

GfSelection selectGfPoints(const RandomVector& x, Eigen::Index n, const GfOptions& options) {
    return selectGfPoints(x, n, options, VoronoiProbabilities(x, options.space, options.integration_points));
}

GfSelection selectGfPoints(const RandomVector& x, Eigen::Index n, const GfOptions& options,
                           const VoronoiProbabilities& voronoi) {
    if (n < 2) throw std::invalid_argument("GF-discrepancy selection needs n >= 2 (got " + std::to_string(n) + ")");
    const int d = static_cast<int>(x.size());
    GfSelection s;
    const PointMatrix sobol = toPhysical(sobolPoints(n, d, options.sobol), x);                   // Eq. 9
    s.d_gf_sobol = gfDiscrepancy(sobol, equalWeights(n), x).d_gf;
    const PointMatrix mid_rank = midRankRearrangement(sobol, x);                                    // Eq. 10
    s.d_gf_mid_rank = gfDiscrepancy(mid_rank, equalWeights(n), x).d_gf;
    s.assigned = voronoi(mid_rank);                                                                 // Eq. 3
    for (Eigen::Index q = 0; q < n; ++q) s.empty_cells += s.assigned(q) == 0.0;
    if (s.empty_cells > 0)
        throw std::invalid_argument(std::to_string(s.empty_cells) + " of " + std::to_string(n) +
                                    " Voronoi cells caught no integration point: raise the integration points (now " +
                                    std::to_string(voronoi.integrationPoints()) + ")");
    s.points = weightedRearrangement(mid_rank, s.assigned, x);                                      // Eq. 11
    s.d_gf_assigned = gfDiscrepancy(s.points, s.assigned, x).d_gf;
    s.recomputed = voronoi(s.points);
    s.d_gf_recomputed = gfDiscrepancy(s.points, s.recomputed, x).d_gf;
    s.probability = options.final_probabilities == FinalProbabilities::kept ? s.assigned : s.recomputed;
    return s;
}

}  // namespace rubble::sampling
