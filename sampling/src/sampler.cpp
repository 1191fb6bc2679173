// drawSample: unit-cube points of the chosen method through Eq. 9, or the GF selection.
#include "rubble/sampling/sampler.hpp"

#include <stdexcept>

namespace rubble::sampling {

Method methodFromName(const std::string& name) {
    if (name == "gf") return Method::gf;
    if (name == "sobol") return Method::sobol;
    if (name == "lhs") return Method::lhs;
    if (name == "mcs") return Method::mcs;
    throw std::invalid_argument("unknown sampling method '" + name + "' (gf, sobol, lhs, mcs)");
}

std::string methodName(Method m) {
    switch (m) {
        case Method::gf: return "gf";
        case Method::sobol: return "sobol";
        case Method::lhs: return "lhs";
        case Method::mcs: break;
    }
    return "mcs";
}

Sample drawSample(const RandomVector& x, const SampleRequest& r) {
    const bool needs_voronoi = r.method == Method::gf || r.weights == BaselineWeights::voronoi;
    // One integration point keeps the constructor cheap where no Voronoi step runs.
    return drawSample(x, r, VoronoiProbabilities(x, r.gf.space, needs_voronoi ? r.gf.integration_points : 1));
}

Sample drawSample(const RandomVector& x, const SampleRequest& r, const VoronoiProbabilities& voronoi) {
    if (r.n < 2) throw std::invalid_argument("a sample needs n >= 2 points (got " + std::to_string(r.n) + ")");
    const int d = static_cast<int>(x.size());
    Sample s;
    switch (r.method) {
        case Method::gf: {
            GfOptions gf = r.gf;
            gf.sobol.seed = r.seed;
            s.gf = selectGfPoints(x, r.n, gf, voronoi);
            s.points = s.gf->points;
            s.probability = s.gf->probability;
            break;
        }
        case Method::sobol: {
            SobolOptions sobol = r.gf.sobol;
            sobol.seed = r.seed;
            s.points = toPhysical(sobolPoints(r.n, d, sobol), x);
            break;
        }
        case Method::lhs: s.points = toPhysical(latinHypercubePoints(r.n, d, r.seed, r.lhs), x); break;
        case Method::mcs: s.points = toPhysical(monteCarloPoints(r.n, d, r.seed), x); break;
    }
    if (r.method != Method::gf)
        s.probability = r.weights == BaselineWeights::voronoi ? voronoi(s.points) : equalWeights(r.n);
    s.discrepancy = gfDiscrepancy(s.points, s.probability, x);
    s.moment_errors = momentErrors(s.points, s.probability, x);
    s.d_gf_equal = gfDiscrepancy(s.points, equalWeights(r.n), x).d_gf;
    return s;
}

}  // namespace rubble::sampling
