// mesh.h5 (+ mesh.xdmf): the finite-element mesh that `rubble mesh` writes and FE scenes read.
#pragma once

#include "rubble/engine/io/file_format.hpp"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace rubble::io {

/// The largest component code (5 foundation, see MeshData); a larger one is refused.
inline constexpr std::uint8_t kMaxMeshComponent = 5;

/// The largest side code (0 interior, 1 front = impact face, 2 rear, 3 left, 4 right).
inline constexpr std::uint8_t kMaxMeshSide = 4;

/// A named set of nodes (monitor lines, floor levels, member feet).
struct MeshNodeSet {
    std::string name;
    std::vector<std::uint32_t> nodes;
};

/// A finite-element mesh as plain arrays (SI). Hexahedra in LS-DYNA/VTK node order.
struct MeshData {
    std::vector<Eigen::Vector3d> nodes;
    std::vector<std::array<std::uint32_t, 8>> hexahedra;
    // per hexahedron (0 none, 1 wall, 2 column, 3 beam, 4 slab, 5 foundation), may be empty = all 0
    std::vector<std::uint8_t> hexahedron_component;
    std::vector<std::array<std::uint32_t, 2>> beams;  // rebar segments (node pairs), may be empty
    std::vector<double> beam_diameter;                // per beam, m (required when beams are present)
    std::vector<std::uint8_t> beam_component;         // per beam, may be empty
    // building meshes (`rubble mesh`); each may be empty
    std::vector<std::uint8_t> hexahedron_level;       // per hexahedron: 0 foundation, s + 1 for storey s
    std::vector<std::uint8_t> hexahedron_side;        // per hexahedron: 0 interior .. kMaxMeshSide
    std::vector<std::uint8_t> node_fixed;             // per node: 1 = all degrees of freedom fixed
    std::vector<std::array<std::uint32_t, 2>> beam_host;  // per beam: the hexahedra holding its two nodes
    std::vector<MeshNodeSet> node_sets;
};

/// Writes mesh.h5 (datasets /nodes n x 3 float64, /hexahedra m x 8 uint32, /hexahedron_component m uint8,
/// /beams k x 2 uint32, /beam_diameter k float64, /beam_component k uint8; an attribute "format" = "rubble-mesh-1"
/// on the root) and, if xdmf_path is not empty, an XDMF 3 file showing the hexahedra (with the component as cell data)
/// and the beams (Polyline) over the same node geometry, pointing at the .h5 by a relative path. Both written under
/// "<name>.tmp" and renamed. Throws std::invalid_argument for inconsistent data (sizes, node index out of range),
/// std::runtime_error naming the file when HDF5 fails.
///
/// Building meshes add /hexahedron_level m uint8, /hexahedron_side m uint8, /node_fixed n uint8,
/// /beam_host k x 2 uint32 and one 1-D uint32 dataset per node set under the group /node_sets;
/// the XDMF shows level and side as cell data, fixed as node data and each node set as a
/// Polyvertex grid "set NAME".
///
/// /nodes and /hexahedra are always written (possibly with 0 rows); an empty optional vector is
/// omitted (no beams: none of /beams, /beam_diameter, /beam_component). Also refused with
/// std::invalid_argument: a non-finite coordinate, a beam diameter that is not finite and positive,
/// a component code above kMaxMeshComponent. The XDMF grid is a spatial collection "mesh" of a
/// Hexahedron grid "hexahedra" (cell attribute "component" when written) and a Polyline grid
/// "beams" (cell attributes "diameter", "component" when written); a part with no cells is left out.
void writeMeshFile(const std::filesystem::path& h5_path, const MeshData& mesh,
                   const std::filesystem::path& xdmf_path = {});

/// Reads it back; throws std::runtime_error with a message naming the file and the dataset at fault
/// (missing file, not HDF5, missing /nodes or /hexahedra, wrong shape or type, node index out of range,
/// non-finite coordinate, wrong "format" attribute) — a user-facing message, since scene files point at mesh files.
///
/// Absent optional datasets give empty vectors; /beam_diameter is required when /beams has rows.
/// Coordinates and diameters may be stored as any floating-point type, indices and components as
/// any integer type (h5py's default int64 included); every value is range-checked (indices below
/// the node count, components at most kMaxMeshComponent, diameters finite and positive).
MeshData readMeshFile(const std::filesystem::path& h5_path);

}  // namespace rubble::io
