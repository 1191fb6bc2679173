// CellGrid on an OpenVDB Int64 tree: each active voxel stores the packed [begin, end) slot range
// of its particles in the cell-sorted arrays; the pair sweep walks particles in slot order with one
// leaf cache per task (no allocation per query), chunk outputs concatenated in chunk order.
#include "rubble/engine/search/cell_grid.hpp"

#include "vdb_tree.hpp"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace rubble {

struct CellGrid::Tree {
    vdb::Root<std::int64_t> root{0};
};

namespace {
constexpr int kMaxCell = 1 << 20;
constexpr std::size_t kChunk = 512;

vdb::Coord cellOf(const Vec3& x, double inv_h) {
    return vdb::Coord(static_cast<int>(std::floor(x[0] * inv_h)), static_cast<int>(std::floor(x[1] * inv_h)),
                          static_cast<int>(std::floor(x[2] * inv_h)));
}

std::uint64_t spreadBits18(std::uint64_t v) {  // interleave 18 bits with two zero bits each
    std::uint64_t r = 0;
    for (int b = 0; b < 18; ++b) r |= ((v >> b) & 1ull) << (3 * b);
    return r;
}

std::uint64_t cellKey(const vdb::Coord& c) {
    const auto leaf = [](int v) { return static_cast<std::uint64_t>((v >> 3) + (1 << 17)); };
    const std::uint64_t morton = spreadBits18(leaf(c.x())) << 2 | spreadBits18(leaf(c.y())) << 1 | spreadBits18(leaf(c.z()));
    const std::uint64_t voxel = static_cast<std::uint64_t>((c.x() & 7) << 6 | (c.y() & 7) << 3 | (c.z() & 7));
    return morton << 9 | voxel;
}

// The 13 forward neighbours of the 26: every unordered voxel pair is visited once.
constexpr std::array<std::array<int, 3>, 13> kForward = {{{1, -1, -1}, {1, -1, 0}, {1, -1, 1}, {1, 0, -1}, {1, 0, 0},
                                                          {1, 0, 1}, {1, 1, -1}, {1, 1, 0}, {1, 1, 1}, {0, 1, -1},
                                                          {0, 1, 0}, {0, 1, 1}, {0, 0, 1}}};
}  // namespace

CellGrid::CellGrid(double voxel_size) : voxel_size_(voxel_size), tree_(std::make_unique<Tree>()) {
    if (!(voxel_size > 0.0) || !std::isfinite(voxel_size))
        throw std::invalid_argument("cell grid voxel size must be positive, got " + std::to_string(voxel_size));
}
CellGrid::~CellGrid() = default;
CellGrid::CellGrid(CellGrid&&) noexcept = default;
CellGrid& CellGrid::operator=(CellGrid&&) noexcept = default;

std::vector<Index> CellGrid::cellOrder(std::span<const Vec3> x, std::span<const Index> id) const {
    const double inv_h = 1.0 / voxel_size_;
    struct Keyed { std::uint64_t key; Index id; Index slot; };
    std::vector<Keyed> keyed(x.size());
    const double limit = static_cast<double>(kMaxCell) * voxel_size_;
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (!x[i].allFinite() || x[i].cwiseAbs().maxCoeff() >= limit)
            throw std::runtime_error("particle " + std::to_string(id[i]) + " is at a non-finite or out-of-range position (" +
                                     std::to_string(x[i][0]) + ", " + std::to_string(x[i][1]) + ", " +
                                     std::to_string(x[i][2]) + ")");
        keyed[i] = {cellKey(cellOf(x[i], inv_h)), id[i], static_cast<Index>(i)};
    }
    tbb::parallel_sort(keyed.begin(), keyed.end(),
                       [](const Keyed& a, const Keyed& b) { return a.key != b.key ? a.key < b.key : a.id < b.id; });
    std::vector<Index> order(x.size());
    for (std::size_t s = 0; s < x.size(); ++s) order[s] = keyed[s].slot;
    return order;
}

void CellGrid::build(std::span<const Vec3> x) {
    tree_->root.clear();
    const double inv_h = 1.0 / voxel_size_;
    vdb::LeafWriter<std::int64_t> writer(tree_->root);
    std::size_t begin = 0;
    while (begin < x.size()) {
        const vdb::Coord c = cellOf(x[begin], inv_h);
        std::size_t end = begin + 1;
        while (end < x.size() && cellOf(x[end], inv_h) == c) ++end;
        writer.setOn(c, static_cast<std::int64_t>(begin << 32 | end));
        begin = end;
    }
}

std::size_t CellGrid::occupiedVoxels() const { return tree_->root.onVoxelCount(); }

void CellGrid::findPairs(std::span<const Vec3> x, std::span<const double> r, double skin, std::vector<Index>& row,
                         std::vector<Index>& other) const {
    const std::size_t n = x.size();
    const std::size_t chunks = (n + kChunk - 1) / kChunk;
    std::vector<std::vector<Index>> chunk_other(chunks);
    row.assign(n + 1, 0);
    const double inv_h = 1.0 / voxel_size_;
    tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t chunk) {
        vdb::ConstLeafCache<std::int64_t> acc(tree_->root);
        std::vector<Index>& out = chunk_other[chunk];
        const std::size_t lo = chunk * kChunk, hi = std::min(n, lo + kChunk);
        const auto scan = [&](std::size_t i, std::size_t jb, std::size_t je) {
            for (std::size_t j = jb; j < je; ++j) {
                const double reach = r[i] + r[j] + skin;
                if ((x[i] - x[j]).squaredNorm() < reach * reach) out.push_back(static_cast<Index>(j));
            }
        };
        // Particles of one voxel are consecutive: its neighbour ranges are probed once per voxel.
        vdb::Coord voxel(std::numeric_limits<int>::max());
        std::size_t own_end = 0, ranges = 0;
        std::array<std::pair<std::size_t, std::size_t>, kForward.size()> range;
        for (std::size_t i = lo; i < hi; ++i) {
            const std::size_t before = out.size();
            const vdb::Coord c = cellOf(x[i], inv_h);
            if (c != voxel) {
                voxel = c;
                std::int64_t packed = 0;
                acc.probe(c, packed);
                own_end = static_cast<std::size_t>(packed & 0xffffffff);
                ranges = 0;
                for (const auto& d : kForward)
                    if (acc.probe(c.offsetBy(d[0], d[1], d[2]), packed))
                        range[ranges++] = {static_cast<std::size_t>(packed >> 32), static_cast<std::size_t>(packed & 0xffffffff)};
            }
            scan(i, i + 1, own_end);
            for (std::size_t q = 0; q < ranges; ++q) scan(i, range[q].first, range[q].second);
            row[i + 1] = static_cast<Index>(out.size() - before);
        }
    });
    for (std::size_t i = 0; i < n; ++i) row[i + 1] += row[i];
    if (row[n] > other.capacity()) other.reserve(row[n] + row[n] / 4);  // counts fluctuate between rebuilds
    other.resize(row[n]);
    tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t chunk) {
        std::copy(chunk_other[chunk].begin(), chunk_other[chunk].end(), other.begin() + row[chunk * kChunk]);
    });
}

std::vector<std::pair<Index, Index>> bruteForcePairs(std::span<const Vec3> x, std::span<const double> r, double skin) {
    std::vector<std::pair<Index, Index>> pairs;
    for (std::size_t i = 0; i < x.size(); ++i)
        for (std::size_t j = i + 1; j < x.size(); ++j) {
            const double reach = r[i] + r[j] + skin;
            if ((x[i] - x[j]).squaredNorm() < reach * reach) pairs.emplace_back(static_cast<Index>(i), static_cast<Index>(j));
        }
    return pairs;
}

}  // namespace rubble
