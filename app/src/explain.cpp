// `rubble run --explain`: the pipeline a scene gets and the cost of each of its engines per step.
#include "rubble/app/explain.hpp"

#include "rubble/engine/simulation.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace rubble::app {

namespace {

struct DiscardFrames final : OutputSink {
    void frame(const Scene&, const OutputFrame&) override {}
};

/// One line per engine: microseconds per step and share of the step.
void printCosts(const std::vector<std::pair<std::string, double>>& seconds, double steps, std::ostream& out) {
    double total = 0.0;
    for (const auto& [name, s] : seconds) total += s;
    for (const auto& [name, s] : seconds)
        out << "  " << std::setw(10) << std::fixed << std::setprecision(2) << 1e6 * s / steps << " us/step "
            << std::setw(5) << std::setprecision(1) << (total > 0.0 ? 100.0 * s / total : 0.0) << " %  " << name << "\n";
    out << "  " << std::setw(10) << std::setprecision(2) << 1e6 * total / steps << " us/step in all\n";
    out << std::defaultfloat << std::setprecision(6);
}

}  // namespace

void explainScene(LoadedScene& loaded, int trial_steps, const std::filesystem::path& last_run, std::ostream& out) {
    Scene& scene = loaded.scene;
    Simulation sim(scene);
    const Pipeline& pipeline = sim.pipeline();
    out << "scene " << scene.name << ": particles " << scene.particles.size() << ", walls " << scene.walls.size() << ", nodes "
        << scene.mesh.nodes.size() << ", hexahedra " << scene.mesh.hexahedra.size() << ", beams " << scene.mesh.beams.size() << "\n";
    if (loaded.relaxation.time > 0.0 && !scene.mesh.empty())
        out << "relaxation: the mesh alone under gravity, mass damping " << loaded.relaxation.mass_damping
            << " 1/s, until its kinetic energy is below " << loaded.relaxation.tolerance << " of its peak (at most "
            << loaded.relaxation.time << " s); then the run starts from rest\n";
    out << "pipeline (by stage, in run order):\n";
    for (const auto& line : pipeline.describeByStage()) out << "  " << line << "\n";
    out << "state kept: particle rotation and tangential history " << (scene.particles.rotating() ? "yes" : "no (frictionless)")
        << "; FE workspace " << (pipeline.fe ? "yes" : "none") << "; coupling workspace " << (pipeline.coupling ? "yes" : "none")
        << "\n";
    out << "critical steps (safety x critical = allowed):\n";
    for (const auto& e : pipeline.engines()) {
        const StepLimit l = e->stepLimit();
        if (!(l.critical < std::numeric_limits<double>::infinity())) continue;
        out << "  " << l.safety << " x " << l.critical << " s = " << l.allowed() << " s: " << e->name() << " ("
            << e->limitingDetail() << ")\n";
    }
    out << "critical step " << sim.critical().dt << " s, limited by " << sim.critical().limiting << "\ndt " << scene.dt << " s, "
        << std::ceil(scene.settings.end_time / scene.dt - 1e-9) << " steps\n";

    if (trial_steps > 0) {
        scene.settings.end_time = scene.time + (trial_steps - 0.5) * scene.dt;
        scene.settings.output_interval = std::numeric_limits<double>::max();
        for (const auto& e : pipeline.engines()) e->seconds = 0.0;
        DiscardFrames discard;
        const RunOutcome trial = sim.run(discard);
        out << "cost per step, from a trial of " << trial.steps << " steps from the initial state (no output"
            << (trial.stable ? "" : "; stopped: " + trial.reason) << "):\n";
        std::vector<std::pair<std::string, double>> seconds;
        for (const auto& e : pipeline.engines()) seconds.emplace_back(e->name(), e->seconds);
        if (trial.steps > 0) printCosts(seconds, static_cast<double>(trial.steps), out);
    }

    const std::filesystem::path summary = last_run / "summary.json";
    std::ifstream in(summary);
    if (!in) return;
    const nlohmann::json last = nlohmann::json::parse(in, nullptr, false);
    if (last.is_discarded() || !last.contains("engine_seconds") || !last.contains("steps") || last["steps"].get<double>() <= 0.0)
        return;
    std::vector<std::pair<std::string, double>> seconds;
    for (const auto& [name, s] : last["engine_seconds"].items()) seconds.emplace_back(name, s.get<double>());
    out << "cost per step, from the last run in " << last_run.string() << " (" << last["steps"] << " steps, "
        << last["wall_seconds"].get<double>() << " s):\n";
    printCosts(seconds, last["steps"].get<double>(), out);
}

}  // namespace rubble::app
