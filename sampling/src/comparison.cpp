// compareMethods: every draw scored under each weighting; seeds run in parallel (each draw's own
// Voronoi step is parallel too), results collected per seed index, so the table is deterministic
// apart from the timings.
#include "rubble/sampling/comparison.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace rubble::sampling {

namespace {

struct Score {
    double d_gf, mean, sd, skewness, kurtosis, seconds;
};

Score score(const PointMatrix& points, const Eigen::VectorXd& p, const RandomVector& x, double seconds) {
    Score s{gfDiscrepancy(points, p, x).d_gf, 0, 0, 0, 0, seconds};
    for (const MomentErrors& e : momentErrors(points, p, x)) {
        s.mean = std::max(s.mean, std::abs(e.mean));
        s.sd = std::max(s.sd, std::abs(e.sd));
        s.skewness = std::max(s.skewness, std::abs(e.skewness));
        s.kurtosis = std::max(s.kurtosis, std::abs(e.excess_kurtosis));
    }
    return s;
}

/// Linear-interpolation percentile of a sample (q in [0, 1]).
double percentile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    const double at = q * static_cast<double>(v.size() - 1);
    const std::size_t lo = static_cast<std::size_t>(std::floor(at));
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (at - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

Spread spreadOf(const std::vector<Score>& scores, double Score::*field) {
    std::vector<double> v;
    for (const Score& s : scores) v.push_back(s.*field);
    return {percentile(v, 0.5), percentile(v, 0.1), percentile(v, 0.9)};
}

ComparisonRow rowOf(const std::string& method, const std::string& weights, Eigen::Index n, const std::vector<Score>& s) {
    return {method,
            weights,
            n,
            static_cast<int>(s.size()),
            spreadOf(s, &Score::d_gf),
            spreadOf(s, &Score::mean),
            spreadOf(s, &Score::sd),
            spreadOf(s, &Score::skewness),
            spreadOf(s, &Score::kurtosis),
            spreadOf(s, &Score::seconds)};
}

double secondsSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

std::vector<ComparisonRow> compareMethods(const RandomVector& x, const ComparisonOptions& o) {
    return compareMethods(x, o, VoronoiProbabilities(x, o.space, o.integration_points));
}

std::vector<ComparisonRow> compareMethods(const RandomVector& x, const ComparisonOptions& o,
                                          const VoronoiProbabilities& voronoi) {
    std::vector<ComparisonRow> rows;
    for (const Eigen::Index n : o.n_values) {
        SampleRequest r;
        r.n = n;
        r.lhs = o.lhs;
        r.gf.space = o.space;
        r.gf.integration_points = o.integration_points;
        r.weights = BaselineWeights::voronoi;
        for (const Method m : {Method::gf, Method::sobol, Method::lhs, Method::mcs}) {
            r.method = m;
            const int draws = m == Method::lhs || m == Method::mcs ? o.seeds : 1;
            std::vector<Score> natural(static_cast<std::size_t>(draws)), weighted(natural.size());
            tbb::parallel_for(0, draws, [&](int k) {
                SampleRequest rk = r;
                rk.seed = static_cast<std::uint64_t>(k + 1);
                const auto t0 = std::chrono::steady_clock::now();
                const Sample s = drawSample(x, rk, voronoi);
                const double seconds = secondsSince(t0);
                const auto i = static_cast<std::size_t>(k);
                if (m == Method::gf) {
                    natural[i] = score(s.points, s.gf->assigned, x, seconds);
                    weighted[i] = score(s.points, s.gf->recomputed, x, seconds);
                } else {
                    natural[i] = score(s.points, equalWeights(n), x, seconds);
                    weighted[i] = score(s.points, s.probability, x, seconds);
                }
            });
            const std::string name = methodName(m);
            rows.push_back(rowOf(name, m == Method::gf ? "assigned" : "equal", n, natural));
            rows.push_back(rowOf(name, m == Method::gf ? "recomputed" : "voronoi", n, weighted));
        }
    }
    return rows;
}

}  // namespace rubble::sampling
