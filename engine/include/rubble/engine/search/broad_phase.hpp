// Verlet-list broad phase: on rebuild, re-sort particles by cell, rebuild the particle–particle
// half list (CellGrid) and the particle–wall candidate list, carry the tangential history over by
// stable ids, and build the incoming CSR that makes the force gather deterministic.
#pragma once

#include "rubble/engine/scene.hpp"
#include "rubble/engine/search/cell_grid.hpp"

namespace rubble {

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
};

}  // namespace rubble
