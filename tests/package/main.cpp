// rubble_package_check SCENE OUT_DIR: loads SCENE through the installed C++ API (a few hundred
// particles, 10 ms), runs it into OUT_DIR and checks the summary runScene returns and summary.json.
#include "rubble/app/run_command.hpp"
#include "rubble/app/scene_loader.hpp"

#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace {
int failed(const std::string& why) {
    std::cerr << "rubble_package_check: " << why << "\n";
    return 1;
}
}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) return failed("usage: rubble_package_check SCENE OUT_DIR");
    try {
        rubble::app::LoadedScene loaded =
            rubble::app::loadScene(argv[1], {"particles.count=200", "simulation.end_time=0.01"});
        const std::size_t particles = loaded.scene.particles.size();
        rubble::app::RunOptions options;
        options.out_dir = argv[2];
        options.threads = 1;
        const nlohmann::json summary = rubble::app::runScene(loaded, options);

        const long steps = summary.at("steps").get<long>();
        const double balance = summary.at("energy").at("balance_error").get<double>();
        if (steps <= 0) return failed("no steps: " + summary.dump());
        if (particles != 200 || summary.at("particles").get<std::size_t>() != particles)
            return failed("expected 200 particles, loaded " + std::to_string(particles));
        if (!std::isfinite(balance)) return failed("energy balance error not finite");
        if (!summary.at("stable").get<bool>()) return failed("unstable run: " + summary.dump());
        const std::filesystem::path file = options.out_dir / "summary.json";
        std::ifstream in(file);
        if (!in) return failed("no " + file.string());
        const nlohmann::json written = nlohmann::json::parse(in);
        if (written.at("steps").get<long>() != steps) return failed(file.string() + " differs from the returned summary");
        std::cout << "rubble_package_check: " << steps << " steps, " << particles << " particles, energy balance error "
                  << balance << ", " << file.string() << "\n";
        return 0;
    } catch (const std::exception& e) {
        return failed(e.what());
    }
}
