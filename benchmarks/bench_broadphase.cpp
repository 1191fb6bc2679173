// Broad-phase microbenchmark: OpenVDB cell grid (rubble's) against a flat dense cell list and
// brute force, on random packings of 10-20 mm spheres; pairs/s for the full rebuild (sort + bin +
// sweep). Keeps the OpenVDB choice honest (DESIGN "Contact search with OpenVDB").
#include "rubble/engine/search/cell_grid.hpp"
#include "rubble/geometry/box_packing.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <map>

using namespace rubble;

namespace {

struct Packing {
    std::vector<Vec3> x;
    std::vector<double> r;
    std::vector<Index> id;
};

const Packing& packing(std::size_t n) {
    static std::map<std::size_t, Packing> cache;
    auto it = cache.find(n);
    if (it != cache.end()) return it->second;
    geometry::BoxPackingSpec spec;
    spec.count = n;
    spec.d_min = 0.010;
    spec.d_max = 0.020;
    spec.hi = geometry::autoRegionSize(n, spec.d_min, spec.d_max, 0.3, 1.0);
    const auto p = geometry::packBox(spec);
    Packing out{p.centres, p.radii, {}};
    for (std::size_t i = 0; i < n; ++i) out.id.push_back(static_cast<Index>(i));
    return cache[n] = out;
}

constexpr double kSkin = 0.001;

void VdbCellGrid(benchmark::State& state) {
    const Packing& p = packing(static_cast<std::size_t>(state.range(0)));
    CellGrid grid(0.020 + kSkin);
    std::vector<Index> row, other;
    for (auto _ : state) {
        const auto order = grid.cellOrder(p.x, p.id);
        std::vector<Vec3> x(p.x.size());
        std::vector<double> r(p.r.size());
        for (std::size_t s = 0; s < order.size(); ++s) {
            x[s] = p.x[order[s]];
            r[s] = p.r[order[s]];
        }
        grid.build(x);
        grid.findPairs(x, r, kSkin, row, other);
        benchmark::DoNotOptimize(other.data());
    }
    state.counters["pairs"] = static_cast<double>(other.size());
    state.counters["particles/s"] = benchmark::Counter(static_cast<double>(p.x.size()), benchmark::Counter::kIsIterationInvariantRate);
}

/// Plain reference: dense cell array over the bounding box, counting sort by cell, the same half
/// stencil (own cell with j > i, 13 forward cells), serial.
void FlatCellList(benchmark::State& state) {
    const Packing& p = packing(static_cast<std::size_t>(state.range(0)));
    const double h = 0.020 + kSkin;
    std::size_t pairs = 0;
    for (auto _ : state) {
        Vec3 lo = p.x[0], hi = p.x[0];
        for (const auto& x : p.x) {
            lo = lo.cwiseMin(x);
            hi = hi.cwiseMax(x);
        }
        const Eigen::Vector3i dims = ((hi - lo) / h).array().floor().cast<int>() + 1;
        const auto cellOf = [&](const Vec3& x) {
            const Eigen::Vector3i c = ((x - lo) / h).array().floor().cast<int>();
            return (static_cast<std::size_t>(c.z()) * dims.y() + c.y()) * dims.x() + c.x();
        };
        std::vector<Index> start(static_cast<std::size_t>(dims.prod()) + 1, 0), sorted(p.x.size());
        for (const auto& x : p.x) ++start[cellOf(x) + 1];
        for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
        std::vector<Index> fill(start.begin(), start.end() - 1);
        for (std::size_t i = 0; i < p.x.size(); ++i) sorted[fill[cellOf(p.x[i])]++] = static_cast<Index>(i);
        pairs = 0;
        for (std::size_t i = 0; i < p.x.size(); ++i) {
            const Eigen::Vector3i c = ((p.x[i] - lo) / h).array().floor().cast<int>();
            for (int dx = 0; dx <= 1; ++dx)
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dz = -1; dz <= 1; ++dz) {
                        if (dx == 0 && (dy < 0 || (dy == 0 && dz < 0))) continue;  // backward half
                        const Eigen::Vector3i q = c + Eigen::Vector3i(dx, dy, dz);
                        const bool own = dx == 0 && dy == 0 && dz == 0;
                        if ((q.array() < 0).any() || (q.array() >= dims.array()).any()) continue;
                        const std::size_t cell = (static_cast<std::size_t>(q.z()) * dims.y() + q.y()) * dims.x() + q.x();
                        for (Index s = start[cell]; s < start[cell + 1]; ++s) {
                            const Index j = sorted[s];
                            if (own && j <= i) continue;
                            const double reach = p.r[i] + p.r[j] + kSkin;
                            pairs += (p.x[i] - p.x[j]).squaredNorm() < reach * reach;
                        }
                    }
        }
        benchmark::DoNotOptimize(pairs);
    }
    state.counters["pairs"] = static_cast<double>(pairs);
    state.counters["particles/s"] = benchmark::Counter(static_cast<double>(p.x.size()), benchmark::Counter::kIsIterationInvariantRate);
}

void BruteForce(benchmark::State& state) {
    const Packing& p = packing(static_cast<std::size_t>(state.range(0)));
    std::size_t pairs = 0;
    for (auto _ : state) {
        pairs = bruteForcePairs(p.x, p.r, kSkin).size();
        benchmark::DoNotOptimize(pairs);
    }
    state.counters["pairs"] = static_cast<double>(pairs);
    state.counters["particles/s"] = benchmark::Counter(static_cast<double>(p.x.size()), benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace

BENCHMARK(VdbCellGrid)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(FlatCellList)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BruteForce)->Arg(1000)->Arg(4000)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
