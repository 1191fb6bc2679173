// The `rubble` executable: subcommands over the engine and the study's workflow (run, sample,
// analyze, mesh, material-test, campaign, convergence).
// `rubble --version` prints the build (build_info.hpp). Exit 0 on success, 2 on bad input (one line naming the file, key and value), 1 on other errors.
#include "rubble/app/scene_error.hpp"
#include "rubble/app/subcommand.hpp"
#include "rubble/engine/build_info.hpp"

#include <malloc.h>

#include <iostream>

int main(int argc, char** argv) {
    // Freed rebuild buffers stay in the heap for the next rebuild instead of returning to the
    // kernel: faulting fresh pages in is expensive on virtual machines (docs/performance.md).
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
    CLI::App app{"rubble: CPU DEM-FEM solver for debris avalanches striking RC buildings"};
    app.set_version_flag("--version", [] { return rubble::versionText(); }, "print the version, commit, build type, compiler and SIMD width");
    app.require_subcommand(1);
    const rubble::app::Subcommand commands[] = {rubble::app::addRunCommand(app), rubble::app::addSampleCommand(app),
                                                rubble::app::addAnalyzeCommand(app),
                                                rubble::app::addMaterialTestCommand(app),
                                                rubble::app::addMeshCommand(app),
                                                rubble::app::addCampaignCommand(app),
                                                rubble::app::addConvergenceCommand(app)};
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);  // --help
        std::cerr << "rubble: " << e.what() << "\n";   // one line, exit 2: bad input
        return 2;
    }
    try {
        for (const auto& c : commands)
            if (c.cli->parsed()) return c.execute();
    } catch (const rubble::app::SceneError& e) {
        std::cerr << "rubble: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "rubble: error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
