// Simulation: the time step from the engines' critical steps (fixed, or re-taken every step while
// elements deform), and the run loop: engines in stage order, the instabilities they report, the
// energy growth guard, and frames with the energy ledger the engines book.
#include "rubble/engine/simulation.hpp"
#include "rubble/engine/number_text.hpp"

#include "rubble/engine/fem/fe_engines.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

namespace rubble {

namespace {

using Clock = std::chrono::steady_clock;

/// "<engine>: <what sets it>" for messages and summaries.
std::string limitingOf(const Engine* engine) {
    if (!engine) return "nothing (no engine limits the step)";
    const std::string detail = engine->limitingDetail();
    return detail.empty() ? engine->name() : detail;
}

}  // namespace

Simulation::Simulation(Scene& scene) : scene_(scene), pipeline_(buildPipeline(scene)) {
    const SimulationSettings& set = scene.settings;
    const Pipeline::Limit allowed = pipeline_.limit();
    const Pipeline::Limit smallest = pipeline_.smallestCritical();
    critical_ = {allowed.critical, limitingOf(allowed.engine)};
    if (set.dt_fixed > 0.0) {
        if (set.dt_fixed > smallest.critical)
            throw SceneRefused("simulation.dt", "simulation.dt = " + numberText(set.dt_fixed) +
                                                    " s is above the critical step " + numberText(smallest.critical) +
                                                    " s (set by the " + limitingOf(smallest.engine) + "); use at most that");
        scene.dt = set.dt_fixed;
    } else {
        scene.dt = allowed.allowed;
        adaptive_ = !scene.mesh.empty();  // the elements' critical steps change as they deform
    }
    if (!std::isfinite(scene.dt) || !(scene.dt > 0.0))
        throw SceneRefused("simulation.dt", "simulation.dt: no finite time step can be derived: " + critical_.limiting);
}

Simulation::~Simulation() = default;

std::vector<std::string> Simulation::describePipeline() const {
    std::vector<std::string> out;
    for (const auto& e : pipeline_.engines()) out.push_back(e->name());
    return out;
}

OutputFrame Simulation::measureFrame(const StepState& state) {
    OutputFrame f;
    f.step = scene_.step;
    f.time = scene_.time;
    EnergySnapshot& e = f.energy;
    // The terms that accumulate step by step come from the ledger's running sums; each engine adds
    // the terms it holds (and its half-step corrections of the running ones).
    for (const EnergyTerm& t : kEnergyTerms)
        if (t.role == EnergyRole::Dissipated || t.role == EnergyRole::WorkIn || t.role == EnergyRole::Diagnostic)
            e.*t.value = scene_.energy.running.*t.value;
    for (const auto& engine : pipeline_.engines()) engine->bookEnergy(scene_, state, e);
    f.balance_error = scene_.energy.record(e);
    f.walls = state.walls;
    f.walls.resize(scene_.walls.size());
    if (pipeline_.coupling) f.mesh_contact.assign(state.coupling.force.begin(), state.coupling.force.end());
    return f;
}

std::string Simulation::fixedStepOutgrown() const {
    for (const auto& e : pipeline_.engines())
        if (e->stepLimit().critical < scene_.dt)
            return limitingOf(e.get()) + " deformed until its critical step " + numberText(e->stepLimit().critical) +
                   " s fell below simulation.dt = " + numberText(scene_.dt) + " s at t = " + numberText(scene_.time) +
                   " s: lower simulation.dt or leave it to the solver";
    return {};
}

RunOutcome Simulation::run(OutputSink& sink) {
    const SimulationSettings& set = scene_.settings;
    // A fixed step runs a known number of steps and measures every `every` steps; an adaptive one
    // (FE: dt follows the elements' critical step) runs to end_time and measures when the clock
    // passes the next output time.
    const auto total = static_cast<std::uint64_t>(std::ceil(set.end_time / scene_.dt - 1e-9));
    const auto every = static_cast<std::uint64_t>(std::max(1.0, std::round(set.output_interval / scene_.dt)));
    double next_output = scene_.step == 0 ? 0.0 : scene_.time;
    const auto finished = [&](std::uint64_t n) {
        return adaptive_ ? !(scene_.time < set.end_time * (1.0 - 1e-12)) : n >= total;
    };
    RunOutcome out;
    out.min_dt = out.max_dt = scene_.dt;
    StepState state;
    // The energy in play at the last frame: a loss is judged once that has stopped doubling from
    // frame to frame (the first steps of a scene that starts at rest carry large relative errors).
    double last_scale = 0.0;
    const auto start = Clock::now();
    auto last_progress = start;
    const std::uint64_t first = scene_.step;  // a run continues where the last one stopped
    const auto engines = pipeline_.engines();
    for (std::uint64_t n = first; !finished(n); ++n) {
        const bool last = adaptive_ ? scene_.time + scene_.dt >= set.end_time * (1.0 - 1e-12) : n + 1 == total;
        if (adaptive_) {
            state.measure_energy = scene_.time >= next_output * (1.0 - 1e-12) || last;
            if (state.measure_energy)
                while (next_output <= scene_.time * (1.0 + 1e-12)) next_output += set.output_interval;
        } else {
            state.measure_energy = (n % every == 0) || last;
        }
        state.elements = fem::ElementPassResult{};
        for (const auto& engine : engines) {
            const auto t0 = Clock::now();
            engine->step(scene_, state);
            engine->seconds += std::chrono::duration<double>(Clock::now() - t0).count();
        }
        if (state.measure_energy) {
            // The energies are those of the state at time n dt, measured during this step.
            OutputFrame frame = measureFrame(state);
            frame.final = last;
            const double growth = frame.energy.total() - scene_.energy.initial.total();
            if (growth > set.max_energy_growth * scene_.energy.scale && scene_.energy.scale > 0.0) {
                out.stable = false;
                out.reason = "energy grew by " + numberText(growth) + " J (" +
                             numberText(100.0 * growth / scene_.energy.scale) +
                             " % of the energy in play) without a source at t = " + numberText(scene_.time) +
                             " s: the time step is too large for the stiffest contact or element";
                frame.final = true;
            } else if (-growth > set.max_energy_loss * scene_.energy.scale && scene_.energy.scale > 0.0 &&
                       scene_.energy.scale <= 2.0 * last_scale) {
                out.stable = false;
                out.reason = "energy fell by " + numberText(-growth) + " J (" +
                             numberText(-100.0 * growth / scene_.energy.scale) +
                             " % of the energy in play, limit simulation.max_energy_loss = " +
                             numberText(100.0 * set.max_energy_loss) + " %) through no booked sink at t = " +
                             numberText(scene_.time) + " s: a contact or element resolved too coarsely for its load";
                frame.final = true;
            }
            last_scale = scene_.energy.scale;
            sink.frame(scene_, frame);
        }
        out.max_overlap_ratio = std::max({out.max_overlap_ratio, state.pairs.max_overlap_ratio,
                                          state.particles.max_wall_overlap_ratio});
        const double dt_taken = scene_.dt;
        scene_.time = adaptive_ ? scene_.time + dt_taken : static_cast<double>(n + 1) * dt_taken;
        scene_.step = n + 1;
        scene_.dt_previous = dt_taken;
        out.steps = n + 1 - first;
        out.min_dt = std::min(out.min_dt, dt_taken);
        out.max_dt = std::max(out.max_dt, dt_taken);
        if (!out.stable) break;
        if (!state.instability.empty()) {
            out.stable = false;
            out.reason = state.instability;
            break;
        }
        if (adaptive_) {
            scene_.dt = pipeline_.limit().allowed;
        } else if (!scene_.mesh.empty()) {
            out.reason = fixedStepOutgrown();
            if (!out.reason.empty()) {
                out.stable = false;
                break;
            }
        }
        if ((n & 63) == 0) {
            const auto now = Clock::now();
            if (now - last_progress > std::chrono::milliseconds(250)) {
                last_progress = now;
                const double secs = std::chrono::duration<double>(now - start).count();
                sink.progress(scene_, std::min(1.0, scene_.time / set.end_time),
                              static_cast<double>(n + 1 - first) / secs);
            }
        }
    }
    out.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
    for (const auto& e : engines) out.engine_seconds.emplace_back(e->name(), e->seconds);
    return out;
}

}  // namespace rubble
