// `rubble run`: output sink (timeseries, fields, progress bar), summary.json, final CSV.
#include "rubble/app/run_command.hpp"

#include "rubble/app/explain.hpp"
#include "rubble/app/json_identity.hpp"
#include "rubble/app/progress_bar.hpp"
#include "rubble/engine/coupling/coupling_engines.hpp"
#include "rubble/engine/dem/contact_network.hpp"
#include "rubble/engine/io/atomic_file.hpp"
#include "rubble/engine/io/fields_writer.hpp"
#include "rubble/engine/io/file_format.hpp"
#include "rubble/engine/io/timeseries_writer.hpp"
#include "rubble/engine/simulation.hpp"

#include <Eigen/Geometry>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <limits>
#include <optional>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <numeric>
#include <sstream>

namespace rubble::app {

namespace {

bool coupled(const Scene& scene) { return scene.coupling.enabled && scene.particles.size() > 0 && !scene.mesh.empty(); }

/// The ledger terms a scene writes to timeseries.h5 (kEnergyTerms' scopes).
bool writesTerm(const Scene& scene, const EnergyTerm& t) {
    switch (t.scope) {
    case EnergyScope::Always: return true;
    case EnergyScope::Mesh: return !scene.mesh.empty();
    case EnergyScope::Coupling: return coupled(scene);
    }
    return false;
}

/// The force groups (coupling::forceGroupName) a coupled scene records: the components its
/// hexahedra belong to, and the rebar when it has beams.
std::vector<std::size_t> forceGroups(const Scene& scene) {
    std::vector<std::size_t> out;
    if (!coupled(scene)) return out;
    std::vector<bool> present(coupling::kForceGroups, false);
    for (std::uint8_t c : scene.mesh.hexahedra.component) present[c] = true;
    present[coupling::kRebarGroup] = scene.mesh.beams.size() > 0 && scene.coupling.rebar;
    for (std::size_t g = 0; g < present.size(); ++g)
        if (present[g]) out.push_back(g);
    return out;
}

constexpr const char* kForceSeries[] = {"force_x", "force_y", "force_z", "force_normal", "force_tangential"};

std::vector<std::string> seriesNames(const Scene& scene, const std::vector<NodeMonitor>& monitors) {
    std::vector<std::string> names = {"time", "step"};
    for (const EnergyTerm& t : kEnergyTerms)
        if (writesTerm(scene, t)) names.push_back("energy/" + std::string(t.name));
    names.push_back("energy/balance_error");
    for (const Wall& w : scene.walls.walls)
        for (const char* c : kForceSeries) names.push_back("walls/" + w.name + "/" + c);
    for (std::size_t g : forceGroups(scene))
        for (const char* c : kForceSeries) names.push_back(std::string("coupling/") + coupling::forceGroupName(g) + "/" + c);
    if (!scene.mesh.empty()) {
        names.push_back("dt");
        for (const NodeMonitor& m : monitors)
            for (const char* c : {"displacement_x", "displacement_y", "displacement_z", "velocity_x", "velocity_y", "velocity_z"})
                names.push_back("monitors/" + m.name + "/" + c);
    }
    return names;
}

std::vector<std::string> withRecorder(std::vector<std::string> names, const SceneRecorder* recorder) {
    if (recorder) {
        const auto more = recorder->seriesNames();
        names.insert(names.end(), more.begin(), more.end());
    }
    return names;
}

class RunOutput final : public OutputSink {
public:
    RunOutput(const Scene& scene, const std::filesystem::path& dir, const OutputSettings& settings,
              const std::vector<NodeMonitor>& monitors, bool progress, SceneRecorder* recorder)
        : timeseries_(dir / "timeseries.h5", withRecorder(seriesNames(scene, monitors), recorder)), monitors_(monitors),
          progress_(progress ? std::make_unique<ProgressBar>() : nullptr), groups_(forceGroups(scene)), recorder_(recorder),
          settings_(settings) {
        for (const EnergyTerm& t : kEnergyTerms)
            if (writesTerm(scene, t)) {
                const std::string series = "energy/" + std::string(t.name);
                timeseries_.describe(series, "meaning", std::string(t.meaning));
                timeseries_.describe(series, "role", std::string(roleName(t.role)));
            }
        timeseries_.describe("energy/balance_error", "meaning", "|E(t) - E(0)| / energy in play");
        if (recorder_) recorder_->describe(timeseries_);
        if (settings.fields) fields_ = std::make_unique<io::FieldsWriter>(dir / "fields.h5", dir / "fields.xdmf");
        fields_interval_ = settings.fields_interval > 0.0 ? settings.fields_interval : 10.0 * scene.settings.output_interval;
    }

    void frame(const Scene& scene, const OutputFrame& f) override {
        const EnergySnapshot& e = f.energy;
        std::vector<double> row = {f.time, static_cast<double>(f.step)};
        for (const EnergyTerm& t : kEnergyTerms)
            if (writesTerm(scene, t)) row.push_back(e.*t.value);
        row.push_back(f.balance_error);
        for (const WallForce& w : f.walls) row.insert(row.end(), {w.resultant.x(), w.resultant.y(), w.resultant.z(), w.normal, w.tangential});
        for (std::size_t g : groups_) {
            const WallForce& w = f.mesh_contact[g];
            row.insert(row.end(), {w.resultant.x(), w.resultant.y(), w.resultant.z(), w.normal, w.tangential});
        }
        if (!f.mesh_contact.empty()) {
            last_mesh_ = f.mesh_contact;
            if (peak_mesh_.empty()) peak_mesh_.assign(f.mesh_contact.size(), 0.0);
            for (std::size_t g = 0; g < f.mesh_contact.size(); ++g)
                peak_mesh_[g] = std::max(peak_mesh_[g], f.mesh_contact[g].resultant.norm());
        }
        if (!scene.mesh.empty()) {
            row.push_back(scene.dt);
            const FeNodes& nodes = scene.mesh.nodes;
            for (const NodeMonitor& m : monitors_) {
                const Vec3 u = nodes.x[m.node] - nodes.x0[m.node];
                const Vec3& v = nodes.v[m.node];
                row.insert(row.end(), {u.x(), u.y(), u.z(), v.x(), v.y(), v.z()});
            }
        }
        if (recorder_) recorder_->appendRow(scene, f, row);
        timeseries_.append(row);
        last_walls_ = f.walls;
        if (fields_ && (f.time >= next_fields_ - 1e-12 || f.final)) {
            writeSnapshot(scene);
            next_fields_ += fields_interval_ * std::max(1.0, std::floor((f.time - next_fields_) / fields_interval_) + 1.0);
        }
    }

    void progress(const Scene& scene, double fraction, double rate) override {
        if (progress_) progress_->update(fraction, scene.time, scene.settings.end_time, rate);
    }

    void finish(const Scene& scene) {
        if (progress_) progress_->finish();
        if (fields_) {
            if (last_snapshot_step_ != scene.step) writeSnapshot(scene);
            fields_->close();
        }
        timeseries_.close();
    }

    const std::vector<WallForce>& lastWalls() const { return last_walls_; }
    const std::vector<WallForce>& lastMeshContact() const { return last_mesh_; }
    /// Largest |resultant| of the particles' force on each group of the mesh over the frames.
    const std::vector<double>& peakMeshContact() const { return peak_mesh_; }

private:
    void writeSnapshot(const Scene& scene) {
        const Particles& p = scene.particles;
        if (p.size() > 0) {
            fields_->writeParticles(scene.time, p.x, p.v, p.w, p.r, p.id);
            if (settings_.particle_forces) fields_->writeParticleForces(scene.time, p.f_record, p.t_record);
            if (settings_.contact_network) {
                const dem::ContactNetwork network = dem::contactNetwork(scene);
                fields_->writeContacts(scene.time, network.pairs, network.normal_force);
            }
        }
        if (settings_.wall_meshes) writeWalls(scene);
        if (!scene.mesh.empty()) writeMesh(scene);
        last_snapshot_step_ = scene.step;
    }

    /// The walls as surfaces; infinite planes cover what the run has reached so far (particles,
    /// mesh, finite walls), a tenth of its diagonal beyond.
    void writeWalls(const Scene& scene) {
        const Particles& p = scene.particles;
        for (std::size_t i = 0; i < p.size(); ++i) {
            reach_.extend(p.x[i] - Vec3::Constant(p.r[i]));
            reach_.extend(p.x[i] + Vec3::Constant(p.r[i]));
        }
        for (const Vec3& x : scene.mesh.nodes.x) reach_.extend(x);
        for (const WallPrimitive& prim : scene.walls.primitives) {
            if (prim.kind == WallPrimitive::Kind::Plane) continue;
            reach_.extend(prim.a);
            reach_.extend(prim.b);
            if (prim.kind == WallPrimitive::Kind::Triangle) reach_.extend(prim.c);
        }
        for (const Wall& w : scene.walls.walls)
            if (w.is_box) reach_.extend(w.box_min).extend(w.box_max);
        Eigen::AlignedBox3d cover = reach_;
        if (cover.isEmpty())
            for (const WallPrimitive& prim : scene.walls.primitives) cover.extend(prim.a);
        const double pad = cover.diagonal().norm() > 0.0 ? 0.1 * cover.diagonal().norm() : 1.0;
        const std::vector<WallSurfaceMesh> meshes =
                wallSurfaceMeshes(scene.walls, cover.min() - Vec3::Constant(pad), cover.max() + Vec3::Constant(pad));
        std::vector<io::WallSurface> surfaces;
        for (std::size_t w = 0; w < meshes.size(); ++w)
            surfaces.push_back({scene.walls.walls[w].name, meshes[w].vertices, meshes[w].triangles});
        fields_->writeWalls(scene.time, surfaces);
    }

    void writeMesh(const Scene& scene) {
        const FeMesh& mesh = scene.mesh;
        displacement_.resize(mesh.nodes.size());
        for (std::size_t n = 0; n < mesh.nodes.size(); ++n) displacement_[n] = mesh.nodes.x[n] - mesh.nodes.x0[n];
        io::MeshFields m;
        m.position = mesh.nodes.x;
        m.displacement = displacement_;
        m.velocity = mesh.nodes.v;
        m.hexahedra = mesh.hexahedra.nodes;
        m.alive = mesh.hexahedra.alive;
        m.stress = mesh.hexahedra.stress;
        m.plastic_strain = mesh.hexahedra.plastic_strain;
        m.damage = mesh.hexahedra.damage;
        const Hexahedra& h = mesh.hexahedra;
        internal_density_.resize(h.size());
        hourglass_density_.resize(h.size());
        for (std::size_t e = 0; e < h.size(); ++e) {
            internal_density_[e] = h.internal_energy[e] / h.volume0[e];
            hourglass_density_[e] = h.hourglass_energy[e] / h.volume0[e];
        }
        m.internal_density = internal_density_;
        m.hourglass_density = hourglass_density_;
        m.beams = mesh.beams.nodes;
        m.beam_alive = mesh.beams.alive;
        m.beam_axial_force = mesh.beams.axial_force;
        m.eroded = settings_.eroded_elements;
        fields_->writeMesh(scene.time, m);
    }

    io::TimeseriesWriter timeseries_;
    std::vector<NodeMonitor> monitors_;
    std::unique_ptr<io::FieldsWriter> fields_;
    std::unique_ptr<ProgressBar> progress_;
    double fields_interval_ = 0.0, next_fields_ = 0.0;
    std::uint64_t last_snapshot_step_ = ~0ull;
    std::vector<Vec3> displacement_;
    std::vector<double> internal_density_, hourglass_density_;
    std::vector<WallForce> last_walls_;
    std::vector<std::size_t> groups_;
    SceneRecorder* recorder_;
    std::vector<WallForce> last_mesh_;
    std::vector<double> peak_mesh_;
    OutputSettings settings_;
    Eigen::AlignedBox3d reach_;  ///< what the run has reached, for the planes' display extent
};

/// Internal and hourglass work held by the alive elements of each building component (the hexahedra
/// by their component, the beams together as "rebar"): where the ledger's FE energy sits.
nlohmann::json energyByComponent(const FeMesh& mesh) {
    std::array<double, kComponentNames.size()> internal{}, hourglass{};
    std::array<bool, kComponentNames.size()> present{};
    const Hexahedra& h = mesh.hexahedra;
    for (std::size_t e = 0; e < h.size(); ++e) {
        if (!h.alive[e]) continue;
        present[h.component[e]] = true;
        internal[h.component[e]] += h.internal_energy[e];
        hourglass[h.component[e]] += h.hourglass_energy[e];
    }
    nlohmann::json out = nlohmann::json::object();
    for (std::size_t c = 0; c < kComponentNames.size(); ++c)
        if (present[c]) out[kComponentNames[c]] = {{"internal", internal[c]}, {"hourglass", hourglass[c]}};
    double beams = 0.0;
    for (std::size_t b = 0; b < mesh.beams.size(); ++b)
        if (mesh.beams.alive[b]) beams += mesh.beams.internal_energy[b];
    if (mesh.beams.size() > 0) out["rebar"] = {{"internal", beams}, {"hourglass", 0.0}};
    return out;
}

/// The alive hexahedra's work by their damage at the end: intact (d < 0.1), damaged (0.1 <= d < 0.9)
/// and cracked (d >= 0.9), each with its element count.
nlohmann::json energyByDamage(const FeMesh& mesh) {
    constexpr std::array<const char*, 3> kBins{"intact", "damaged", "cracked"};
    std::array<double, 3> internal{}, hourglass{};
    std::array<std::size_t, 3> elements{};
    const Hexahedra& h = mesh.hexahedra;
    for (std::size_t e = 0; e < h.size(); ++e) {
        if (!h.alive[e]) continue;
        const std::size_t bin = h.damage[e] < 0.1 ? 0 : h.damage[e] < 0.9 ? 1 : 2;
        ++elements[bin];
        internal[bin] += h.internal_energy[e];
        hourglass[bin] += h.hourglass_energy[e];
    }
    nlohmann::json out = nlohmann::json::object();
    for (std::size_t b = 0; b < kBins.size(); ++b)
        out[kBins[b]] = {{"elements", elements[b]}, {"internal", internal[b]}, {"hourglass", hourglass[b]}};
    return out;
}

std::string finalParticlesCsv(const Particles& p) {
    std::vector<Index> by_id(p.size());
    for (std::size_t s = 0; s < p.size(); ++s) by_id[p.id[s]] = static_cast<Index>(s);
    std::ostringstream out;
    out << std::setprecision(17) << "id,x,y,z,r,vx,vy,vz,wx,wy,wz\n";
    for (Index s : by_id) {
        const Vec3 w = p.rotating() ? p.w[s] : Vec3::Zero();
        out << p.id[s] << ',' << p.x[s].x() << ',' << p.x[s].y() << ',' << p.x[s].z() << ',' << p.r[s] << ',' << p.v[s].x()
            << ',' << p.v[s].y() << ',' << p.v[s].z() << ',' << w.x() << ',' << w.y() << ',' << w.z() << '\n';
    }
    return out.str();
}

std::size_t contactsInTouch(const Scene& scene) {
    const Particles& p = scene.particles;
    const PairContacts& pc = scene.pairs;
    std::size_t touching = 0;
    for (std::size_t k = 0; k < pc.size(); ++k) {
        const Index i = pc.owner[k], j = pc.other[k];
        const double reach = p.r[i] + p.r[j];
        touching += (p.x[i] - p.x[j]).squaredNorm() < reach * reach;
    }
    return touching;
}

std::string hex(std::uint64_t v) {
    std::ostringstream s;
    s << std::hex << std::setw(16) << std::setfill('0') << v;
    return s.str();
}

nlohmann::json vec(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

std::uint64_t stateDigest(const Scene& scene) {
    const Particles& p = scene.particles;
    std::uint64_t h = 1469598103934665603ull;
    const auto mix = [&](const void* data, std::size_t bytes) {
        const auto* b = static_cast<const unsigned char*>(data);
        for (std::size_t k = 0; k < bytes; ++k) {
            h ^= b[k];
            h *= 1099511628211ull;
        }
    };
    std::vector<Index> by_id(p.size());
    for (std::size_t s = 0; s < p.size(); ++s) by_id[p.id[s]] = static_cast<Index>(s);
    for (Index s : by_id) {
        mix(p.x[s].data(), 3 * sizeof(double));
        mix(p.v[s].data(), 3 * sizeof(double));
        if (p.rotating()) mix(p.w[s].data(), 3 * sizeof(double));
    }
    const FeNodes& nodes = scene.mesh.nodes;
    for (std::size_t n = 0; n < nodes.size(); ++n) {
        mix(nodes.x[n].data(), 3 * sizeof(double));
        mix(nodes.v[n].data(), 3 * sizeof(double));
    }
    return h;
}

nlohmann::json runScene(LoadedScene& loaded, const RunOptions& options) {
    // threads = 0: the threads of the arena this runs in (all cores, or a campaign job's share).
    const int threads = options.threads > 0 ? options.threads : tbb::this_task_arena::max_concurrency();
    std::optional<tbb::global_control> limit;
    if (options.threads > 0) limit.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
    Scene& scene = loaded.scene;
    if (options.explain) {
        explainScene(loaded, options.explain_steps, options.out_dir, std::cout);
        return {};
    }
    std::filesystem::create_directories(options.out_dir);
    io::writeFileAtomically(options.out_dir / "scene.toml", [&] {
        std::ostringstream s;
        s << loaded.resolved << "\n";
        return s.str();
    }());
    const RelaxationResult relaxed = relaxUnderGravity(scene, loaded.relaxation);
    std::unique_ptr<SceneRecorder> recorder;
    if (!loaded.building.sets.empty()) recorder = std::make_unique<DamageIndicators>(loaded.building, scene.mesh);
    else if (loaded.flume) recorder = std::make_unique<FlumeRecorder>(*loaded.flume);
    if (loaded.output.fields && loaded.output.particle_forces) scene.particles.enableForceRecord();
    Simulation sim(scene);
    RunOutput output(scene, options.out_dir, loaded.output, loaded.monitors, options.progress, recorder.get());
    const RunOutcome outcome = sim.run(output);
    output.finish(scene);
    if (loaded.output.final_particles) io::writeFileAtomically(options.out_dir / "particles_final.csv", finalParticlesCsv(scene.particles));

    const EnergySnapshot& e = scene.energy.current;
    nlohmann::json j;
    stampIdentity(j, io::kSummaryFormat);
    j["scene"] = scene.name;
    j["steps"] = outcome.steps;
    if (loaded.sample.given) j["sample"] = {{"v", loaded.sample.v}, {"h", loaded.sample.h}, {"rho", loaded.sample.rho}};
    if (recorder) j[recorder->summaryKey()] = recorder->finish(scene, options.out_dir);
    if (relaxed.ran)
        j["relaxation"] = {{"time", relaxed.time},           {"steps", relaxed.steps},
                           {"wall_seconds", relaxed.wall_seconds}, {"converged", relaxed.converged},
                           {"kinetic_ratio", relaxed.kinetic_ratio}, {"max_displacement", relaxed.max_displacement},
                           {"residual", relaxed.residual}};
    j["end_time"] = scene.time;
    j["dt"] = scene.dt;
    j["critical_dt"] = sim.critical().dt;
    j["critical_dt_limited_by"] = sim.critical().limiting;
    j["wall_seconds"] = outcome.wall_seconds;
    j["threads"] = threads;
    j["particles"] = scene.particles.size();
    const FeMesh& mesh = scene.mesh;
    j["elements"] = mesh.hexahedra.size();
    j["beams"] = mesh.beams.size();
    const double steps = static_cast<double>(outcome.steps);
    j["particle_steps_per_second"] = outcome.wall_seconds > 0 ? steps * static_cast<double>(scene.particles.size()) / outcome.wall_seconds : 0.0;
    j["element_steps_per_second"] =
        outcome.wall_seconds > 0 ? steps * static_cast<double>(mesh.hexahedra.size() + mesh.beams.size()) / outcome.wall_seconds : 0.0;
    nlohmann::json energy = {{"kinetic", e.kinetic()},
                             {"total", e.total()},
                             {"initial_total", scene.energy.initial.total()},
                             {"balance_error", scene.energy.balanceError()},
                             {"max_balance_error", scene.energy.maxBalanceError()}};
    for (const EnergyTerm& t : kEnergyTerms) energy[std::string(t.name)] = e.*t.value;
    j["energy"] = energy;
    j["stable"] = outcome.stable;
    if (!outcome.stable) j["instability"] = outcome.reason;
    j["max_overlap_ratio"] = outcome.max_overlap_ratio;
    j["state_digest"] = hex(stateDigest(scene));
    j["rebuilds"] = scene.rebuilds;
    j["contacts"] = contactsInTouch(scene);
    j["contact_candidates"] = scene.pairs.size();
    j["pipeline"] = sim.describePipeline();
    nlohmann::json stages = nlohmann::json::object();
    for (const StageInfo& info : kStages) {
        nlohmann::json names = nlohmann::json::array();
        for (const Engine* e : sim.pipeline().inStage(info.stage)) names.push_back(e->name());
        stages[std::string(info.name)] = names;
    }
    j["stages"] = stages;
    for (const auto& [name, secs] : outcome.engine_seconds) j["engine_seconds"][name] = secs;
    if (loaded.generated_solid_fraction > 0.0) {
        j["generated"] = {{"solid_fraction", loaded.generated_solid_fraction}, {"bulk_density", loaded.generated_bulk_density}};
    }
    nlohmann::json walls = nlohmann::json::array();
    const auto& wf = output.lastWalls();
    for (std::size_t w = 0; w < scene.walls.size(); ++w) {
        const Wall& wall = scene.walls.walls[w];
        nlohmann::json jw = {{"name", wall.name}};
        if (wall.is_box) {
            jw["min"] = vec(wall.box_min);
            jw["max"] = vec(wall.box_max);
        }
        if (w < wf.size()) jw["force"] = {{"resultant", vec(wf[w].resultant)}, {"normal", wf[w].normal}, {"tangential", wf[w].tangential}};
        walls.push_back(jw);
    }
    j["walls"] = walls;
    if (const coupling::CouplingWorkspace* cw = sim.pipeline().coupling.get()) {
        std::size_t touching = 0;
        for (double k : cw->contacts.kn) touching += k > 0.0;
        nlohmann::json force = nlohmann::json::object(), peak = nlohmann::json::object();
        const auto& last = output.lastMeshContact();
        const auto& peaks = output.peakMeshContact();
        for (std::size_t g : forceGroups(scene)) {
            const char* name = coupling::forceGroupName(g);
            if (g < last.size())
                force[name] = {{"resultant", vec(last[g].resultant)}, {"normal", last[g].normal}, {"tangential", last[g].tangential}};
            if (g < peaks.size()) peak[name] = peaks[g];
        }
        j["coupling"] = {{"contacts", touching},
                         {"candidates", cw->contacts.size()},
                         {"surface_pieces", cw->search->grid().pieces()},
                         {"face_grid_voxel", cw->search->grid().voxelSize()},
                         {"refreshes", cw->search->refreshes()},
                         {"regrids", cw->search->regrids()},
                         {"local_updates", cw->search->replacements()},
                         {"soft_constraint_dt", cw->soft_dt},
                         {"penalty_critical_dt", cw->limit.limit.critical},
                         {"force", force},
                         {"peak_force", peak}};
    }
    if (!mesh.empty()) {
        std::size_t eroded = 0;
        for (auto a : mesh.hexahedra.alive) eroded += a == 0;
        j["fem"] = {{"nodes", mesh.nodes.size()},
                    {"eroded_elements", eroded},
                    {"eight_point_elements", mesh.hexahedra.full_history_offset.size()},
                    {"min_dt", outcome.min_dt},
                    {"max_dt", outcome.max_dt},
                    {"hourglass_to_internal", e.internal > 0.0 ? e.hourglass / e.internal : 0.0},
                    {"energy_by_component", energyByComponent(mesh)},
                    {"energy_by_damage", energyByDamage(mesh)}};
        nlohmann::json monitors = nlohmann::json::object();
        for (const NodeMonitor& m : loaded.monitors)
            monitors[m.name] = {{"node", m.node},
                                {"position", vec(mesh.nodes.x0[m.node])},
                                {"displacement", vec(mesh.nodes.x[m.node] - mesh.nodes.x0[m.node])},
                                {"velocity", vec(mesh.nodes.v[m.node])}};
        j["monitors"] = monitors;
    }
    io::writeFileAtomically(options.out_dir / "summary.json", j.dump(2) + "\n");
    return j;
}

}  // namespace rubble::app
