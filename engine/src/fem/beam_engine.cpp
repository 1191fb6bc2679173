// Beam engines: element forces per beam part (std::visit picks the material's template once, at
// pipeline assembly), the tied-force transfer of *CONSTRAINED_BEAM_IN_SOLID before the node pass,
// and after it the tie follow-up and the rotation DOF update of co-rotational beams.
#include "rubble/engine/fem/beam_engine.hpp"
#include "rubble/engine/number_text.hpp"

#include "rubble/engine/fem/beam_in_solid.hpp"
#include "rubble/engine/fem/beam_passes.hpp"
#include "rubble/engine/simulation.hpp"

#include <sstream>

namespace rubble::fem {

namespace {

template <class Material>
constexpr const char* uniaxialName() {
    if constexpr (std::is_same_v<Material, materials::UniaxialElastic>) return "elastic";
    else if constexpr (std::is_same_v<Material, materials::PlasticKinematic>) return "plastic-kinematic";
    else return "material";
}

template <class Material>
class BeamPartEngine final : public Engine {
public:
    BeamPartEngine(Index part, const FeMesh& mesh, FeWorkspace& ws) : part_(part), ws_(ws), mesh_(mesh) {
        const BeamPart& p = mesh.beams.parts[part];
        slot_offset_ = 8 * mesh.hexahedra.size();
        std::ostringstream s;
        s << "Beams(part '" << p.name << "', " << (p.end - p.begin) << " "
          << (p.formulation == BeamFormulation::Truss ? "truss" : "co-rotational") << ", " << uniaxialName<Material>()
          << ")";
        name_ = s.str();
        const BeamCriticalStep c = beamPartCriticalStep(mesh, p);
        limit_ = {c.dt, mesh.settings.dt_safety};
        detail_ = c.limiting;
    }
    std::string name() const override { return name_; }
    Stage stage() const override { return Stage::ElementForces; }
    StepLimit stepLimit() const override { return limit_; }
    std::string limitingDetail() const override {
        if (critical_beam_ == kNoBeam) return detail_;
        return "beam " + std::to_string(critical_beam_) + " of part '" + mesh_.beams.parts[part_].name + "'";
    }
    void step(Scene& scene, StepState& state) override {
        FeMesh& mesh = scene.mesh;
        const BeamPart& part = mesh.beams.parts[part_];
        const BeamPassResult r = beamForces(mesh, part, std::get<Material>(part.material), scene.dt_previous,
                                            slot_offset_, ws_.slot_force);
        limit_ = {r.critical_dt, mesh.settings.dt_safety};
        critical_beam_ = r.critical_dt < std::numeric_limits<double>::infinity() ? r.critical_beam : kNoBeam;
        ElementPassResult seen;
        seen.critical_dt = r.critical_dt;
        seen.critical_element = r.critical_beam;
        seen.critical_is_beam = true;
        seen.erosion_flags = r.eroded;
        state.elements.join(seen);
        if (r.eroded > 0) {
            // The beams this pass killed take their internal energy out of the ledger's internal term.
            Beams& b = mesh.beams;
            for (Index k = part.begin; k < part.end; ++k)
                if (!b.alive[k] && b.internal_energy[k] != 0.0) {
                    scene.energy.running.eroded += b.internal_energy[k];
                    b.internal_energy[k] = 0.0;
                }
        }
    }

private:
    Index part_;
    FeWorkspace& ws_;
    std::size_t slot_offset_ = 0;
    static constexpr Index kNoBeam = std::numeric_limits<Index>::max();
    const FeMesh& mesh_;
    std::string name_, detail_;  ///< detail_: the limit at assembly, before any pass
    StepLimit limit_;
    Index critical_beam_ = kNoBeam;
};

class TieTransferEngine final : public Engine {
public:
    explicit TieTransferEngine(FeWorkspace& ws) : ws_(ws) {}
    std::string name() const override {
        return "BeamInSolid(" + std::to_string(ws_.tie_plan.tie.size()) + " tied nodes in " + std::to_string(ws_.tie_plan.groups()) +
               " hosts: force transfer N_I f)";
    }
    Stage stage() const override { return Stage::Constraints; }
    void step(Scene& scene, StepState&) override {
        scene.energy.running.eroded += releaseTiesOfErodedHosts(scene.mesh);
        transferTiedForces(scene.mesh, ws_.tie_plan, ws_.slot_force);
    }

private:
    FeWorkspace& ws_;
};

class TieFollowEngine final : public Engine {
public:
    explicit TieFollowEngine(const FeWorkspace& ws) : ws_(ws) {}
    std::string name() const override { return "BeamInSolid(tied nodes follow hosts: x, v = sum N_I x_I, v_I)"; }
    Stage stage() const override { return Stage::Integration; }
    void step(Scene& scene, StepState&) override { followHosts(scene.mesh, ws_.tie_plan); }

private:
    const FeWorkspace& ws_;
};

class BeamRotationEngine final : public Engine {
public:
    explicit BeamRotationEngine(const FeMesh& mesh) : slots_(buildRotationSlots(mesh.beams)) {}
    std::string name() const override { return "BeamRotations(CSR moment gather + central difference + exp map)"; }
    Stage stage() const override { return Stage::Integration; }
    void step(Scene& scene, StepState& state) override {
        const RotationPassResult r =
            rotationUpdate(scene.mesh, slots_, scene.dt_previous, scene.dt, state.measure_energy);
        // The ledger's FE kinetic and damping terms come from the node pass result: the rotations
        // join them there (the run loop reads state.nodes after the whole pipeline).
        state.nodes.kinetic_rotation += r.kinetic;
        state.nodes.damping_power_dt += r.damping_power_dt;
        scene.energy.running.dissipated_damping += r.damping_power_dt;
        if (state.nodes.finite && !r.finite) {
            state.nodes.finite = false;
            state.nodes.nonfinite_node = r.nonfinite_node;
            state.refuse("node " + std::to_string(r.nonfinite_node) + " reached a non-finite rotation at t = " +
                         numberText(scene.time + scene.dt) + " s");
        }
    }

private:
    RotationSlots slots_;
};

}  // namespace

void addBeamEngines(Scene& scene, FeWorkspace& ws, Pipeline& pipeline) {
    FeMesh& mesh = scene.mesh;
    for (Index p = 0; p < mesh.beams.parts.size(); ++p)
        std::visit(
            [&](const auto& m) {
                using M = std::decay_t<decltype(m)>;
                pipeline.add(std::make_unique<BeamPartEngine<M>>(p, mesh, ws));
            },
            mesh.beams.parts[p].material);
    const BeamInSolidTies& ties = mesh.beams.ties;
    if (ties.size() == 0) return;
    std::vector<std::uint8_t> tied(mesh.nodes.size(), 0);
    for (Index t = 0; t < ties.size(); ++t) tied[ties.node[t]] = ties.active[t];
    for (const NodalLoad& load : mesh.loads)
        if (load.node < tied.size() && tied[load.node])
            throw SceneRefused("fem.loads", "fem.loads: node " + std::to_string(load.node) +
                                                " is a beam node tied into a solid (it follows its host hexahedron); "
                                                "load the host's nodes instead");
    ws.tie_plan = buildTieTransferPlan(mesh);
    pipeline.add(std::make_unique<TieTransferEngine>(ws));
}

void addBeamNodeEngines(Scene& scene, FeWorkspace& ws, Pipeline& pipeline) {
    const FeMesh& mesh = scene.mesh;
    if (mesh.beams.ties.size() > 0) pipeline.add(std::make_unique<TieFollowEngine>(ws));
    if (mesh.beams.rotations.size() > 0) pipeline.add(std::make_unique<BeamRotationEngine>(mesh));
}

}  // namespace rubble::fem
