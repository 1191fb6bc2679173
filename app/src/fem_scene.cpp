// [fem] of a scene file: materials by name, structured hexahedral blocks as parts (their coincident
// nodes merged, so blocks that touch are one mesh), boundary conditions, loads and node monitors.
#include "rubble/app/fem_scene.hpp"
#include "rubble/engine/number_text.hpp"

#include "rubble/engine/fem/beam_in_solid.hpp"
#include "rubble/engine/fem/beam_parts.hpp"
#include "rubble/engine/io/mesh_file.hpp"
#include "rubble/geometry/hex_block.hpp"

#include <cmath>
#include <filesystem>
#include <algorithm>
#include <map>

namespace rubble::app {

namespace {

/// [[fem.materials]]: "elastic" and "plastic_kinematic" (MAT_003 with Cowper-Symonds, Table 3 rebar by
/// default; 1-D in beams, J2 in hexahedra) serve both; "cscm" (MAT_159 from f'c) serves hexahedra.
struct MaterialTable {
    std::map<std::string, SolidMaterialModel> solid;
    std::map<std::string, BeamMaterialModel> beam;
    std::map<std::string, std::string> type;
};

MaterialTable readMaterials(std::vector<TableReader> tables) {
    MaterialTable out;
    for (TableReader& t : tables) {
        const std::string name = t.string("name", "");
        if (name.empty()) t.fail("name", "", "each material needs a name");
        if (out.type.count(name)) t.fail("name", "\"" + name + "\"", "another material has this name");
        const std::string type = t.string("type", "elastic", {"elastic", "plastic_kinematic", "cscm"});
        // MAT_003 defaults to the paper's rebar (Table 3: 7850 kg/m^3, 200 GPa, 0.3); the others to concrete.
        const materials::PlasticKinematicParameters steel;
        const bool rebar = type == "plastic_kinematic";
        const double rho = t.number("density", rebar ? steel.density : 2400.0, Range::positive());
        out.type[name] = type;
        if (type == "cscm") {
            // MAT_159 from f'c and the aggregate size (physics.md §1.8 fits); E and nu follow from f'c.
            materials::CscmParameters c;
            // SI like every key: f'c in Pa, the aggregate size in m; a value in the old MPa or mm is refused.
            const double fc = t.number("fc", 28e6);
            if (fc >= 20.0 && fc <= 58.0)
                t.fail("fc", numberText(fc), "fc is in Pa: " + numberText(fc) + " MPa is fc = " + numberText(fc) + "e6");
            if (!(fc >= 20e6 && fc <= 58e6))
                t.fail("fc", numberText(fc), "must lie in [2e7, 5.8e7] Pa (20-58 MPa, the range of the CSCM default-parameter fits)");
            const double aggregate = t.number("aggregate_size", 0.019, Range::positive());
            if (aggregate >= 1.0)
                t.fail("aggregate_size", numberText(aggregate),
                       "aggregate_size is in m: " + numberText(aggregate) + " mm is aggregate_size = " + numberText(aggregate / 1e3));
            try {
                c = materials::cscmDefaults(fc / 1e6, aggregate * 1e3, rho);
            } catch (const std::invalid_argument& e) {
                t.fail("fc", "", e.what());
            }
            c.erode = t.number("erode", c.erode, Range::nonNegative());
            c.irate = t.boolean("rate_effects", c.irate);
            c.pre_damage = t.number("pre_damage", c.pre_damage, Range{0.0, 1.0, false, true});
            c.recov = t.number("recov", c.recov, Range::nonNegative());
            c.cap_retracts = t.boolean("cap_retracts", c.cap_retracts);
            c.pmod = t.number("pmod", c.pmod, Range::nonNegative());
            try {
                out.solid.emplace(name, materials::CscmConcrete(c));
            } catch (const std::invalid_argument& e) {
                t.fail("type", "\"cscm\"", e.what());
            }
            t.finish();
            continue;
        }
        const double e = t.number("young", rebar ? steel.young : 30e9, Range::positive());
        const double nu = t.number("poisson", rebar ? steel.poisson : 0.2, Range::open(-1.0, 0.5));
        if (type == "elastic") {
            out.solid.emplace(name, materials::ElasticIsotropic(rho, e, nu));
            out.beam.emplace(name, materials::UniaxialElastic(rho, e, nu));
        } else {
            materials::PlasticKinematicParameters k;
            k.density = rho;
            k.young = e;
            k.poisson = nu;
            k.yield_stress = t.number("yield_stress", k.yield_stress, Range::positive());
            k.tangent_modulus = t.number("tangent_modulus", k.tangent_modulus, {0.0, e, false, true});
            k.beta = t.number("beta", k.beta, Range::closed(0.0, 1.0));
            k.rate.c = t.number("cowper_symonds_c", k.rate.c, Range::nonNegative());
            k.rate.p = t.number("cowper_symonds_p", k.rate.p, Range::nonNegative());
            k.failure_strain = t.number("failure_strain", k.failure_strain, Range::nonNegative());
            out.beam.emplace(name, materials::PlasticKinematic(k));
            out.solid.emplace(name, materials::PlasticKinematicSolid(k));
        }
        t.finish();
    }
    return out;
}

/// `hourglass` and `hourglass_coefficient` of a solid part. QH: 0.1 is LS-DYNA's default for the FB
/// forms; the physical form is exact in bending at 1.
HourglassControl readHourglass(TableReader& t) {
    const std::string form = t.string("hourglass", "viscous", {"viscous", "stiffness", "physical"});
    HourglassControl hg;
    hg.form = form == "viscous" ? HourglassForm::Viscous : form == "stiffness" ? HourglassForm::Stiffness : HourglassForm::Physical;
    const bool physical = hg.form == HourglassForm::Physical;
    hg.coefficient = t.number("hourglass_coefficient", physical ? 1.0 : 0.1, Range::closed(0.0, physical ? 2.0 : 0.5));
    return hg;
}

/// The integration points of solid parts: `thickness_points` 2 gives the thin elements of parts [first, end) two
/// integration points through their thickness (FeMesh::useThicknessPoints);
/// `full_integration_damage` > 0 lets their elements switch to eight points at that damage and
/// `full_integration_hourglass` (J/m^3) of hourglass work per volume (FeMesh::useFullIntegration);
/// 0, the default, never.
void readIntegrationPoints(TableReader& t, FeMesh& mesh, Index first, Index end) {
    const long long points = t.integer("thickness_points", 1, 1, 2);
    if (points == 2)
        for (Index p = first; p < end; ++p) mesh.useThicknessPoints(p);
    const double damage = t.number("full_integration_damage", 0.0, Range::closed(0.0, 1.0));
    const double density = t.number("full_integration_hourglass", 0.0, Range::nonNegative());
    if (damage > 0.0) {
        if (points == 2) t.fail("full_integration_damage", numberText(damage), "cannot be combined with thickness_points = 2");
        for (Index p = first; p < end; ++p) mesh.useFullIntegration(p, damage, density);
    }
}

Component readComponent(TableReader& t) {
    const std::vector<std::string> names(kComponentNames.begin(), kComponentNames.end());
    const std::string c = t.string("component", "none", names);
    return static_cast<Component>(std::find(names.begin(), names.end(), c) - names.begin());
}

/// Node index of a position, merging coincident nodes of touching blocks (exact grid positions).
struct NodeMerger {
    std::map<std::array<double, 3>, Index> index;
    Index add(FeNodes& nodes, const Eigen::Vector3d& x) {
        const std::array<double, 3> key = {x.x(), x.y(), x.z()};
        auto it = index.find(key);
        if (it != index.end()) return it->second;
        const Index n = nodes.add(x);
        index.emplace(key, n);
        return n;
    }
};

void readBlocks(std::vector<TableReader> tables, const MaterialTable& table, FeMesh& mesh) {
    const auto& materials = table.solid;
    NodeMerger merger;
    for (std::size_t b = 0; b < tables.size(); ++b) {
        TableReader& t = tables[b];
        const std::string name = t.string("name", "block" + std::to_string(b));
        const std::string mat = t.string("material", "");
        auto it = materials.find(mat);
        if (it == materials.end())
            t.fail("material", "\"" + mat + "\"",
                   table.type.count(mat) ? "is not a solid material (" + table.type.at(mat) + ")" : "names no [[fem.materials]] entry");
        const Eigen::Vector3d lo = t.vector3("min", Eigen::Vector3d::Zero());
        const Eigen::Vector3d hi = t.vector3("max", Eigen::Vector3d::Ones());
        for (int k = 0; k < 3; ++k)
            if (!(hi[k] > lo[k])) t.fail("max", formatNumber(hi[k]), "must exceed min in every coordinate");
        const auto cells = t.integerTriple("cells", {1, 1, 1}, 1, 10000);
        const std::array<int, 3> n = {static_cast<int>(cells[0]), static_cast<int>(cells[1]), static_cast<int>(cells[2])};
        if (static_cast<double>(n[0]) * n[1] * n[2] > 5e7) t.fail("cells", "", "more than 5e7 elements in one block");
        const HourglassControl hg = readHourglass(t);
        const Component component = readComponent(t);
        const geometry::HexBlock block = geometry::hexBlock(lo, hi, n);
        std::vector<Index> map(block.nodes.size());
        for (std::size_t k = 0; k < block.nodes.size(); ++k) map[k] = merger.add(mesh.nodes, block.nodes[k]);
        std::vector<std::array<Index, 8>> elements(block.hexahedra.size());
        for (std::size_t e = 0; e < elements.size(); ++e)
            for (int k = 0; k < 8; ++k) elements[e][k] = map[block.hexahedra[e][k]];
        const Index part = mesh.addSolidPart(name, it->second, hg, elements, component);
        readIntegrationPoints(t, mesh, part, part + 1);
        t.finish();
    }
}

/// [[fem.beam_lines]]: straight rebar from `from` to `to` in `elements` beams; lines share the nodes
/// they meet at (never a hexahedron's: embedded rebar is tied, not merged). Returns the parts to
/// tie into the hexahedra (embed = true).
std::vector<Index> readBeamLines(std::vector<TableReader> tables, const MaterialTable& table, FeMesh& mesh) {
    NodeMerger merger;
    std::vector<Index> embedded;
    for (std::size_t b = 0; b < tables.size(); ++b) {
        TableReader& t = tables[b];
        const std::string name = t.string("name", "rebar" + std::to_string(b));
        const std::string mat = t.string("material", "");
        auto it = table.beam.find(mat);
        if (it == table.beam.end())
            t.fail("material", "\"" + mat + "\"",
                   table.type.count(mat) ? "is a solid-only material (" + table.type.at(mat) + ")" : "names no [[fem.materials]] entry");
        const Eigen::Vector3d from = t.vector3("from", Eigen::Vector3d::Zero());
        const Eigen::Vector3d to = t.vector3("to", Eigen::Vector3d::UnitX());
        if (!((to - from).norm() > 0.0)) t.fail("to", "", "must differ from `from`");
        const long long n = t.integer("elements", 1, 1, 1000000);
        const double diameter = t.number("diameter", 0.016, Range::positive());
        const std::string form = t.string("formulation", "truss", {"truss", "corotational"});
        fem::BeamOptions options;
        options.strain = t.string("strain", "engineering", {"engineering", "logarithmic"}) == "engineering"
                             ? AxialStrain::Engineering
                             : AxialStrain::Logarithmic;
        options.section = t.string("section", "resultant", {"resultant", "fibres"}) == "resultant" ? BeamSectionModel::Resultant
                                                                                                   : BeamSectionModel::Fibres;
        options.component = readComponent(t);
        const bool embed = t.boolean("embed", false);
        std::vector<Index> line;
        for (long long k = 0; k <= n; ++k) line.push_back(merger.add(mesh.nodes, from + (to - from) * (double(k) / double(n))));
        std::vector<std::array<Index, 2>> elements;
        for (long long k = 0; k < n; ++k) elements.push_back({line[k], line[k + 1]});
        try {
            const Index part = fem::addBeamPart(mesh, name, it->second,
                                                form == "truss" ? BeamFormulation::Truss : BeamFormulation::Corotational,
                                                elements, diameter, options);
            if (embed) embedded.push_back(part);
        } catch (const std::invalid_argument& e) {
            t.fail("from", "", e.what());
        }
        t.finish();
    }
    return embedded;
}

/// [[fem.meshes]]: hexahedra and rebar from an HDF5 mesh file (`rubble mesh` output, format
/// rubble-mesh-1) or, with building = true, from the scene's [building] table; one solid part per
/// building component, one beam part per (diameter, component); nodes the mesh flags fixed (the
/// foundation) are fixed unless fix_flagged_nodes = false. Returns the beam parts to tie into the
/// hexahedra.
std::vector<Index> readMeshFiles(std::vector<TableReader> tables, const MaterialTable& table,
                                 const io::MeshData* building, FeMesh& mesh, std::vector<io::MeshNodeSet>& node_sets) {
    std::vector<Index> embedded;
    for (std::size_t m = 0; m < tables.size(); ++m) {
        TableReader& t = tables[m];
        const std::string name = t.string("name", "mesh" + std::to_string(m));
        const bool from_building = t.boolean("building", false);
        std::string path = t.string("file", "");
        io::MeshData data;
        if (from_building) {
            if (!path.empty()) t.fail("file", "\"" + path + "\"", "give either file or building = true, not both");
            if (building == nullptr) t.fail("building", "true", "the scene has no [building] table");
            data = *building;
            path = "[building]";
        } else {
            if (path.empty()) t.fail("file", "", "each [[fem.meshes]] entry needs a file (or building = true)");
            if (std::filesystem::path(path).is_relative())
                path = (std::filesystem::path(t.file()).parent_path() / path).lexically_normal().string();
            try {
                data = io::readMeshFile(path);
            } catch (const std::exception& e) {
                t.fail("file", "\"" + path + "\"", e.what());
            }
        }
        const Eigen::Vector3d offset = t.vector3("offset", Eigen::Vector3d::Zero());
        const Index first = static_cast<Index>(mesh.nodes.size());
        for (const auto& x : data.nodes) mesh.nodes.add(x + offset);
        for (io::MeshNodeSet set : data.node_sets) {
            for (auto& n : set.nodes) n += first;
            node_sets.push_back(std::move(set));
        }
        if (t.boolean("fix_flagged_nodes", true))
            for (std::size_t n = 0; n < data.node_fixed.size(); ++n)
                if (data.node_fixed[n] != 0) mesh.nodes.prescribed[first + n] = 0b111;  // bc_velocity stays zero
        const auto shift = [&](auto conn) {
            for (auto& k : conn) k += first;
            return conn;
        };
        if (!data.hexahedra.empty()) {
            const std::string mat = t.string("material", "");
            auto it = table.solid.find(mat);
            if (it == table.solid.end()) t.fail("material", "\"" + mat + "\"", "names no solid [[fem.materials]] entry");
            const HourglassControl hg = readHourglass(t);
            std::map<std::uint8_t, std::vector<std::array<Index, 8>>> by_component;
            for (std::size_t e = 0; e < data.hexahedra.size(); ++e)
                by_component[data.hexahedron_component.empty() ? 0 : data.hexahedron_component[e]].push_back(shift(data.hexahedra[e]));
            const Index first_part = static_cast<Index>(mesh.solid_parts.size());
            for (auto& [component, elements] : by_component)
                mesh.addSolidPart(name + "/" + std::to_string(component), it->second, hg, elements, static_cast<Component>(component));
            readIntegrationPoints(t, mesh, first_part, static_cast<Index>(mesh.solid_parts.size()));
        }
        if (!data.beams.empty()) {
            const std::string mat = t.string("beam_material", "");
            auto it = table.beam.find(mat);
            if (it == table.beam.end()) t.fail("beam_material", "\"" + mat + "\"", "names no [[fem.materials]] entry");
            const std::string form = t.string("beam_formulation", "truss", {"truss", "corotational"});
            const bool embed = t.boolean("embed_beams", true);
            std::map<std::pair<double, std::uint8_t>, std::vector<std::array<Index, 2>>> groups;
            for (std::size_t b = 0; b < data.beams.size(); ++b)
                groups[{data.beam_diameter[b], data.beam_component.empty() ? 0 : data.beam_component[b]}].push_back(shift(data.beams[b]));
            for (auto& [key, elements] : groups) {
                fem::BeamOptions options;
                options.component = static_cast<Component>(key.second);
                try {
                    const Index part = fem::addBeamPart(mesh, name + "/rebar/" + formatNumber(key.first), it->second,
                                                        form == "truss" ? BeamFormulation::Truss : BeamFormulation::Corotational,
                                                        elements, key.first, options);
                    if (embed) embedded.push_back(part);
                } catch (const std::invalid_argument& e) {
                    t.fail("file", "\"" + path + "\"", e.what());
                }
            }
        }
        t.finish();
    }
    return embedded;
}

/// Nodes whose reference position lies in the box [min, max] of the table (refused if none).
std::vector<Index> nodesInBox(TableReader& t, const FeMesh& mesh) {
    const Eigen::Vector3d lo = t.vector3("min", Eigen::Vector3d::Zero());
    const Eigen::Vector3d hi = t.vector3("max", Eigen::Vector3d::Zero());
    std::vector<Index> out;
    for (Index n = 0; n < mesh.nodes.size(); ++n) {
        const Vec3& x = mesh.nodes.x0[n];
        if (mesh.nodes.mass[n] == 0.0) continue;  // tied rebar nodes move with their host hexahedra
        if ((x.array() >= lo.array()).all() && (x.array() <= hi.array()).all()) out.push_back(n);
    }
    if (out.empty()) t.fail("min", "", "the box [min, max] holds no free mesh node");
    return out;
}

void readBoundaries(std::vector<TableReader> tables, FeMesh& mesh) {
    for (TableReader& t : tables) {
        const std::vector<Index> nodes = nodesInBox(t, mesh);
        const std::string rotations = t.string("fix_rotation", "");
        std::uint8_t rot_mask = 0;
        for (char c : rotations) {
            if (c < 'x' || c > 'z') t.fail("fix_rotation", "\"" + rotations + "\"", "lists rotation axes among x, y, z");
            rot_mask |= static_cast<std::uint8_t>(1u << (c - 'x'));
        }
        if (rot_mask)
            for (Index n : nodes)
                if (fem::rotationOfNode(mesh.beams, n) != kNoRotation) fem::fixRotation(mesh, n, rot_mask);
        const std::string fix = t.string("fix", "xyz");
        std::uint8_t mask = 0;
        for (char c : fix) {
            if (c < 'x' || c > 'z') t.fail("fix", "\"" + fix + "\"", "lists the fixed components among x, y, z (e.g. \"xz\")");
            mask |= static_cast<std::uint8_t>(1u << (c - 'x'));
        }
        const Eigen::Vector3d velocity = t.vector3("velocity", Eigen::Vector3d::Zero());
        for (Index n : nodes) {
            mesh.nodes.prescribed[n] |= mask;
            for (int i = 0; i < 3; ++i)
                if (mask & (1u << i)) mesh.nodes.bc_velocity[n][i] = velocity[i];
        }
        t.string("name", "");
        t.finish();
    }
}

void readLoads(std::vector<TableReader> tables, FeMesh& mesh) {
    for (TableReader& t : tables) {
        const std::vector<Index> nodes = nodesInBox(t, mesh);
        const Eigen::Vector3d force = t.vector3("force", Eigen::Vector3d::Zero());
        const double ramp = t.number("ramp_time", 0.0, Range::nonNegative());
        for (Index n : nodes) mesh.loads.push_back({n, force / static_cast<double>(nodes.size()), ramp});
        t.string("name", "");
        t.finish();
    }
}

void readInitialVelocities(std::vector<TableReader> tables, FeMesh& mesh) {
    for (TableReader& t : tables) {
        const std::vector<Index> nodes = nodesInBox(t, mesh);
        const Eigen::Vector3d v = t.vector3("velocity", Eigen::Vector3d::Zero());
        for (Index n : nodes) mesh.nodes.v[n] = v;
        t.finish();
    }
}

}  // namespace

void readFem(TableReader t, Scene& scene, const io::MeshData* building, std::vector<io::MeshNodeSet>& node_sets) {
    FeMesh& mesh = scene.mesh;
    FeSettings& s = mesh.settings;
    s.dt_safety = t.number("dt_safety", s.dt_safety, {0.0, 1.0, true, false});
    s.bulk_linear = t.number("bulk_viscosity_linear", s.bulk_linear, Range::closed(0.0, 1.0));
    s.bulk_quadratic = t.number("bulk_viscosity_quadratic", s.bulk_quadratic, Range::closed(0.0, 10.0));
    s.mass_damping = t.number("mass_damping", s.mass_damping, Range::nonNegative());
    s.velocity_ramp_time = t.number("velocity_ramp_time", s.velocity_ramp_time, Range::nonNegative());
    const MaterialTable materials = readMaterials(t.tableArray("materials"));
    readBlocks(t.tableArray("blocks"), materials, mesh);
    std::vector<Index> embedded = readMeshFiles(t.tableArray("meshes"), materials, building, mesh, node_sets);
    const std::vector<Index> lines = readBeamLines(t.tableArray("beam_lines"), materials, mesh);
    embedded.insert(embedded.end(), lines.begin(), lines.end());
    if (mesh.empty()) t.fail("blocks", "", "an [fem] table needs [[fem.blocks]], [[fem.meshes]] or [[fem.beam_lines]]");
    if (!embedded.empty()) {
        std::vector<Index> solids(mesh.solid_parts.size());
        for (Index p = 0; p < solids.size(); ++p) solids[p] = p;
        try {
            fem::tieBeamsInSolids(mesh, embedded, solids);
        } catch (const std::invalid_argument& e) {
            t.fail("beam_lines", "embed = true", e.what());
        }
    }
    readBoundaries(t.tableArray("boundary"), mesh);
    readInitialVelocities(t.tableArray("initial_velocity"), mesh);
    readLoads(t.tableArray("loads"), mesh);
    t.finish();
}

std::vector<NodeMonitor> readMonitors(std::vector<TableReader> tables, const FeMesh& mesh) {
    std::vector<NodeMonitor> out;
    for (std::size_t m = 0; m < tables.size(); ++m) {
        TableReader& t = tables[m];
        NodeMonitor mon;
        mon.name = t.string("name", "monitor" + std::to_string(m));
        const Eigen::Vector3d p = t.vector3("point", Eigen::Vector3d::Zero());
        if (mesh.nodes.size() == 0) t.fail("point", "", "monitors follow mesh nodes; the scene has no [fem] mesh");
        double best = std::numeric_limits<double>::infinity();
        for (Index n = 0; n < mesh.nodes.size(); ++n) {
            const double d = (mesh.nodes.x0[n] - p).squaredNorm();
            if (d < best) {
                best = d;
                mon.node = n;
            }
        }
        for (const auto& other : out)
            if (other.name == mon.name) t.fail("name", "\"" + mon.name + "\"", "another monitor has this name");
        out.push_back(mon);
        t.finish();
    }
    return out;
}

}  // namespace rubble::app
