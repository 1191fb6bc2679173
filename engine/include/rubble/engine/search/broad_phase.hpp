// Verlet-list broad phase: on rebuild, re-sort particles by cell, rebuild the particle–particle
// half list (CellGrid) and the particle–wall candidate list, carry the tangential history over by
// the re-sort's slot map, and build the hand-over slots and incoming CSR of pairs that cross force blocks.
#pragma once

#include "rubble/engine/scene.hpp"
#include "rubble/engine/search/cell_grid.hpp"

namespace rubble {

/// History of one contact, filed under the new slot of its first body; b is the other body's new
/// slot (or a wall primitive's index); vectors are in the view of the first body.
struct SavedHistory {
    Vec3 shear;
    Index b;
    float normal_damping;                     ///< DashpotMemory's, single precision
    Eigen::Vector3f tangential_damping;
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
    /// Saved contact histories (pairs, walls) as CSR by the first body's new slot, and the map
    /// old slot -> new slot of the re-sort; kept between rebuilds (no fresh pages).
    std::vector<Index> history_row_[2];
    std::vector<Index> new_slot_;
    std::vector<Index> history_fill_;     ///< fill cursors of the CSRs built in a rebuild
    std::vector<Index> incoming_scratch_; ///< hand-over slot -> block-crossing pair, before inversion
    std::vector<SavedHistory> history_[2];
};

}  // namespace rubble
