// The per-step FE passes: element forces per part (constant-stress hexahedra with FB hourglass
// control and bulk viscosity, a template over the material), and the node pass (CSR gather of the
// element-node slot forces, loads, gravity, mass damping, prescribed velocities, central difference).
#pragma once

#include "rubble/engine/fem/fe_mesh.hpp"

#include <limits>
#include <span>

namespace rubble::fem {

/// What an element pass saw: the smallest critical step among its alive elements, inverted
/// elements (stops the run) and elements flagged by the material's erosion criterion.
struct ElementPassResult {
    double critical_dt = std::numeric_limits<double>::infinity();
    Index critical_element = 0;
    bool critical_is_beam = false;  ///< critical_element indexes Beams rather than Hexahedra
    bool inverted = false;
    Index inverted_element = 0;
    std::size_t erosion_flags = 0;
    std::size_t full_switches = 0;  ///< one-point elements whose damage reached their part's full_integration_damage
    void join(const ElementPassResult& o);
};

/// Stress update over the last interval t(n-1) .. t(n) (dt_strain, 0 at the first step): D and W of
/// v(n-1/2) at the mid-step geometry x(n) - dt_strain/2 v(n-1/2), the stress turned by the
/// Hughes-Winget rotation, strain increment D dt_strain; forces at x(n) into slot_force[8 e + k],
/// element energies. `Material` is the alternative of the part's SolidMaterialModel.
template <class Material>
ElementPassResult hexahedronForces(FeMesh& mesh, const SolidPart& part, const Material& material, double dt_strain,
                                   std::span<Vec3> slot_force);

/// Node → slot CSR of every element-node force slot (hexahedron e node k: slot 8 e + k; beam b
/// node k: slot 8 H + 2 b + k; beam-in-solid tie t, host node k: 8 H + 2 B + 8 t + k), rows in
/// slot order so the gather sums in a fixed order.
struct NodeSlots {
    std::vector<Index> begin;  ///< size nodes + 1
    std::vector<Index> slot;
    std::size_t slots = 0;
    std::size_t load_offset = 0;   ///< nodal load l: slot load_offset + l
    std::vector<Index> load_node;  ///< the loads' nodes when the CSR was built
};
NodeSlots buildNodeSlots(const FeMesh& mesh);

struct NodePassResult {
    double kinetic = 0.0, potential = 0.0;  ///< at t(n), on energy steps
    double kinetic_rotation = 0.0;          ///< of the beam rotation DOFs (added by the rotation engine)
    double external_power_dt = 0.0;         ///< this step's load work F(n) . v(n+1/2) dt
    double boundary_power_dt = 0.0;         ///< this step's work of the prescribed velocities
    double damping_power_dt = 0.0;          ///< this step's mass-damping dissipation
    double input_power_dt = 0.0;            ///< this step's work of the external-force input (the coupling's reactions)
    bool finite = true;
    Index nonfinite_node = 0;
    void join(const NodePassResult& o);
};

/// Writes the loads (ramped at `time`) into their slots, gathers slot forces and gravity per node, applies mass damping
/// and prescribed velocities, then v(n+1/2) = v(n-1/2) + a (dt_prev + dt) / 2, x(n+1) = x(n) + v dt.
NodePassResult nodeUpdate(FeMesh& mesh, const NodeSlots& slots, std::span<Vec3> slot_force, const Vec3& gravity,
                          double time, double dt_prev, double dt, bool measure_energy);

/// Internal and hourglass energy of the alive hexahedra (summed in element order).
struct ElementEnergies {
    double internal = 0.0, hourglass = 0.0;
};
ElementEnergies elementEnergies(const FeMesh& mesh);

}  // namespace rubble::fem
