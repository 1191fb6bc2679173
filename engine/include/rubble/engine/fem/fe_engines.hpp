// The FE engines of the pipeline (only scenes with a mesh get them): one element engine per solid
// part (a template over its material) and per beam part, the tied-force transfer, the node engine
// (gather, loads, central difference), the tie follow-up and beam rotations, and erosion when
// some part's material can erode.
#pragma once

#include "rubble/engine/fem/beam_in_solid.hpp"
#include "rubble/engine/fem/erosion.hpp"
#include "rubble/engine/fem/fem_passes.hpp"
#include "rubble/engine/pipeline.hpp"

#include <vector>

namespace rubble::fem {

/// Scratch shared by the FE engines of one pipeline (not state: rebuilt from the mesh).
struct FeWorkspace {
    NodeSlots slots;
    std::vector<Vec3> slot_force;
    TieTransferPlan tie_plan;                ///< the beam-in-solid ties by host (with ties only)
    std::vector<std::uint32_t> use_count;    ///< alive elements per node (erosion only)
    std::vector<std::uint8_t> beam_counted;  ///< 1 once a dead beam's nodes were counted down
    ErosionStep last_erosion;                ///< what this step's erosion changed (for the face search)
};

/// Whether some solid or beam part's material can erode.
bool meshCanErode(const FeMesh& mesh);

/// Adds the FE engines of the scene's mesh and creates pipeline.fe. Throws SceneRefused when a
/// nodal load acts on a tied beam node.
void addFeEngines(Scene& scene, Pipeline& pipeline);

}  // namespace rubble::fem
