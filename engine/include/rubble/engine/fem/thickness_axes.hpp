// The thin direction of each hexahedron of a part (physics.md §4.3): walking from an element across
// its opposite faces through elements of the same part, the run along each natural axis is the
// member's local extent; an axis whose run is at most a third of the next shortest is the member's
// thickness (a wall, a slab, a plate), and two integration points are placed along it.
#pragma once

#include "rubble/engine/fem/fe_mesh.hpp"

#include <cstdint>
#include <vector>

namespace rubble::fem {

/// No thin natural axis (a column, a cube of a block): the element keeps one point.
inline constexpr std::uint8_t kNoThicknessAxis = 255;

/// For each hexahedron of `part` (indexed from part.begin): the natural axis (0 xi, 1 eta, 2 zeta)
/// of the member's thickness, or kNoThicknessAxis. The run along an axis sums the elements' extents
/// (twice the length of their centre-line vector along that axis) across face-connected elements of
/// the part, in both directions. Throws std::out_of_range for a part index past the parts.
std::vector<std::uint8_t> thicknessAxes(const FeMesh& mesh, Index part);

}  // namespace rubble::fem
