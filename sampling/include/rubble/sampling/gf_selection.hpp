// GF-discrepancy point selection (Chen, Yang & Li 2016; PAPER.md §3): n Sobol points -> inverse
// CDF (Eq. 9) -> mid-rank rearrangement (Eq. 10) -> assigned probabilities of the Voronoi cells
// (Eq. 3) -> weighted rearrangement with each point's own probability (Eq. 11) -> final
// probabilities kept from the assignment step or recomputed on the final points.
#pragma once

#include "rubble/sampling/unit_cube.hpp"
#include "rubble/sampling/voronoi_probabilities.hpp"

namespace rubble::sampling {

/// Kept: the step-3 probabilities (G. H. Chen's code); with them D_GF = max_q P_q / 2 exactly.
/// Recomputed: the Voronoi masses of the final points (J. S. Yang's code), a partition consistent
/// with the points that are run.
enum class FinalProbabilities { kept, recomputed };

struct GfOptions {
    std::size_t integration_points = std::size_t{1} << 21;
    VoronoiSpace space = VoronoiSpace::standardised;
    FinalProbabilities final_probabilities = FinalProbabilities::recomputed;
    SobolOptions sobol;
};

/// The final set and the discrepancy after each step (each under the weights of that step).
struct GfSelection {
    PointMatrix points;
    Eigen::VectorXd probability;  ///< the chosen final probabilities: `assigned` or `recomputed`
    Eigen::VectorXd assigned;     ///< step 3, on the Eq. 10 set
    Eigen::VectorXd recomputed;   ///< on the final (Eq. 11) set
    double d_gf_sobol = 0.0;            ///< Eq. 9 set, equal weights
    double d_gf_mid_rank = 0.0;         ///< Eq. 10 set, equal weights: 1/(2n)
    double d_gf_assigned = 0.0;         ///< Eq. 11 set with the step-3 probabilities: max P / 2
    double d_gf_recomputed = 0.0;       ///< Eq. 11 set with probabilities recomputed on it
    std::size_t empty_cells = 0;        ///< step-3 cells that caught no integration point
};

/// Throws std::invalid_argument for n < 2 or when a step-3 cell catches no integration point
/// (too few integration points for n).
GfSelection selectGfPoints(const RandomVector& x, Eigen::Index n, const GfOptions& options);

/// The same, reusing an integrator built once (campaign comparisons over many n).
GfSelection selectGfPoints(const RandomVector& x, Eigen::Index n, const GfOptions& options,
                           const VoronoiProbabilities& voronoi);

}  // namespace rubble::sampling
