// The `rubble` executable: subcommands over the engine (run now; mesh, sample, material-test,
// analyze, campaign, convergence come with their issues). Exit 0 on success, 2 on bad input.
#include "rubble/app/run_command.hpp"
#include "rubble/app/scene_error.hpp"
#include "rubble/engine/simulation.hpp"

#include <CLI/CLI.hpp>

#include <iostream>
#include <malloc.h>
#include <unistd.h>

int main(int argc, char** argv) {
    // Freed rebuild buffers stay in the heap for the next rebuild instead of returning to the
    // kernel: faulting fresh pages in is expensive on virtual machines (README, "Measured").
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    CLI::App app{"rubble: CPU DEM-FEM solver for debris avalanches striking RC buildings"};
    app.require_subcommand(1);

    std::string scene_path;
    std::vector<std::string> overrides;
    rubble::app::RunOptions options;
    std::string out_dir;
    bool quiet = false;
    CLI::App* run = app.add_subcommand("run", "run one scene to a run directory");
    run->add_option("scene", scene_path, "scene file (TOML)")->required();
    run->add_option("--set", overrides, "override a scene key: --set particles.count=5000 (repeatable)");
    run->add_option("--threads", options.threads, "worker threads (default: all)")->check(CLI::Range(1, 1024));
    run->add_option("--out", out_dir, "run directory (default: out/<scene name>)");
    run->add_flag("--quiet", quiet, "no progress output");
    run->add_flag("--explain", options.explain, "print the pipeline and time step, then stop");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;
    }

    try {
        if (run->parsed()) {
            rubble::app::LoadedScene loaded = rubble::app::loadScene(scene_path, overrides);
            options.out_dir = out_dir.empty() ? std::filesystem::path("out") / loaded.scene.name : std::filesystem::path(out_dir);
            options.progress = !quiet && isatty(STDOUT_FILENO);
            const auto summary = rubble::app::runScene(loaded, options);
            if (options.explain) return 0;
            if (!quiet) {
                std::cout << "rubble run: " << summary["particles"] << " particles, " << summary["steps"] << " steps in "
                          << summary["wall_seconds"].get<double>() << " s ("
                          << summary["particle_steps_per_second"].get<double>() / 1e6 << " M particle-steps/s), energy balance error "
                          << summary["energy"]["balance_error"].get<double>() << " -> " << options.out_dir.string() << "\n";
            }
            if (!summary["stable"].get<bool>()) {
                std::cerr << "rubble run: unstable: " << summary["instability"].get<std::string>() << "\n";
                return 3;
            }
        }
    } catch (const rubble::app::SceneError& e) {
        std::cerr << "rubble: " << e.what() << "\n";
        return 2;
    } catch (const rubble::SceneRefused& e) {
        std::cerr << "rubble: " << scene_path << ": " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "rubble: error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
