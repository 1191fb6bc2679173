// FE engines: element forces per solid part (std::visit picks the material's template once, at
// pipeline assembly; each part states the critical step its pass measured), the node update
// (which books the FE terms of the energy ledger) and erosion.
#include "rubble/engine/fem/fe_engines.hpp"

#include "rubble/engine/fem/beam_engine.hpp"
#include "rubble/engine/fem/fe_timestep.hpp"
#include "rubble/engine/fem/thickness_axes.hpp"
#include "rubble/engine/number_text.hpp"

#include <algorithm>
#include <sstream>

namespace rubble::fem {

namespace {

std::string hourglassName(const HourglassControl& h) {
    std::ostringstream s;
    s << (h.form == HourglassForm::Viscous ? "FB viscous" : h.form == HourglassForm::Stiffness ? "FB stiffness" : "physical stiffness")
      << " hourglass " << h.coefficient;
    return s.str();
}

template <class Material>
constexpr const char* materialName() {
    if constexpr (std::is_same_v<Material, materials::ElasticIsotropic>) return "elastic";
    else if constexpr (std::is_same_v<Material, materials::PlasticKinematicSolid>) return "plastic-kinematic (J2)";
    else if constexpr (std::is_same_v<Material, materials::CscmConcrete>) return "CSCM concrete";
    else return "material";
}

template <class Material>
class HexahedronPartEngine final : public Engine {
public:
    HexahedronPartEngine(const FeMesh& mesh, Index part, FeWorkspace& ws) : mesh_(mesh), part_(part), ws_(ws) {
        const SolidPart& p = mesh.solid_parts[part];
        std::ostringstream s;
        const std::size_t thin =
            p.thickness_points == 2
                ? static_cast<std::size_t>(std::count_if(mesh.hexahedra.thickness_axis.begin() + p.begin, mesh.hexahedra.thickness_axis.begin() + p.end,
                                                         [](std::uint8_t a) { return a != kNoThicknessAxis; }))
                : 0;
        s << "Hexahedra(part '" << p.name << "', " << (p.end - p.begin) << " ELFORM 1";
        if (thin > 0) s << " (" << thin << " with two points through the thickness)";
        if (p.full_integration_damage <= 1.0) s << " (eight points once damaged to " << p.full_integration_damage << ")";
        s << ", " << materialName<Material>() << ", " << hourglassName(p.hourglass) << ")";
        name_ = s.str();
        const FeCriticalStep c = solidPartCriticalStep(mesh, p);
        limit_ = {c.dt, mesh.settings.dt_safety};
        initial_detail_ = c.limiting;
    }
    std::string name() const override { return name_; }
    Stage stage() const override { return Stage::ElementForces; }
    void step(Scene& scene, StepState& state) override {
        const SolidPart& part = scene.mesh.solid_parts[part_];
        const ElementPassResult r =
            hexahedronForces(scene.mesh, part, std::get<Material>(part.material), scene.dt_previous, ws_.slot_force);
        state.elements.join(r);
        limit_ = {r.critical_dt, scene.mesh.settings.dt_safety};
        critical_element_ = r.critical_element;
        stepped_ = true;
        if (r.inverted)
            state.refuse("hexahedron " + std::to_string(r.inverted_element) + " turned inside out (non-positive volume) at t = " +
                         numberText(scene.time + scene.dt) +
                         " s: the time step is too large or the element is overloaded (erosion off?)");
    }
    StepLimit stepLimit() const override { return limit_; }
    std::string limitingDetail() const override {
        if (!stepped_ || !(limit_.critical < std::numeric_limits<double>::infinity())) return initial_detail_;
        return hexahedronLimit(mesh_, mesh_.solid_parts[part_], critical_element_);
    }

private:
    const FeMesh& mesh_;
    Index part_;
    FeWorkspace& ws_;
    std::string name_, initial_detail_;
    StepLimit limit_;
    Index critical_element_ = 0;
    bool stepped_ = false;
};

class NodeEngine final : public Engine {
public:
    explicit NodeEngine(FeWorkspace& ws) : ws_(ws) {}
    std::string name() const override { return "FeNodes(CSR gather + loads + central difference)"; }
    Stage stage() const override { return Stage::Integration; }
    void step(Scene& scene, StepState& state) override {
        if (loadsChanged(scene.mesh)) {  // loads edited between runs: the CSR follows them
            ws_.slots = buildNodeSlots(scene.mesh);
            ws_.slot_force.resize(ws_.slots.slots, Vec3::Zero());
        }
        state.nodes = nodeUpdate(scene.mesh, ws_.slots, ws_.slot_force, scene.settings.gravity, scene.time,
                                 scene.dt_previous, scene.dt, state.measure_energy);
        scene.energy.running.external_work += state.nodes.external_power_dt + state.nodes.boundary_power_dt;
        scene.energy.running.dissipated_damping += state.nodes.damping_power_dt;
        scene.energy.running.coupling_work_on_mesh += state.nodes.input_power_dt;
        if (!state.nodes.finite)
            state.refuse("node " + std::to_string(state.nodes.nonfinite_node) +
                         " reached a non-finite position or velocity at t = " + numberText(scene.time + scene.dt) + " s");
    }
    void bookEnergy(const Scene& scene, const StepState& state, EnergySnapshot& e) const override {
        e.kinetic_translation += state.nodes.kinetic;
        e.kinetic_rotation += state.nodes.kinetic_rotation;
        e.potential_gravity += state.nodes.potential;
        const ElementEnergies fe = elementEnergies(scene.mesh);
        e.internal = fe.internal;
        e.hourglass = fe.hourglass;
        // The trapezoid rule, as for the wall work: this step's terms belong to the interval after t_n.
        e.external_work -= 0.5 * (state.nodes.external_power_dt + state.nodes.boundary_power_dt);
        e.dissipated_damping -= 0.5 * state.nodes.damping_power_dt;
        e.coupling_work_on_mesh -= 0.5 * state.nodes.input_power_dt;
    }

private:
    bool loadsChanged(const FeMesh& mesh) const {
        const auto& nodes = ws_.slots.load_node;
        if (nodes.size() != mesh.loads.size()) return true;
        for (std::size_t l = 0; l < nodes.size(); ++l)
            if (nodes[l] != mesh.loads[l].node) return true;
        return false;
    }
    FeWorkspace& ws_;
};

class ErosionEngine final : public Engine {
public:
    explicit ErosionEngine(FeWorkspace& ws) : ws_(ws) {}
    std::string name() const override { return "Erosion(flagged hexahedra and beams, incremental exterior faces)"; }
    Stage stage() const override { return Stage::Erosion; }
    void step(Scene& scene, StepState& state) override {
        ws_.last_erosion.clear();
        if (state.elements.erosion_flags == 0) return;
        ws_.last_erosion = erodeFlagged(scene.mesh, ws_.use_count, scene.energy, ws_.slot_force, scene.dt, scene.settings.gravity);
        orphanNodesOfDeadBeams(scene.mesh, ws_.beam_counted, ws_.use_count, scene.energy, ws_.last_erosion, scene.settings.gravity);
    }

private:
    FeWorkspace& ws_;
};

}  // namespace

bool meshCanErode(const FeMesh& mesh) {
    bool erodes = false;
    for (const SolidPart& part : mesh.solid_parts)
        erodes = erodes || std::visit([](const auto& m) { return m.canErode(); }, part.material);
    for (const BeamPart& part : mesh.beams.parts)
        erodes = erodes || std::visit([](const auto& m) { return m.canErode(); }, part.material);
    return erodes;
}

void addFeEngines(Scene& scene, Pipeline& pipeline) {
    FeMesh& mesh = scene.mesh;
    pipeline.fe = std::make_unique<FeWorkspace>();
    FeWorkspace& ws = *pipeline.fe;
    ws.slots = buildNodeSlots(mesh);
    ws.slot_force.assign(ws.slots.slots, Vec3::Zero());
    for (Index p = 0; p < mesh.solid_parts.size(); ++p)
        std::visit(
            [&](const auto& m) {
                using M = std::decay_t<decltype(m)>;
                pipeline.add(std::make_unique<HexahedronPartEngine<M>>(mesh, p, ws));
            },
            mesh.solid_parts[p].material);
    addBeamEngines(scene, ws, pipeline);  // beam forces and the tied-force transfer
    pipeline.add(std::make_unique<NodeEngine>(ws));
    addBeamNodeEngines(scene, ws, pipeline);  // tied nodes follow hosts; beam rotation DOFs
    if (meshCanErode(mesh)) {
        ws.use_count = nodeUseCounts(mesh);
        ws.beam_counted.assign(mesh.beams.size(), 0);
        for (std::size_t b = 0; b < mesh.beams.size(); ++b) ws.beam_counted[b] = !mesh.beams.alive[b];
        pipeline.add(std::make_unique<ErosionEngine>(ws));
    }
}

}  // namespace rubble::fem
