// CellGrid (OpenVDB broad phase) against the O(N^2) reference: the same unordered pair set for
// uniform and polydisperse radii, voxel-boundary, negative and clustered positions; well-formed
// CSR; cellOrder a deterministic, thread-count-independent permutation grouping voxels.
#include "rubble/engine/search/cell_grid.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <set>
#include <stdexcept>
#include <tuple>
#include <utility>
#include <vector>

namespace {

using rubble::CellGrid;
using rubble::Index;
using rubble::Vec3;
using PairList = std::vector<std::pair<Index, Index>>;

struct Cloud {
    std::vector<Vec3> x;
    std::vector<double> r;
};

/// Uniform positions in [lo, hi]^3, radii uniform in [r_min, r_max].
Cloud randomCloud(std::size_t n, double lo, double hi, double r_min, double r_max, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> pos(lo, hi), rad(r_min, r_max);
    Cloud c;
    for (std::size_t i = 0; i < n; ++i) {
        const double px = pos(rng), py = pos(rng), pz = pos(rng);
        c.x.emplace_back(px, py, pz);
        c.r.push_back(r_min == r_max ? r_min : rad(rng));
    }
    return c;
}

struct Voxel {
    long long i, j, k;
    auto operator<=>(const Voxel&) const = default;
};

Voxel voxelOf(const Vec3& x, double h) {
    return {static_cast<long long>(std::floor(x[0] / h)), static_cast<long long>(std::floor(x[1] / h)),
            static_cast<long long>(std::floor(x[2] / h))};
}

std::vector<Index> iotaIds(std::size_t n) {
    std::vector<Index> id(n);
    std::iota(id.begin(), id.end(), Index{0});
    return id;
}

bool isPermutation(std::vector<Index> order, std::size_t n) {
    if (order.size() != n) return false;
    std::sort(order.begin(), order.end());
    for (std::size_t s = 0; s < n; ++s)
        if (order[s] != s) return false;
    return true;
}

/// Checks row/other as a CSR half list over n owners and returns its pairs as sorted (min, max).
PairList csrPairs(const std::vector<Index>& row, const std::vector<Index>& other, std::size_t n) {
    PairList pairs;
    EXPECT_EQ(row.size(), n + 1);
    if (row.size() != n + 1) return pairs;
    EXPECT_EQ(row[0], 0u);
    EXPECT_EQ(row[n], other.size());
    for (std::size_t i = 0; i < n; ++i) {
        EXPECT_LE(row[i], row[i + 1]) << "row not monotone at owner " << i;
        for (Index k = row[i]; k < row[i + 1] && k < other.size(); ++k) {
            const Index j = other[k];
            EXPECT_LT(j, n) << "owner " << i << " lists out-of-range partner " << j;
            EXPECT_NE(j, i) << "owner " << i << " lists itself";
            pairs.emplace_back(std::min<Index>(static_cast<Index>(i), j), std::max<Index>(static_cast<Index>(i), j));
        }
    }
    std::sort(pairs.begin(), pairs.end());
    return pairs;
}

struct GridResult {
    std::vector<Index> order;
    Cloud sorted;
    std::vector<Index> row, other;
};

/// cellOrder -> permute -> build -> findPairs, as the broad-phase engine does it.
GridResult runGrid(const Cloud& c, double voxel, double skin) {
    CellGrid grid(voxel);
    GridResult g;
    g.order = grid.cellOrder(c.x, iotaIds(c.x.size()));
    EXPECT_TRUE(isPermutation(g.order, c.x.size()));
    for (Index s : g.order) {
        g.sorted.x.push_back(c.x.at(s));
        g.sorted.r.push_back(c.r.at(s));
    }
    grid.build(g.sorted.x);
    grid.findPairs(g.sorted.x, g.sorted.r, skin, g.row, g.other);
    return g;
}

/// The grid's half list equals brute force on the same (cell-ordered) arrays, each pair once.
void expectMatchesBruteForce(const Cloud& c, double voxel, double skin, std::size_t* pair_count = nullptr) {
    const GridResult g = runGrid(c, voxel, skin);
    const PairList found = csrPairs(g.row, g.other, c.x.size());
    EXPECT_TRUE(std::adjacent_find(found.begin(), found.end()) == found.end()) << "a pair is listed twice";
    PairList expected = rubble::bruteForcePairs(g.sorted.x, g.sorted.r, skin);
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(found.size(), expected.size());
    EXPECT_TRUE(found == expected) << "grid pair set differs from brute force (" << found.size() << " vs "
                                   << expected.size() << ")";
    // Within a voxel the owner is the lower slot.
    for (std::size_t i = 0; i + 1 < g.row.size(); ++i)
        for (Index k = g.row[i]; k < g.row[i + 1]; ++k)
            if (voxelOf(g.sorted.x[i], voxel) == voxelOf(g.sorted.x[g.other[k]], voxel)) {
                EXPECT_GT(g.other[k], i) << "same-voxel pair owned by the higher slot";
            }
    // Mapped back through the permutation, the pairs are brute force's on the original arrays.
    PairList mapped;
    for (const auto& [i, j] : found)
        mapped.emplace_back(std::min(g.order[i], g.order[j]), std::max(g.order[i], g.order[j]));
    std::sort(mapped.begin(), mapped.end());
    PairList original = rubble::bruteForcePairs(c.x, c.r, skin);
    std::sort(original.begin(), original.end());
    EXPECT_TRUE(mapped == original) << "pairs mapped to original slots differ from brute force";
    if (pair_count) *pair_count = expected.size();
}

double maxOf(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

TEST(CellGrid, UniformRadiiMatchBruteForce) {
    for (std::size_t n : {500u, 3000u}) {
        const double r = 0.01, skin = 0.002;
        const Cloud c = randomCloud(n, 0.0, 0.3, r, r, 11 + n);
        std::size_t pairs = 0;
        expectMatchesBruteForce(c, 2.0 * r + skin, skin, &pairs);
        EXPECT_GT(pairs, 0u) << "the test set should contain contacts (n = " << n << ")";
    }
}

TEST(CellGrid, PolydisperseRadiusRatioTwoMatchesBruteForce) {
    for (std::size_t n : {500u, 3000u}) {
        const double skin = 0.001;
        const Cloud c = randomCloud(n, 0.0, 0.3, 0.005, 0.010, 21 + n);
        std::size_t pairs = 0;
        expectMatchesBruteForce(c, 2.0 * maxOf(c.r) + skin, skin, &pairs);
        EXPECT_GT(pairs, 0u);
    }
}

TEST(CellGrid, PolydisperseRadiusRatioFourMatchesBruteForce) {
    for (std::size_t n : {500u, 3000u}) {
        const double skin = 0.001;
        const Cloud c = randomCloud(n, 0.0, 0.3, 0.004, 0.016, 31 + n);
        std::size_t pairs = 0;
        expectMatchesBruteForce(c, 2.0 * maxOf(c.r) + skin, skin, &pairs);
        EXPECT_GT(pairs, 0u);
    }
}

TEST(CellGrid, PointsExactlyOnVoxelBoundariesMatchBruteForce) {
    // Voxel 0.5 (exact in binary); lattice spacing 0.125 puts every fourth plane exactly on a
    // voxel face, edge or corner, on both sides of zero. Reach 0.2 + 0.2 + 0.1 = voxel size.
    const double h = 0.5, r = 0.2, skin = 0.1;
    Cloud c;
    for (int i = -8; i <= 8; i += 1)
        for (int j = -8; j <= 8; j += 2)
            for (int k = -8; k <= 8; k += 2) {
                c.x.emplace_back(0.125 * i, 0.125 * j, 0.125 * k);
                c.r.push_back(r);
            }
    ASSERT_EQ(c.x.size(), 17u * 9u * 9u);
    std::size_t pairs = 0;
    expectMatchesBruteForce(c, h, skin, &pairs);
    EXPECT_GT(pairs, 0u);
}

TEST(CellGrid, PairsAcrossEveryNeighbourVoxelAreFound) {
    // Two spheres straddling the face, edge or corner shared with each of the 26 neighbours.
    const double h = 1.0, r = 0.2, skin = 0.05;
    for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
            for (int dz = -1; dz <= 1; ++dz) {
                if (dx == 0 && dy == 0 && dz == 0) continue;
                const Vec3 d(dx, dy, dz);
                const Vec3 centre(0.5 + 0.5 * dx, 0.5 + 0.5 * dy, 0.5 + 0.5 * dz);  // shared face/edge/corner
                Cloud c;
                c.x = {centre - 0.1 * d.normalized(), centre + 0.1 * d.normalized()};
                c.r = {r, r};
                ASSERT_NE(voxelOf(c.x[0], h), voxelOf(c.x[1], h));
                const GridResult g = runGrid(c, h, skin);
                const PairList found = csrPairs(g.row, g.other, 2);
                EXPECT_EQ(found, (PairList{{0, 1}})) << "direction (" << dx << ", " << dy << ", " << dz << ")";
            }
}

TEST(CellGrid, NegativeCoordinatesMatchBruteForce) {
    const double skin = 0.002;
    const Cloud below = randomCloud(3000, -0.6, -0.3, 0.005, 0.01, 41);
    std::size_t pairs = 0;
    expectMatchesBruteForce(below, 2.0 * maxOf(below.r) + skin, skin, &pairs);
    EXPECT_GT(pairs, 0u);
    const Cloud straddling = randomCloud(3000, -0.15, 0.15, 0.005, 0.01, 42);
    expectMatchesBruteForce(straddling, 2.0 * maxOf(straddling.r) + skin, skin, &pairs);
    EXPECT_GT(pairs, 0u);
}

TEST(CellGrid, ClusteredPointsMatchBruteForce) {
    // Dense Gaussian clusters (many particles per voxel, heavy overlap) plus sparse background.
    std::mt19937_64 rng(51);
    std::normal_distribution<double> spread(0.0, 0.01);
    std::uniform_real_distribution<double> where(-0.5, 0.5), rad(0.003, 0.006);
    Cloud c;
    for (int cluster = 0; cluster < 6; ++cluster) {
        const Vec3 centre(where(rng), where(rng), where(rng));
        for (int k = 0; k < 450; ++k) {
            const double px = spread(rng), py = spread(rng), pz = spread(rng);
            c.x.push_back(centre + Vec3(px, py, pz));
            c.r.push_back(rad(rng));
        }
    }
    for (int k = 0; k < 300; ++k) {
        const double px = where(rng), py = where(rng), pz = where(rng);
        c.x.emplace_back(px, py, pz);
        c.r.push_back(rad(rng));
    }
    ASSERT_EQ(c.x.size(), 3000u);
    const double skin = 0.001;
    std::size_t pairs = 0;
    expectMatchesBruteForce(c, 2.0 * maxOf(c.r) + skin, skin, &pairs);
    EXPECT_GT(pairs, 3000u) << "clusters should be crowded";
}

TEST(CellGrid, SingleParticleHasNoPairs) {
    Cloud c;
    c.x = {Vec3(-0.3, 1.7, 2.2)};
    c.r = {0.01};
    const GridResult g = runGrid(c, 0.025, 0.005);
    EXPECT_EQ(g.order, (std::vector<Index>{0}));
    EXPECT_EQ(g.row, (std::vector<Index>{0, 0}));
    EXPECT_TRUE(g.other.empty());
}

TEST(CellGrid, TwoParticlesPairOnlyWithinReach) {
    const double r = 0.01, skin = 0.002, h = 2.0 * r + skin;
    // Same voxel, touching.
    {
        Cloud c{{Vec3(0.001, 0.001, 0.001), Vec3(0.015, 0.001, 0.001)}, {r, r}};
        ASSERT_EQ(voxelOf(c.x[0], h), voxelOf(c.x[1], h));
        const GridResult g = runGrid(c, h, skin);
        EXPECT_EQ(csrPairs(g.row, g.other, 2), (PairList{{0, 1}}));
    }
    // Neighbouring voxels, within reach (gap smaller than the skin).
    {
        Cloud c{{Vec3(0.0215, 0.01, 0.01), Vec3(0.0225 + 0.02, 0.01, 0.01)}, {r, r}};
        ASSERT_NE(voxelOf(c.x[0], h), voxelOf(c.x[1], h));
        const GridResult g = runGrid(c, h, skin);
        EXPECT_EQ(csrPairs(g.row, g.other, 2), (PairList{{0, 1}}));
    }
    // Neighbouring voxels, beyond reach.
    {
        Cloud c{{Vec3(0.0, 0.01, 0.01), Vec3(0.0 + 2.0 * r + skin * 1.5, 0.01, 0.01)}, {r, r}};
        const GridResult g = runGrid(c, h, skin);
        EXPECT_EQ(g.row, (std::vector<Index>{0, 0, 0}));
        EXPECT_TRUE(g.other.empty());
        EXPECT_TRUE(rubble::bruteForcePairs(g.sorted.x, g.sorted.r, skin).empty());
    }
}

TEST(CellGrid, FindPairsIsIdenticalForOneAndTwoThreads) {
    const double skin = 0.001;
    const Cloud c = randomCloud(3000, -0.15, 0.15, 0.004, 0.008, 61);
    const double h = 2.0 * maxOf(c.r) + skin;
    GridResult one, two;
    {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
        one = runGrid(c, h, skin);
    }
    {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
        two = runGrid(c, h, skin);
    }
    EXPECT_EQ(one.order, two.order);
    EXPECT_EQ(one.row, two.row);
    EXPECT_EQ(one.other, two.other);
    EXPECT_FALSE(one.other.empty());
}

TEST(CellGrid, CellOrderIsAPermutationGroupingVoxelsWithTiesById) {
    // Stable ids differ from slots, so "ties by id" is visible.
    const double h = 0.02;
    const Cloud c = randomCloud(3000, -0.1, 0.1, 0.005, 0.005, 71);
    std::vector<Index> id = iotaIds(c.x.size());
    std::shuffle(id.begin(), id.end(), std::mt19937_64(72));
    const CellGrid grid(h);
    const std::vector<Index> order = grid.cellOrder(c.x, id);
    ASSERT_TRUE(isPermutation(order, c.x.size()));

    std::set<Voxel> finished;
    std::size_t runs = 0;
    for (std::size_t s = 0; s < order.size(); ++s) {
        const Voxel v = voxelOf(c.x[order[s]], h);
        const bool continues = s > 0 && voxelOf(c.x[order[s - 1]], h) == v;
        if (continues) {
            EXPECT_LT(id[order[s - 1]], id[order[s]]) << "ids not ascending within a voxel at slot " << s;
        } else {
            EXPECT_FALSE(finished.count(v)) << "voxel (" << v.i << ", " << v.j << ", " << v.k
                                            << ") appears in two separate runs (slot " << s << ")";
            finished.insert(v);
            ++runs;
        }
    }
    EXPECT_LT(runs, c.x.size()) << "the set should have voxels holding several particles";

    CellGrid built(h);
    std::vector<Vec3> sorted;
    for (Index s : order) sorted.push_back(c.x[s]);
    built.build(sorted);
    EXPECT_EQ(built.occupiedVoxels(), runs);
}

TEST(CellGrid, CellOrderIsDeterministicAndThreadCountIndependent) {
    const double h = 0.012;
    const Cloud c = randomCloud(20000, -0.3, 0.3, 0.005, 0.005, 81);
    std::vector<Index> id = iotaIds(c.x.size());
    std::shuffle(id.begin(), id.end(), std::mt19937_64(82));
    // Duplicate positions (equal keys) make the id tie-break matter.
    std::vector<Vec3> x = c.x;
    for (std::size_t k = 0; k + 1 < x.size(); k += 7) x[k + 1] = x[k];
    const CellGrid grid(h);
    const std::vector<Index> first = grid.cellOrder(x, id);
    EXPECT_EQ(grid.cellOrder(x, id), first);
    std::vector<Index> one, two;
    {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
        one = grid.cellOrder(x, id);
    }
    {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
        two = grid.cellOrder(x, id);
    }
    EXPECT_EQ(one, first);
    EXPECT_EQ(two, first);
}

TEST(CellGrid, NonFinitePositionThrows) {
    const CellGrid grid(0.02);
    const double bad[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                          -std::numeric_limits<double>::infinity()};
    for (double v : bad)
        for (int axis = 0; axis < 3; ++axis) {
            std::vector<Vec3> x = {Vec3(0.0, 0.0, 0.0), Vec3(0.01, 0.02, 0.03), Vec3(0.1, 0.1, 0.1)};
            x[1][axis] = v;
            EXPECT_THROW(grid.cellOrder(x, iotaIds(x.size())), std::runtime_error) << "value " << v << " on axis " << axis;
        }
}

TEST(CellGrid, PositionBeyondIndexRangeThrows) {
    const double h = 0.5;
    const CellGrid grid(h);
    const double limit = std::ldexp(1.0, 20) * h;
    std::vector<Vec3> x = {Vec3(0.0, 0.0, 0.0), Vec3(0.0, -limit, 0.0)};
    EXPECT_THROW(grid.cellOrder(x, iotaIds(x.size())), std::runtime_error);
    x[1] = Vec3(0.0, 0.0, 2.0 * limit);
    EXPECT_THROW(grid.cellOrder(x, iotaIds(x.size())), std::runtime_error);
}

TEST(CellGrid, NonPositiveVoxelSizeIsRefused) {
    EXPECT_THROW(CellGrid(0.0), std::invalid_argument);
    EXPECT_THROW(CellGrid(-0.01), std::invalid_argument);
    EXPECT_THROW(CellGrid(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

}  // namespace
