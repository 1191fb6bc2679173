// Simulation: pipeline assembly by scene features, time-step choice and refusal, and the run loop
// (broad phase -> pair contacts -> walls + gather + leapfrog -> moving walls -> frames).
#include "rubble/engine/simulation.hpp"

#include "rubble/engine/search/broad_phase.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

namespace rubble {

namespace {

using Clock = std::chrono::steady_clock;

void addDissipation(EnergyLedger& ledger, const dem::Dissipation& d) {
    ledger.dissipated_normal += d.normal;
    ledger.dissipated_tangential += d.tangential;
    ledger.dissipated_friction += d.friction;
    ledger.dissipated_rolling += d.rolling;
}

class BroadPhaseEngine final : public Engine {
public:
    explicit BroadPhaseEngine(Scene& scene) : bp_(scene) { bp_.rebuild(scene); }
    std::string name() const override {
        std::ostringstream s;
        s << "VerletBroadPhase(OpenVDB cells " << bp_.grid().voxelSize() << " m, skin " << bp_.skin() << " m)";
        return s.str();
    }
    void step(Scene& scene, StepState& state) override {
        if (bp_.needsRebuild(state.particles.max_displacement_squared)) bp_.rebuild(scene);
    }

private:
    BroadPhase bp_;
};

template <bool Friction, bool Rolling>
class PairContactEngine final : public Engine {
public:
    std::string name() const override {
        return std::string("ParticlePairContacts(linear spring-dashpot") + (Friction ? " + Coulomb history" : "") +
               (Rolling ? " + rolling resistance" : "") + ")";
    }
    void step(Scene& scene, StepState& state) override {
        state.pairs = dem::pairForces<Friction, Rolling>(scene, state.measure_energy);
        addDissipation(scene.energy, state.pairs.dissipated);
    }
};

template <bool Friction, bool Rolling>
class ParticleUpdateEngine final : public Engine {
public:
    explicit ParticleUpdateEngine(bool walls) : walls_(walls) {}
    std::string name() const override {
        return std::string(walls_ ? "WallContacts + " : "") + "ForceGather(CSR) + Leapfrog" +
               (Friction ? "(translation + rotation)" : "(translation)");
    }
    void step(Scene& scene, StepState& state) override {
        state.particles = dem::wallsGatherIntegrate<Friction, Rolling>(scene, state.measure_energy);
        scene.energy.wall_work += state.particles.wall_work;
        addDissipation(scene.energy, state.particles.dissipated);
    }

private:
    bool walls_;
};

class MovingWallsEngine final : public Engine {
public:
    std::string name() const override { return "MovingWalls"; }
    void step(Scene& scene, StepState&) override { scene.walls.advance(scene.dt); }
};

template <bool Friction, bool Rolling>
void addContactEngines(std::vector<std::unique_ptr<Engine>>& pipeline, bool walls) {
    pipeline.push_back(std::make_unique<PairContactEngine<Friction, Rolling>>());
    pipeline.push_back(std::make_unique<ParticleUpdateEngine<Friction, Rolling>>(walls));
}

std::string fmtDouble(double v) {
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
}

}  // namespace

Simulation::Simulation(Scene& scene) : scene_(scene) {
    SimulationSettings& set = scene.settings;
    if (scene.particles.size() == 0) throw SceneRefused("particles.count", "particles: the scene has no particles");
    critical_ = criticalStep(scene);
    if (set.dt_fixed > 0.0) {
        if (set.dt_fixed > critical_.dt)
            throw SceneRefused("simulation.dt", "simulation.dt = " + fmtDouble(set.dt_fixed) +
                                                    " s is above the critical step " + fmtDouble(critical_.dt) +
                                                    " s (set by the " + critical_.limiting + "); use at most that");
        scene.dt = set.dt_fixed;
    } else {
        scene.dt = set.dt_safety * critical_.dt;
    }
    if (!std::isfinite(scene.dt) || !(scene.dt > 0.0))
        throw SceneRefused("simulation.dt", "simulation.dt: no finite time step can be derived: " + critical_.limiting);
    const double impact = predictedImpactOverlapRatio(scene);
    if (impact > set.max_overlap_ratio)
        throw SceneRefused("particles.velocity",
                           "particles.velocity: the fastest particle would overlap its contact by about " + fmtDouble(100.0 * impact) +
                               " % of its radius on impact (limit simulation.max_overlap_ratio = " +
                               fmtDouble(100.0 * set.max_overlap_ratio) +
                               " %): the contact cannot stop it; stiffen the contact (contact.norm_k / kn) or lower the speed");

    scene.particles.enableRotation(scene.contact_table.anyFriction());
    const bool friction = scene.particles.rotating();
    const bool rolling = friction && scene.contact_table.anyRollingFriction();
    pipeline_.push_back(std::make_unique<BroadPhaseEngine>(scene));
    const bool walls = !scene.walls.empty();
    if (!friction) addContactEngines<false, false>(pipeline_, walls);
    else if (!rolling) addContactEngines<true, false>(pipeline_, walls);
    else addContactEngines<true, true>(pipeline_, walls);
    if (scene.walls.anyMoving()) pipeline_.push_back(std::make_unique<MovingWallsEngine>());
}

Simulation::~Simulation() = default;

std::vector<std::string> Simulation::describePipeline() const {
    std::vector<std::string> out;
    for (const auto& e : pipeline_) out.push_back(e->name());
    return out;
}

OutputFrame Simulation::measureFrame(const StepState& state) {
    OutputFrame f;
    f.step = scene_.step;
    f.time = scene_.time;
    EnergySnapshot& e = f.energy;
    e.kinetic_translation = state.particles.kinetic_translation;
    e.kinetic_rotation = state.particles.kinetic_rotation;
    e.potential_gravity = state.particles.potential;
    e.elastic = state.pairs.elastic + state.particles.elastic_walls;
    e.dissipated_normal = scene_.energy.dissipated_normal;
    e.dissipated_tangential = scene_.energy.dissipated_tangential;
    e.dissipated_friction = scene_.energy.dissipated_friction;
    e.dissipated_rolling = scene_.energy.dissipated_rolling;
    // Leapfrog's exact wall work up to t_n is the trapezoid sum of F V dt: the running sum less half
    // of this step's term (which belongs to the interval after t_n).
    e.wall_work = scene_.energy.wall_work - 0.5 * state.particles.wall_work;
    f.balance_error = scene_.energy.record(e);
    f.walls = dem::wallForces(scene_);
    return f;
}

RunOutcome Simulation::run(OutputSink& sink) {
    const SimulationSettings& set = scene_.settings;
    const auto total = static_cast<std::uint64_t>(std::ceil(set.end_time / scene_.dt - 1e-9));
    const auto every = static_cast<std::uint64_t>(std::max(1.0, std::round(set.output_interval / scene_.dt)));
    RunOutcome out;
    StepState state;
    const auto start = Clock::now();
    auto last_progress = start;
    const std::uint64_t first = scene_.step;  // a run continues where the last one stopped
    for (std::uint64_t n = first; n < total; ++n) {
        state.measure_energy = (n % every == 0) || n + 1 == total;
        for (auto& engine : pipeline_) {
            const auto t0 = Clock::now();
            engine->step(scene_, state);
            engine->seconds += std::chrono::duration<double>(Clock::now() - t0).count();
        }
        if (state.measure_energy) {
            // The energies are those of the state at time n dt, measured during this step.
            OutputFrame frame = measureFrame(state);
            frame.final = n + 1 == total;
            const double growth = frame.energy.total() - scene_.energy.initial.total();
            if (growth > set.max_energy_growth * scene_.energy.scale && scene_.energy.scale > 0.0) {
                out.stable = false;
                out.reason = "energy grew by " + fmtDouble(growth) + " J (" +
                             fmtDouble(100.0 * growth / scene_.energy.scale) +
                             " % of the energy in play) without a source at t = " + fmtDouble(scene_.time) +
                             " s: the time step is too large for the stiffest contact";
                frame.final = true;
            }
            sink.frame(scene_, frame);
        }
        out.max_overlap_ratio = std::max({out.max_overlap_ratio, state.pairs.max_overlap_ratio,
                                          state.particles.max_wall_overlap_ratio});
        scene_.time = static_cast<double>(n + 1) * scene_.dt;
        scene_.step = n + 1;
        out.steps = n + 1 - first;
        if (!out.stable) break;
        if (!state.particles.finite) {
            out.stable = false;
            out.reason = "particle " + std::to_string(state.particles.nonfinite_id) +
                         " reached a non-finite position or velocity at t = " + fmtDouble(scene_.time) + " s";
        } else if (state.pairs.max_overlap_ratio > set.max_overlap_ratio) {
            out.stable = false;
            out.reason = "particles " + std::to_string(state.pairs.worst_a) + " and " +
                         std::to_string(state.pairs.worst_b) + " overlap by " +
                         fmtDouble(100.0 * state.pairs.max_overlap_ratio) + " % of the smaller radius (limit " +
                         fmtDouble(100.0 * set.max_overlap_ratio) + " %) at t = " + fmtDouble(scene_.time) +
                         " s: contact too soft for the impact, or time step too large";
        } else if (state.particles.max_wall_overlap_ratio > set.max_overlap_ratio) {
            out.stable = false;
            out.reason = "particle " + std::to_string(state.particles.worst_wall_particle) + " overlaps a wall by " +
                         fmtDouble(100.0 * state.particles.max_wall_overlap_ratio) + " % of its radius (limit " +
                         fmtDouble(100.0 * set.max_overlap_ratio) + " %) at t = " + fmtDouble(scene_.time) + " s";
        }
        if (!out.stable) break;
        if ((n & 63) == 0) {
            const auto now = Clock::now();
            if (now - last_progress > std::chrono::milliseconds(250)) {
                last_progress = now;
                const double secs = std::chrono::duration<double>(now - start).count();
                sink.progress(scene_, static_cast<double>(n + 1) / static_cast<double>(total),
                              static_cast<double>(n + 1 - first) / secs);
            }
        }
    }
    out.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
    for (const auto& e : pipeline_) out.engine_seconds.emplace_back(e->name(), e->seconds);
    return out;
}

}  // namespace rubble
