// The front door of sampling/: n points of a random vector by GF-discrepancy selection or one of
// the baselines (Sobol, Latin hypercube, Monte Carlo), with their probabilities and scores.
#pragma once

#include "rubble/sampling/discrepancy.hpp"
#include "rubble/sampling/gf_selection.hpp"

#include <optional>
#include <string>

namespace rubble::sampling {

enum class Method { gf, sobol, lhs, mcs };
Method methodFromName(const std::string& name);  ///< "gf", "sobol", "lhs", "mcs"; throws otherwise
std::string methodName(Method m);

/// Weights attached to a baseline's points: 1/n each, or their Voronoi cell masses (as GF's are).
enum class BaselineWeights { equal, voronoi };

struct SampleRequest {
    Method method = Method::gf;
    Eigen::Index n = 134;
    std::uint64_t seed = 1;  ///< MCS, LHS and scrambled Sobol (GF's unscrambled start ignores it)
    LhsVariant lhs = LhsVariant::random;
    BaselineWeights weights = BaselineWeights::equal;
    GfOptions gf;  ///< integration points and Voronoi space are used by every Voronoi step
};

struct Sample {
    PointMatrix points;
    Eigen::VectorXd probability;
    Discrepancy discrepancy;                  ///< under `probability`
    std::vector<MomentErrors> moment_errors;  ///< under `probability`
    double d_gf_equal = 0.0;                  ///< the same points, 1/n each
    std::optional<GfSelection> gf;            ///< the GF steps' diagnostics
};

/// Throws std::invalid_argument for n < 2.
Sample drawSample(const RandomVector& x, const SampleRequest& request);
Sample drawSample(const RandomVector& x, const SampleRequest& request, const VoronoiProbabilities& voronoi);

}  // namespace rubble::sampling
