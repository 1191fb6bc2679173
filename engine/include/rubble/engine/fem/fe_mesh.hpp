// FeMesh: structure-of-arrays state of the explicit finite-element model (DESIGN "Scene"): nodes,
// 8-node hexahedra in parts with per-element material state, 2-node beams, boundary conditions and
// loads. Element forces are written per element-node slot and gathered per node through a CSR.
#pragma once

#include "rubble/engine/fem/beams.hpp"
#include "rubble/engine/fem/exterior_faces.hpp"
#include "rubble/engine/fem/fe_materials.hpp"
#include "rubble/engine/types.hpp"

#include <array>
#include <string>
#include <vector>

namespace rubble {

/// Nodes: reference and current position, velocity at n - 1/2, lumped mass, prescribed motion.
struct FeNodes {
    std::vector<Vec3> x0;           ///< reference position
    std::vector<Vec3> x;            ///< position at step n
    std::vector<Vec3> v;            ///< velocity at n - 1/2 (central difference)
    std::vector<Vec3> f;            ///< total force at n (gathered internal + external), for output
    std::vector<double> mass;       ///< lumped mass of every element using the node (+ tied rebar)
    std::vector<std::uint8_t> prescribed;  ///< bit k set: velocity component k is bc_velocity[k]
    std::vector<Vec3> bc_velocity;
    std::vector<std::uint8_t> orphan;      ///< 1 once no alive element uses the node (out of the system)
    /// External-force input, as Particles::f_external: engines outside the FE model (the coupling)
    /// add nodal forces here; the node pass adds them after the element slots and clears them.
    /// Empty unless enabled; zero between steps.
    std::vector<Vec3> f_external;

    std::size_t size() const { return x.size(); }
    Index add(const Vec3& position) {
        x0.push_back(position);
        x.push_back(position);
        v.push_back(Vec3::Zero());
        f.push_back(Vec3::Zero());
        mass.push_back(0.0);
        prescribed.push_back(0);
        bc_velocity.push_back(Vec3::Zero());
        orphan.push_back(0);
        if (!f_external.empty()) f_external.push_back(Vec3::Zero());
        return static_cast<Index>(x.size() - 1);
    }
};

/// Viscous and Stiffness: Flanagan–Belytschko (LS-DYNA IHQ 2 and 4), k = QH (lambda + 2 mu) b.b / V.
/// Physical: stiffness per mode and direction in the element's co-rotational frame equal to the
/// energy of that mode as a continuum (bending modes (4/3) E l_w l_o / l_j, warping modes
/// (4/3) G l_j (l_m^2 + l_n^2) / (l_m l_n)), so QH = 1 bends a rectangular element exactly, in
/// the spirit of Belytschko & Bindeman (1993) and LS-DYNA IHQ 6 with QH = 1.
enum class HourglassForm : std::uint8_t { Viscous, Stiffness, Physical };

/// Hourglass control of a part.
struct HourglassControl {
    HourglassForm form = HourglassForm::Viscous;
    double coefficient = 0.1;  ///< QH
};

/// Hexahedra [begin, end) made of one material (LS-DYNA *PART).
struct SolidPart {
    std::string name;
    Index begin = 0, end = 0;
    SolidMaterialModel material;
    HourglassControl hourglass;
    std::size_t history_stride = 0;  ///< material history doubles per element
    std::size_t history_offset = 0;  ///< where this part's elements start in Hexahedra::history
    int thickness_points = 1;        ///< 2: two points through the thickness of thin elements (FeMesh::useThicknessPoints)
    /// An element whose damage reaches this, and whose hourglass work per reference volume reaches
    /// full_integration_hourglass (J/m^3), switches to eight points (FeMesh::useFullIntegration); > 1: never.
    double full_integration_damage = 2.0;
    double full_integration_hourglass = 0.0;
};

/// Building components a hexahedron or beam can belong to (mesh_summary.json names).
enum class Component : std::uint8_t { None, Wall, Column, Beam, Slab, Foundation };
/// Their names, in enum order (scene keys, summaries, timeseries groups).
inline constexpr std::array<const char*, 6> kComponentNames{"none", "wall", "column", "beam", "slab", "foundation"};

/// 8-node constant-stress hexahedra (LS-DYNA ELFORM 1) in LS-DYNA/VTK node order.
struct Hexahedra {
    std::vector<std::array<Index, 8>> nodes;
    std::vector<std::uint16_t> part;
    std::vector<std::uint8_t> component;
    std::vector<std::uint8_t> alive;
    std::vector<materials::SymTensor> stress;         ///< Cauchy stress at n, xx yy zz xy yz zx
    std::vector<std::array<double, 12>> hourglass;    ///< stiffness form: hourglass forces Q_i,alpha
    std::vector<double> volume0;                      ///< reference volume
    std::vector<double> plastic_strain, damage;
    std::vector<double> internal_energy;              ///< work of the stress (and bulk viscosity), J
    std::vector<double> hourglass_energy;             ///< work of the hourglass forces, J
    std::vector<std::uint8_t> erode_flag;             ///< set by the material this step
    std::vector<double> history;                      ///< material history, part by part
    // Two points through the thickness (allocated once a part uses them; physics.md §4.3). For such an
    // element stress, plastic_strain and damage above hold the mean of its two points.
    std::vector<std::uint8_t> thickness_axis;         ///< natural axis of the member's thickness, or fem::kNoThicknessAxis
    std::vector<materials::SymTensor> point_stress;   ///< 2 e + k: the point at -1/sqrt(3) (k = 0) and +1/sqrt(3) of that axis
    std::vector<double> point_plastic_strain, point_damage;  ///< 2 e + k
    std::vector<std::uint8_t> point_eroded;           ///< 2 e + k: the material has flagged the point for erosion
    std::vector<double> history_upper;                ///< the + point's history, laid out as `history` (the - point's)
    // Eight points (2x2x2 Gauss), for the elements that have switched (FeMesh::switchToFullIntegration);
    // stress, plastic_strain and damage above then hold the volume means of the points.
    std::vector<std::int32_t> full_slot;              ///< k of the element's points 8 k + p, or -1 (allocated once a part may switch)
    std::vector<materials::SymTensor> full_stress;    ///< 8 k + p, p in the order of the corner nodes
    std::vector<double> full_plastic_strain, full_damage;  ///< 8 k + p
    std::vector<std::uint8_t> full_failed;            ///< 8 k + p: the material has flagged the point for erosion
    std::vector<double> full_history;                 ///< point p of k: history_stride doubles from full_history_offset[k] + p stride
    std::vector<std::size_t> full_history_offset;     ///< k
    std::vector<std::array<double, 24>> full_mode;    ///< k: the element's highest elastic mode (critical step), 3 n + i

    std::size_t size() const { return nodes.size(); }
};

/// A force on a node, ramped linearly from 0 over ramp_time (0 = applied at once).
struct NodalLoad {
    Index node = 0;
    Vec3 force = Vec3::Zero();
    double ramp_time = 0.0;
};

/// Integration and stabilisation settings (scene keys fem.*).
struct FeSettings {
    double dt_safety = 0.9;          ///< TSSFAC
    double bulk_linear = 0.06;       ///< LS-DYNA Q2
    double bulk_quadratic = 1.5;     ///< LS-DYNA Q1
    double mass_damping = 0.0;       ///< alpha [1/s]: force -alpha m v (dynamic relaxation)
    double velocity_ramp_time = 0.0; ///< prescribed velocities rise linearly from 0 over this time
};

struct FeMesh {
    FeNodes nodes;
    Hexahedra hexahedra;
    std::vector<SolidPart> solid_parts;
    Beams beams;
    std::vector<NodalLoad> loads;
    FeSettings settings;
    /// The faces of alive hexahedra with no alive element across them: the contact surface of the
    /// mesh, kept current through every erosion. Built by the pipeline whenever the scene has
    /// particles or something can erode (empty otherwise); hexahedra.alive stays the one record of
    /// which elements live (ExteriorFaces reads and erodes through it).
    fem::ExteriorFaces exterior;

    bool empty() const { return hexahedra.size() == 0 && beams.size() == 0; }
    /// Appends a part of hexahedra (node indices into `nodes`); allocates their state, adds their
    /// lumped mass rho V0 / 8 to each node. Throws std::invalid_argument for an inverted or
    /// degenerate element or a node index out of range.
    Index addSolidPart(const std::string& name, const SolidMaterialModel& material, const HourglassControl& hourglass,
                       const std::vector<std::array<Index, 8>>& elements, Component component = Component::None);

    /// Gives the thin elements of `part` (fem::thicknessAxes) two integration points through their
    /// thickness; allocates the point state of every hexahedron on first use. Returns how many
    /// elements of the part are thin. Throws std::out_of_range for a part index past the parts and
    /// std::invalid_argument for a part that has stepped already (its stress is not zero).
    std::size_t useThicknessPoints(Index part);

    /// Lets the elements of `part` switch to eight integration points (2x2x2, no hourglass control)
    /// once their damage reaches `damage` (in (0, 1]) and their hourglass work per reference
    /// volume `hourglass_density` (J/m^3, >= 0). Throws std::out_of_range for a part index past the
    /// parts and std::invalid_argument for a damage outside (0, 1], a negative or non-finite
    /// density or a part with two points through the thickness.
    void useFullIntegration(Index part, double damage, double hourglass_density = 0.0);

    /// Switches hexahedron `e` (of a part that may switch, alive, one point) to eight points: each
    /// starts from the element's stress and material state; its stored hourglass forces are
    /// dropped (their work stays booked as hourglass energy). Throws std::logic_error otherwise.
    void switchToFullIntegration(Index e);
};

}  // namespace rubble
