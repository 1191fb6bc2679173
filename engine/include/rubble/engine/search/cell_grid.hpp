// Particle broad phase: particles binned into voxels of an OpenVDB sparse tree (voxel -> range of a
// cell-sorted particle array), candidate pairs from each voxel and its 13 forward neighbours
// (half stencil). OpenVDB types stay inside src/search/vdb_cell_grid.cpp.
#pragma once

#include "rubble/engine/types.hpp"

#include <memory>
#include <span>
#include <vector>

namespace rubble {

class CellGrid {
public:
    /// voxel_size must be at least the largest interaction distance (d_max + skin).
    explicit CellGrid(double voxel_size);
    ~CellGrid();
    CellGrid(CellGrid&&) noexcept;
    CellGrid& operator=(CellGrid&&) noexcept;

    double voxelSize() const { return voxel_size_; }

    /// Storage order that groups particles by voxel (leaf-major Morton, voxel-minor), ties by id:
    /// deterministic for any thread count. Throws std::runtime_error for non-finite positions or
    /// positions beyond the grid's index range (+-2^20 voxels).
    std::vector<Index> cellOrder(std::span<const Vec3> x, std::span<const Index> id) const;

    /// Bins already cell-ordered positions into the sparse tree.
    void build(std::span<const Vec3> x);

    /// Half list of pairs with |x_i - x_j| < r_i + r_j + skin, CSR by owner slot (owner = the
    /// particle in the voxel that comes first in the half stencil; within a voxel, the lower slot).
    void findPairs(std::span<const Vec3> x, std::span<const double> r, double skin,
                   std::vector<Index>& row, std::vector<Index>& other) const;

    std::size_t occupiedVoxels() const;

private:
    struct Tree;
    double voxel_size_;
    std::unique_ptr<Tree> tree_;
};

/// O(N^2) reference with the same contact criterion (tests and benchmarks), pairs (i < j).
std::vector<std::pair<Index, Index>> bruteForcePairs(std::span<const Vec3> x, std::span<const double> r,
                                                     double skin);

}  // namespace rubble
