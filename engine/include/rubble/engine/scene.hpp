// Scene: everything one simulation advances (state, walls, contact table and lists, clock,
// settings, energy ledger). No globals: several Scenes can live in one process.
#pragma once

#include "rubble/engine/contact_list.hpp"
#include "rubble/engine/contact_table.hpp"
#include "rubble/engine/energy.hpp"
#include "rubble/engine/fem/fe_mesh.hpp"
#include "rubble/engine/particles.hpp"
#include "rubble/engine/walls.hpp"
#include "rubble/materials/penalty_contact.hpp"

#include <string>
#include <vector>

namespace rubble {

/// Knobs of the time loop and its stability guards (scene keys simulation.*).
struct SimulationSettings {
    double end_time = 1.0;
    double dt_fixed = 0.0;             ///< > 0: use this step (refused if above the critical step)
    double dt_safety = 0.2;            ///< dt = dt_safety * critical step otherwise
    double output_interval = 0.01;
    Vec3 gravity = Vec3(0.0, 0.0, -9.81);
    double skin = 0.0;                 ///< Verlet skin; 0 = 0.1 * smallest diameter
    double max_overlap_ratio = 0.5;    ///< stop when overlap / min radius exceeds this
    double max_energy_growth = 0.1;    ///< stop when energy exceeds its sources by this share of the energy in play
    double max_energy_loss = 0.05;     ///< stop when energy falls short of its sinks by this share of the energy in play
};

/// Particle–mesh contact (scene keys coupling.*): penalty contact of the spheres with the exterior
/// faces of the hexahedra and the exposed rebar (PAPER §5), in scenes with particles and a mesh.
struct CouplingSettings {
    bool enabled = true;        ///< false: particles and mesh do not meet
    bool rebar = true;          ///< particles meet rebar segments once the concrete around them eroded
    PenaltyParameters penalty;  ///< SLSFAC, SOFSCL (Eq. 22 and the soft constraint)
    double node_skin = 0.0;     ///< Verlet skin of the mesh nodes, m; 0 = four times the particles' skin
    std::uint16_t material = 0; ///< contact-table entry of the mesh (friction, damping, ShearK, no-tension clip)
    bool has_material = false;  ///< false until setMeshContact (the pipeline then takes the particles' own)
};

struct Scene {
    std::string name = "scene";
    Particles particles;
    Walls walls;
    FeMesh mesh;   ///< the finite-element model (empty in pure-DEM scenes)
    ContactTable contact_table;
    PairContacts pairs;
    WallContacts wall_contacts;
    SimulationSettings settings;
    CouplingSettings coupling;
    EnergyLedger energy;

    double time = 0.0;
    double dt = 0.0;           ///< step n -> n+1
    double dt_previous = 0.0;  ///< step n-1 -> n (0 before the first step); FE central difference
    std::uint64_t step = 0;
    std::uint64_t rebuilds = 0;

    double skin() const;
    /// Adds a wall with its own material: its contact with particle material 0 uses `contact`.
    Index addWall(const std::string& wall_name, const ContactPairParameters& contact,
                  const Vec3& velocity = Vec3::Zero());
    /// The contact parameters of particle material 0 against the mesh (its own contact-table entry;
    /// the stiffness comes from the penalty rule, not from norm_k).
    void setMeshContact(const ContactPairParameters& contact);
};

}  // namespace rubble
