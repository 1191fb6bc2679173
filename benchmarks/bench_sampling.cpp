// GF-discrepancy selection cost against its resolution knob, the number of integration points M
// of the Voronoi step: time to select n = 134 (the study) and 1000 points, with the resulting
// D_GF and the error of the assigned probabilities against M = 2^22 (error against run time);
// and the k-d tree assignment against brute force (queries/s).
#include "rubble/sampling/gf_selection.hpp"

#include <benchmark/benchmark.h>

#include <map>

using namespace rubble::sampling;

namespace {

constexpr std::size_t kReferencePoints = std::size_t{1} << 22;

/// Step-3 probabilities of the Eq. 10 set at M = 2^22, per n.
const Eigen::VectorXd& referenceProbabilities(Eigen::Index n) {
    static std::map<Eigen::Index, Eigen::VectorXd> cache;
    auto it = cache.find(n);
    if (it != cache.end()) return it->second;
    GfOptions o;
    o.integration_points = kReferencePoints;
    return cache[n] = selectGfPoints(studyVariables(), n, o).assigned;
}

void GfSelection(benchmark::State& state) {
    const Eigen::Index n = state.range(0);
    GfOptions o;
    o.integration_points = static_cast<std::size_t>(state.range(1));
    const RandomVector x = studyVariables();
    rubble::sampling::GfSelection s;
    for (auto _ : state) {
        s = selectGfPoints(x, n, o);
        benchmark::DoNotOptimize(s.points.data());
    }
    const Eigen::VectorXd& ref = referenceProbabilities(n);
    state.counters["d_gf_recomputed"] = s.d_gf_recomputed;
    state.counters["d_gf_assigned"] = s.d_gf_assigned;
    state.counters["P_rel_error_max"] = ((s.assigned - ref).cwiseAbs().maxCoeff()) * static_cast<double>(n);
    state.counters["integration_points"] = static_cast<double>(o.integration_points);
}
BENCHMARK(GfSelection)
    ->ArgsProduct({{134, 1000}, {1 << 15, 1 << 17, 1 << 19, 1 << 21}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

PointMatrix sites(Eigen::Index n) { return toStandardised(toPhysical(sobolPoints(n, 3, {}), studyVariables()), studyVariables()); }

void VoronoiKdTree(benchmark::State& state) {
    const RandomVector x = studyVariables();
    const PointMatrix theta = toPhysical(sobolPoints(state.range(0), 3, {}), x);
    const VoronoiProbabilities voronoi(x, VoronoiSpace::standardised, std::size_t{1} << 17);
    for (auto _ : state) benchmark::DoNotOptimize(voronoi(theta).data());
    state.SetItemsProcessed(state.iterations() * (std::int64_t{1} << 17));
}
BENCHMARK(VoronoiKdTree)->Arg(134)->Arg(1000)->Unit(benchmark::kMillisecond)->UseRealTime();

void VoronoiBruteForce(benchmark::State& state) {
    const PointMatrix s = sites(state.range(0));
    const PointMatrix queries = toStandardised(toPhysical(sobolRange(std::uint64_t{1} << 20, 1 << 17, 3), studyVariables()),
                                               studyVariables());
    for (auto _ : state) benchmark::DoNotOptimize(nearestSiteBruteForce(s, queries).data());
    state.SetItemsProcessed(state.iterations() * (std::int64_t{1} << 17));
}
BENCHMARK(VoronoiBruteForce)->Arg(134)->Arg(1000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
