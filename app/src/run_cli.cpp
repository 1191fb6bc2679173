// `rubble run SCENE.toml [--set key=value]... [--threads N] [--out DIR] [--quiet] [--explain [--explain-steps N]] [--keys]`.
#include "rubble/app/run_command.hpp"
#include "rubble/app/scene_error.hpp"
#include "rubble/app/subcommand.hpp"
#include "rubble/engine/simulation.hpp"


#include <iostream>
#include <memory>

namespace rubble::app {


namespace {

struct RunArguments {
    std::string scene_path;
    std::vector<std::string> overrides;
    RunOptions options;
    std::string out_dir;
    bool quiet = false;
    bool keys = false;
};

int runCommand(RunArguments& a) {
    try {
        LoadedScene loaded = loadScene(a.scene_path, a.overrides);
        if (a.keys) {
            for (const auto& [key, value] : loaded.keys) std::cout << key << " = " << value << "\n";
            return 0;
        }
        a.options.out_dir = a.out_dir.empty() ? std::filesystem::path("out") / loaded.scene.name
                                              : std::filesystem::path(a.out_dir);
        a.options.progress = showProgress(a.quiet);
        const auto summary = runScene(loaded, a.options);
        if (a.options.explain) return 0;
        if (!a.quiet) {
            std::cout << "rubble run: " << summary["particles"] << " particles, " << summary["steps"] << " steps in "
                      << summary["wall_seconds"].get<double>() << " s ("
                      << summary["particle_steps_per_second"].get<double>() / 1e6
                      << " M particle-steps/s), energy balance error " << summary["energy"]["balance_error"].get<double>()
                      << " -> " << a.options.out_dir.string() << "\n";
        }
        if (!summary["stable"].get<bool>()) {
            std::cerr << "rubble run: unstable: " << summary["instability"].get<std::string>() << "\n";
            return 3;
        }
        return 0;
    } catch (const SceneRefused& e) {
        throw SceneError(a.scene_path + ": " + e.what());
    }
}

}  // namespace

Subcommand addRunCommand(CLI::App& app) {
    auto a = std::make_shared<RunArguments>();
    CLI::App* run = app.add_subcommand("run", "run one scene to a run directory");
    run->add_option("scene", a->scene_path, "scene file (TOML)")->required();
    run->add_option("--set", a->overrides, "override a scene key: --set particles.count=5000 (repeatable)");
    run->add_option("-t,--threads", a->options.threads, "worker threads (default: all)")->check(CLI::Range(1, 1024));
    run->add_option("-o,--out", a->out_dir, "run directory (default: out/<scene name>)");
    run->add_flag("-q,--quiet", a->quiet, "no progress output");
    run->add_flag("--explain", a->options.explain,
                  "print the pipeline, the state kept, the time step and each engine's cost per step (a short trial, and the "
                  "last run in --out), then stop");
    run->add_option("--explain-steps", a->options.explain_steps, "steps of --explain's trial (0: none)")
        ->check(CLI::NonNegativeNumber);
    run->add_flag("--keys", a->keys,
                  "load the scene (no run) and print every key the loader reads, as dotted.key = value (defaults included)");
    return {run, [a] { return runCommand(*a); }};
}

}  // namespace rubble::app
