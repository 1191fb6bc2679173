// Coupling engines: mesh-surface search (refresh when the skin is used up), particle–mesh contacts
// (a template over friction, chosen once at assembly), surface update after erosion; the penalty
// springs' critical step and the refusals of what the penalty cannot hold.
#include "rubble/engine/coupling/coupling_engines.hpp"
#include "rubble/engine/force_recorder.hpp"
#include "rubble/engine/number_text.hpp"

#include "rubble/engine/fem/fe_engines.hpp"
#include "rubble/engine/fem/fe_timestep.hpp"
#include "rubble/engine/simulation.hpp"

#include <algorithm>
#include <limits>
#include <sstream>

namespace rubble::coupling {

namespace {

std::string pieceName(const Scene& scene, PieceId piece) {
    if (isSegment(piece)) return "rebar segment " + std::to_string(segmentBeam(piece));
    const Index e = fem::ExteriorFaces::element(piece);
    return "face " + std::to_string(fem::ExteriorFaces::localFace(piece)) + " of hexahedron " + std::to_string(e) + " (part '" +
           scene.mesh.solid_parts[scene.mesh.hexahedra.part[e]].name + "')";
}

/// Largest normal damping ratio of the particle materials against the mesh.
double meshDamping(const Scene& scene) {
    double eta = 0.0;
    for (std::uint16_t a = 0; a < scene.contact_table.materials(); ++a)
        eta = std::max(eta, scene.contact_table(a, scene.coupling.material).damping_normal);
    return eta;
}

class SurfaceSearchEngine final : public Engine {
public:
    explicit SurfaceSearchEngine(CouplingWorkspace& ws) : ws_(ws) {}
    std::string name() const override {
        std::ostringstream s;
        s << "MeshSurfaceSearch(OpenVDB face grid " << ws_.search->grid().voxelSize() << " m, " << ws_.search->grid().pieces()
          << " exterior faces and exposed bar segments)";
        return s.str();
    }
    Stage stage() const override { return Stage::Search; }
    void step(Scene& scene, StepState&) override {
        ws_.search->maintain(scene, ws_.contacts);
    }

private:
    CouplingWorkspace& ws_;
};

template <bool Friction>
class MeshContactEngine final : public Engine {
public:
    explicit MeshContactEngine(const Scene& scene, CouplingWorkspace& ws)
        : ws_(ws), max_overlap_(scene.settings.max_overlap_ratio) {}
    std::string name() const override {
        return std::string("ParticleMeshContacts(penalty SLSFAC K A^2/V | soft constraint, faces as two triangles, rebar capsules") +
               (Friction ? " + Coulomb history" : "") + ")";
    }
    Stage stage() const override { return Stage::CouplingForces; }
    void step(Scene& scene, StepState& state) override {
        state.coupling = meshContactForces<Friction>(scene, ws_.contacts, ws_.soft_dt, state.measure_energy);
        recorder_.record(state.coupling.force, midStep(scene.dt_previous, scene.dt), scene.step == 0, state.measure_energy);
        EnergySnapshot& run = scene.energy.running;
        run.coupling_dissipated_damping += state.coupling.dissipated.normal + state.coupling.dissipated.tangential;
        run.coupling_dissipated_friction += state.coupling.dissipated.friction;
        if (state.coupling.max_overlap_ratio > max_overlap_)
            state.refuse("particle " + std::to_string(state.coupling.worst_particle) + " overlaps " +
                         pieceName(scene, state.coupling.worst_piece) + " by " + numberText(100.0 * state.coupling.max_overlap_ratio) +
                         " % of its radius beyond the overlap it met it with (limit " + numberText(100.0 * max_overlap_) + " %) at t = " +
                         numberText(scene.time + scene.dt) + " s: penalty too soft for the impact (coupling.slsfac), or time step too large");
    }
    StepLimit stepLimit() const override { return ws_.limit.limit; }
    std::string limitingDetail() const override { return ws_.limit.detail; }
    void bookEnergy(const Scene&, const StepState& state, EnergySnapshot& e) const override {
        e.coupling_elastic += state.coupling.elastic;
    }

private:
    CouplingWorkspace& ws_;
    double max_overlap_;
    ForceRecorder recorder_;
};

class SurfaceUpdateEngine final : public Engine {
public:
    SurfaceUpdateEngine(CouplingWorkspace& ws, const fem::FeWorkspace& fe) : ws_(ws), fe_(fe) {}
    std::string name() const override { return "MeshSurfaceUpdate(eroded faces leave, exposed faces and bars enter the face grid)"; }
    Stage stage() const override { return Stage::Erosion; }
    void step(Scene& scene, StepState& state) override {
        if (state.elements.erosion_flags == 0) return;
        const SurfaceChange change = ws_.search->update(scene, fe_.last_erosion, ws_.contacts);
        scene.energy.running.eroded += change.energy;
        // New pieces can only lower the penalty's step limit (the removed ones keep the old bound).
        const PenaltyLimit fresh = penaltyCriticalStep(scene, change.added, ws_.soft_dt);
        if (fresh.limit.allowed() < ws_.limit.limit.allowed()) ws_.limit = fresh;
    }

private:
    CouplingWorkspace& ws_;
    const fem::FeWorkspace& fe_;
};

}  // namespace

PenaltyLimit penaltyCriticalStep(const Scene& scene, std::span<const PieceId> pieces, double soft_dt) {
    const Particles& p = scene.particles;
    const auto lightest = static_cast<std::size_t>(std::min_element(p.m.begin(), p.m.end()) - p.m.begin());
    const double eta = meshDamping(scene), mp = p.m[lightest];
    const double particle_safety = scene.settings.dt_safety, node_safety = scene.mesh.settings.dt_safety;
    PenaltyLimit best{{std::numeric_limits<double>::infinity(), particle_safety}, "no surface pieces"};
    for (PieceId piece : pieces) {
        const PieceStiffness s = pieceStiffness(scene, piece);
        const double mstar = mp * s.node_mass / (mp + s.node_mass);
        const double k = penaltyStiffness(scene.coupling.penalty, s.element_side, mstar, soft_dt);
        const double particle_side = criticalStepOscillator(mp, k, eta);
        const double we = 2.0 / s.element_step;
        const double node_side = 2.0 / std::sqrt(we * we + k / s.node_mass);
        const bool node = node_safety * node_side < particle_safety * particle_side;
        const StepLimit l{node ? node_side : particle_side, node ? node_safety : particle_safety};
        if (!(l.allowed() < best.limit.allowed())) continue;
        best.limit = l;
        best.detail = std::string(node ? "penalty spring on the lightest node of " : "penalty spring of ") + pieceName(scene, piece) +
                      (node ? " with its element" : " against the lightest particle (radius " + numberText(p.r[lightest]) + " m)");
    }
    return best;
}

void addCouplingEngines(Scene& scene, Pipeline& pipeline) {
    const PenaltyParameters& pen = scene.coupling.penalty;
    if (!(pen.sofscl > 0.0 && pen.sofscl <= 1.0))
        throw SceneRefused("coupling.sofscl", "coupling.sofscl = " + numberText(pen.sofscl) + ": must be in (0, 1] (LS-DYNA's range)");
    if (!(pen.slsfac > 0.0) || !std::isfinite(pen.slsfac))
        throw SceneRefused("coupling.slsfac", "coupling.slsfac = " + numberText(pen.slsfac) + ": must be positive and finite");
    pipeline.coupling = std::make_unique<CouplingWorkspace>();
    CouplingWorkspace& ws = *pipeline.coupling;
    ws.search = std::make_unique<MeshSurfaceSearch>(scene);
    ws.soft_dt = scene.mesh.settings.dt_safety * fem::feCriticalStep(scene.mesh).dt;
    const std::vector<PieceId> pieces = ws.search->pieces();
    ws.limit = penaltyCriticalStep(scene, pieces, ws.soft_dt);

    // An impact the penalty cannot stop: the fastest particle against the softest piece, undamped
    // (delta = v / w), with the particle that has the most mass per radius squared.
    const Particles& p = scene.particles;
    double vmax = 0.0;
    for (const Vec3& v : p.v) vmax = std::max(vmax, v.norm());
    for (const Vec3& v : scene.mesh.nodes.v) vmax = std::max(vmax, v.norm());
    std::size_t heavy = 0;
    for (std::size_t i = 1; i < p.size(); ++i)
        if (p.m[i] / (p.r[i] * p.r[i]) > p.m[heavy] / (p.r[heavy] * p.r[heavy])) heavy = i;
    double worst = 0.0;
    PieceId worst_piece = 0;
    for (PieceId piece : pieces) {
        const PieceStiffness s = pieceStiffness(scene, piece);
        const double mstar = p.m[heavy] * s.node_mass / (p.m[heavy] + s.node_mass);
        const double k = penaltyStiffness(scene.coupling.penalty, s.element_side, mstar, ws.soft_dt);
        const double ratio = vmax * std::sqrt(mstar / k) / p.r[heavy];
        if (ratio > worst) {
            worst = ratio;
            worst_piece = piece;
        }
    }
    if (worst > scene.settings.max_overlap_ratio)
        throw SceneRefused("coupling.slsfac", "coupling.slsfac = " + numberText(scene.coupling.penalty.slsfac) +
                                                  ": the fastest particle (" + numberText(vmax) + " m/s) would overlap " +
                                                  pieceName(scene, worst_piece) + " by about " + numberText(100.0 * worst) +
                                                  " % of its radius (limit simulation.max_overlap_ratio = " +
                                                  numberText(100.0 * scene.settings.max_overlap_ratio) +
                                                  " %): the penalty cannot stop it; raise coupling.slsfac or lower the speed");

    pipeline.add(std::make_unique<SurfaceSearchEngine>(ws));
    scene.particles.enableExternalForces();
    scene.mesh.nodes.f_external.assign(scene.mesh.nodes.size(), Vec3::Zero());
    ws.search->refresh(scene, ws.contacts);
    if (scene.particles.rotating()) pipeline.add(std::make_unique<MeshContactEngine<true>>(scene, ws));
    else pipeline.add(std::make_unique<MeshContactEngine<false>>(scene, ws));
    if (pipeline.fe && fem::meshCanErode(scene.mesh)) pipeline.add(std::make_unique<SurfaceUpdateEngine>(ws, *pipeline.fe));
}

}  // namespace rubble::coupling
