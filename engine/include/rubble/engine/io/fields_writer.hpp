// fields.h5 + fields.xdmf: particle and hexahedral-mesh snapshots over time that ParaView opens through the .xdmf.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>

namespace rubble::io {

/// One snapshot of the finite-element mesh. Hexahedra are in LS-DYNA/VTK node order.
struct MeshFields {
    std::span<const Eigen::Vector3d> position;      // current node positions (all nodes)
    std::span<const Eigen::Vector3d> displacement;  // per node
    std::span<const Eigen::Vector3d> velocity;      // per node
    std::span<const std::array<std::uint32_t, 8>> hexahedra;  // every element (alive or not)
    std::span<const std::uint8_t> alive;                       // per element
    std::span<const std::array<double, 6>> stress;  // per element, Cauchy xx yy zz xy yz zx, Pa
    std::span<const double> plastic_strain;          // per element, effective plastic strain
    std::span<const double> damage;                  // per element, 0..1
    std::span<const std::array<std::uint32_t, 2>> beams;  // every beam element (may be empty)
    std::span<const std::uint8_t> beam_alive;            // per beam
    std::span<const double> beam_axial_force;            // per beam, N
    bool eroded = false;  // also the eroded elements: the flag per element and a grid of them
    std::span<const double> internal_density;        // per element, internal work / reference volume, J/m^3 (may be empty)
    std::span<const double> hourglass_density;       // per element, hourglass work / reference volume, J/m^3 (with internal_density)
};

/// One wall drawn as a triangle surface (vertices and counter-clockwise triangles of them).
struct WallSurface {
    std::string name;
    std::span<const Eigen::Vector3d> vertices;
    std::span<const std::array<std::uint32_t, 3>> triangles;
};

/// Snapshots for ParaView. fields.h5 holds one group per snapshot "/snapshot_000000", ... (numbered
/// in the order they are begun) with an attribute "time". A snapshot is identified by its time:
/// writeParticles and writeMesh called with the same time, in either order, fill the same group
/// (a part written twice at one time begins a new snapshot); writeParticleForces and writeContacts
/// add to the group of the particles last written at that time, writeWalls to any. In the group:
/// - particles: position (n x 3 double), velocity (n x 3), angular_velocity (n x 3, optional:
///   empty span = skip), radius (n), id (n, uint32), polyvertex (n x 1 uint32, 0 .. n-1: the
///   connectivity of their Polyvertex grid, without which ParaView's Xdmf3 readers make no cells);
/// - writeParticleForces: force, torque (n x 3: what the contacts exert on each particle, N, N m);
/// - writeContacts: contacts (n_c x 2 uint32, rows of this snapshot's particle arrays) and
///   contact_normal_force (n_c, N);
/// - walls/wall_K/ (writeWalls, K = 0, 1, ... in the order given, attribute "name"): vertices
///   (n_v x 3), triangles (n_t x 3 uint32);
/// - mesh/ (writeMesh): nodes position, displacement, velocity (n x 3); every element: hexahedra
///   (n_e x 8 uint32), alive (n_e uint8), stress (n_e x 6, Cauchy xx yy zz xy yz zx), plastic_strain,
///   damage (n_e); the alive elements only, for display: hexahedra_alive (n_a x 8),
///   stress_tensor_alive (n_a x 9: the full symmetric tensor row by row, xx xy xz yx yy yz zx zy zz),
///   von_mises_alive, pressure_alive (-trace/3, compression positive), plastic_strain_alive,
///   damage_alive (n_a), element_id_alive (n_a uint32, index into the full arrays), with the
///   energy densities also internal_energy_density_alive, hourglass_energy_density_alive (n_a, J/m^3); with beams,
///   also beams (n_b x 2 uint32), beam_alive (uint8), beam_axial_force, and beams_alive (n_ba x 2),
///   beam_axial_force_alive, beam_id_alive; with MeshFields::eroded, also eroded (n_e uint8,
///   1 - alive) and the eroded elements' hexahedra_eroded (n_x x 8), element_id_eroded,
///   damage_eroded, plastic_strain_eroded (n_x).
/// fields.xdmf (XDMF 3, written at close) is a temporal collection; with particles alone each step
/// is a Polyvertex grid, else each step is a spatial collection of: the Polyvertex grid "particles"
/// (node attributes velocity, angular_velocity, radius, id, force, torque); the Polyline grid
/// "contacts" on the particle positions (cell attribute normal_force); one Triangle grid per wall,
/// named by the wall; a Hexahedron grid "hexahedra" of the alive elements (node attributes
/// displacement, velocity; cell attributes stress as an XDMF Tensor of 9 components, von_mises,
/// pressure, plastic_strain, damage, element_id, and internal_energy_density, hourglass_energy_density
/// when given); a Hexahedron grid "eroded" of the eroded elements
/// (element_id, damage, plastic_strain) and a Polyline grid "beams" of the alive beams
/// (axial_force, beam_id), the mesh grids sharing the node datasets. A grid with no cells is left
/// out. The stress is not an XDMF Tensor6: XDMF orders its components xx xy xz yy yz zz, which
/// ParaView's XDMF (2) reader follows while its Xdmf3 readers pass the six values through under
/// VTK's labels XX YY ZZ XY YZ XZ, so no one order reads right in both; the full tensor does
/// (tests/paraview/paraview_check.py checks it in all three). Xdmf3ReaderT and the XDMF reader give
/// each grid of a step as a block named after it; Xdmf3ReaderS (what pvpython's OpenDataFile picks)
/// makes them unnamed pieces of one dataset, in file order. HDF5 paths are relative to the .xdmf's
/// folder, so the run directory can be moved. Both files are written under "<name>.tmp" and
/// renamed by close(). Throws std::runtime_error naming the file when HDF5 fails.
class FieldsWriter {
public:
    FieldsWriter(const std::filesystem::path& h5_path, const std::filesystem::path& xdmf_path);
    ~FieldsWriter();  // closes (and renames) if close() was not called; never throws
    FieldsWriter(const FieldsWriter&) = delete;
    FieldsWriter& operator=(const FieldsWriter&) = delete;

    /// All spans hold one entry per particle (angular_velocity may be empty); else std::invalid_argument.
    void writeParticles(double time, std::span<const Eigen::Vector3d> position,
                        std::span<const Eigen::Vector3d> velocity,
                        std::span<const Eigen::Vector3d> angular_velocity, std::span<const double> radius,
                        std::span<const std::uint32_t> id);
    /// Node spans hold one entry per node, element spans one per hexahedron, beam spans one per
    /// beam, and connectivity names existing nodes; else std::invalid_argument naming the field.
    void writeMesh(double time, const MeshFields& mesh);
    /// Force and torque per particle of the particles last written at `time` (one entry each);
    /// std::logic_error when there are none, std::invalid_argument on a length mismatch.
    void writeParticleForces(double time, std::span<const Eigen::Vector3d> force,
                             std::span<const Eigen::Vector3d> torque);
    /// Contact pairs (rows of the particles last written at `time`) and their normal force.
    void writeContacts(double time, std::span<const std::array<std::uint32_t, 2>> pairs,
                       std::span<const double> normal_force);
    /// The walls as triangle surfaces; their triangles must name existing vertices.
    void writeWalls(double time, std::span<const WallSurface> walls);
    /// Closes fields.h5, writes fields.xdmf and renames both; later calls do nothing.
    void close();
    std::size_t snapshots() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace rubble::io
