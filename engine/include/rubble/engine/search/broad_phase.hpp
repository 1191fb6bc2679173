// Verlet-list broad phase: on rebuild, re-sort particles by cell, rebuild the particle–particle
// half list (CellGrid) and the particle–wall candidate list, carry the tangential history over by
// stable ids, and build the hand-over slots and incoming CSR of pairs that cross force blocks.
#pragma once

#include "rubble/engine/scene.hpp"
#include "rubble/engine/search/cell_grid.hpp"

namespace rubble {

/// History of one contact, filed under the stable id of its first body; b is the other body's id
/// (or a wall primitive's index); vectors are in the view of the first body.
struct SavedHistory {
    Index b;
    Vec3 shear;
    Vec3 tangential_damping;
    double damping_force_prev;
};

class BroadPhase {
public:
    /// The voxel size is d_max + skin of the scene's particles.
    explicit BroadPhase(const Scene& scene);

    /// Rebuild once some particle moved more than half the skin since the last rebuild.
    bool needsRebuild(double max_displacement_squared) const {
        return max_displacement_squared > 0.25 * skin_ * skin_;
    }
    void rebuild(Scene& scene);
    double skin() const { return skin_; }
    const CellGrid& grid() const { return grid_; }

private:
    double skin_;
    CellGrid grid_;
    /// Saved contact histories (pairs, walls) as CSR by stable id; kept between rebuilds.
    std::vector<Index> history_row_[2];
    std::vector<SavedHistory> history_[2];
};

}  // namespace rubble
