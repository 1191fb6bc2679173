// The building-impact scene at a coarse resolution (scenes/building_impact.toml, PAPER §8-9): the
// building settled under gravity stays below every Table 7 threshold with no debris, a mid-range
// sample runs stably with a closed energy balance and writes every output, the hourglass energy
// at the default resolution stays below a tenth of the internal energy, the response grows
// with the sample's speed and flow height, and against a stiff elastic building the force after the
// first surge has the hydrodynamic scale rho v^2 h w.
#include "hdf5_support.hpp"
#include "test_support.hpp"
#include "rubble/app/run_command.hpp"
#include "rubble/app/scene_loader.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

using namespace rubble;
namespace fs = std::filesystem;

namespace {

const std::string kScene = std::string(RUBBLE_SOURCE_DIR) + "/scenes/building_impact.toml";

/// The coarse resolution of the ctest runs: 0.3 m elements (one through the walls and slabs, as at
/// the default 0.2 m) and particles of the same size.
std::vector<std::string> coarse(double v, double h, double rho) {
    return {"mesh.element_size=0.3", "particles.d_min=0.25", "particles.d_max=0.35",
            "sample.v=" + std::to_string(v), "sample.h=" + std::to_string(h), "sample.rho=" + std::to_string(rho)};
}

nlohmann::json run(app::LoadedScene& loaded, const fs::path& out) {
    app::RunOptions options;
    options.out_dir = out;
    options.threads = 2;
    return app::runScene(loaded, options);
}


}  // namespace

TEST(BuildingImpact, QuietStartStaysBelowEveryTable7Threshold) {
    app::LoadedScene loaded = app::loadScene(kScene, coarse(6.0, 3.0, 1800.0));
    // No debris: the building, settled under its own weight, alone for the run's 0.15 s.
    loaded.scene.particles = Particles{};
    loaded.scene.walls = Walls{};
    const auto j = run(loaded, test::freshFolder());
    ASSERT_TRUE(j["stable"].get<bool>());
    EXPECT_TRUE(j["stages"]["coupling forces"].empty());
    EXPECT_TRUE(j["relaxation"]["converged"].get<bool>()) << j["relaxation"].dump();
    // At rest: the out-of-balance force is below the scene's relaxation.residual of the weight.
    EXPECT_LT(j["relaxation"]["residual"].get<double>(), 1e-3) << j["relaxation"].dump();
    const auto& r = j["response"];
    std::printf("quiet start: drift %.3g, D_wall %.3g m, D_column %.3g m, eroded %d\n", r["drift_ratio_rear"].get<double>(),
                r["d_wall"].get<double>(), r["d_column"].get<double>(), r["eroded_elements"].get<int>());
    EXPECT_LT(r["drift_ratio_rear"].get<double>(), 1.0 / 550.0);
    EXPECT_LT(r["d_wall"].get<double>(), 1e-3);
    EXPECT_LT(r["d_column"].get<double>(), 1e-2);
    EXPECT_EQ(r["eroded_elements"].get<int>(), 0);
    EXPECT_EQ(r["peak_impact_force"].get<double>(), 0.0);
}

TEST(BuildingImpact, MidRangeSampleRunsStablyAndWritesEveryOutput) {
    app::LoadedScene loaded = app::loadScene(kScene, coarse(6.0, 3.0, 1800.0));
    const fs::path out = test::freshFolder();
    const auto j = run(loaded, out);
    ASSERT_TRUE(j["stable"].get<bool>()) << j.dump();
    EXPECT_GE(j["end_time"].get<double>(), 0.15 - 1e-9);
    EXPECT_LT(j["energy"]["max_balance_error"].get<double>(), 0.02);
    EXPECT_EQ(j["sample"]["v"].get<double>(), 6.0);
    EXPECT_EQ(j["sample"]["h"].get<double>(), 3.0);
    EXPECT_EQ(j["sample"]["rho"].get<double>(), 1800.0);
    const auto& r = j["response"];
    for (const char* key : {"drift_ratio_rear", "d_wall", "d_column", "peak_impact_force"}) EXPECT_GT(r[key].get<double>(), 0.0) << key;
    EXPECT_GE(r["eroded_elements"].get<int>(), 0);
    // The damage bins hold every alive hexahedron and, with the component split, the same work.
    const auto& bins = j["fem"]["energy_by_damage"];
    double bin_elements = 0.0, bin_hourglass = 0.0, component_hourglass = 0.0;
    for (const char* b : {"intact", "damaged", "cracked"}) {
        bin_elements += bins[b]["elements"].get<double>();
        bin_hourglass += bins[b]["hourglass"].get<double>();
    }
    for (const auto& [name, c] : j["fem"]["energy_by_component"].items()) component_hourglass += c["hourglass"].get<double>();
    EXPECT_EQ(bin_elements, static_cast<double>(j["elements"].get<int>() - r["eroded_elements"].get<int>()));
    EXPECT_NEAR(bin_hourglass, component_hourglass, 1e-9 * component_hourglass);
    ASSERT_EQ(r["drift_ratio_by_storey"].size(), 2u);
    EXPECT_EQ(r["drift_ratio_rear"].get<double>(),
              std::max(r["drift_ratio_by_storey"][0].get<double>(), r["drift_ratio_by_storey"][1].get<double>()));
    const fs::path ts = out / "timeseries.h5";
    for (const char* s : {"response/drift_ratio_storey_0", "response/drift_ratio_storey_1", "response/d_wall", "response/d_column",
                          "response/eroded_elements", "response/impact_force", "lines/line_A/node_0/u_x", "lines/line_C/node_0/u_z",
                          "coupling/wall/force_normal"})
        EXPECT_TRUE(test::hasDataset(ts, s)) << s;
    EXPECT_TRUE(fs::exists(out / "fields.h5"));
    EXPECT_TRUE(fs::exists(out / "fields.xdmf"));
    const std::string plot = std::string(RUBBLE_PLOT_PYTHON) + " '" + RUBBLE_SOURCE_DIR + "/scripts/plots/plot_impact.py' '" +
                             out.string() + "' > /dev/null";
    EXPECT_EQ(std::system(plot.c_str()), 0);
    EXPECT_TRUE(fs::exists(out / "impact.png"));
}

TEST(BuildingImpact, HourglassEnergyStaysBelowATenthOfTheInternalEnergyAtTheDefaultResolution) {
    // LS-DYNA's rule of thumb, at the scene's own resolution (0.2 m, no resolution keys set): the
    // cracked elements whose hourglass work reaches full_integration_hourglass go to eight points.
    app::LoadedScene loaded = app::loadScene(kScene, {"output.fields=false"});
    const auto j = run(loaded, test::freshFolder());
    ASSERT_TRUE(j["stable"].get<bool>()) << j.dump();
    const auto& fem = j["fem"];
    std::printf("hourglass / internal %.4g, eight-point elements %d, eroded %d\n", fem["hourglass_to_internal"].get<double>(),
                fem["eight_point_elements"].get<int>(), fem["eroded_elements"].get<int>());
    EXPECT_GT(fem["eight_point_elements"].get<int>(), 0) << "the default switches the cracked elements";
    EXPECT_LT(fem["hourglass_to_internal"].get<double>(), 0.10);
    EXPECT_LT(j["energy"]["max_balance_error"].get<double>(), 0.02);
}

TEST(BuildingImpact, ResponseGrowsWithSpeedAndFlowHeight) {
    double drift = 0.0, force = 0.0;
    for (const auto& [v, h] : std::vector<std::pair<double, double>>{{2.0, 1.5}, {4.0, 2.25}, {6.0, 3.0}}) {
        app::LoadedScene loaded = app::loadScene(kScene, coarse(v, h, 1800.0));
        const auto j = run(loaded, test::freshFolder());
        ASSERT_TRUE(j["stable"].get<bool>()) << "v " << v << " h " << h;
        const double d = j["response"]["drift_ratio_rear"].get<double>(), f = j["response"]["peak_impact_force"].get<double>();
        std::printf("v %.1f m/s h %.2f m: drift %.4g, peak force %.4g N\n", v, h, d, f);
        EXPECT_GT(d, drift) << "v " << v << " h " << h;
        EXPECT_GT(f, force) << "v " << v << " h " << h;
        drift = d;
        force = f;
    }
}

TEST(BuildingImpact, ForceAfterTheSurgeHasTheHydrodynamicScale) {
    // A stiff elastic building (the scene's stiff_elastic, here at concrete's 30 GPa: the force's
    // windows are those of 300 GPa within their scatter, docs/accuracy.md, at a third of the steps), a block
    // 6 m long so that it still arrives over the window, and a frictionless ground so that the
    // block reaches the face at v rather than braked by the ground.
    const double v = 6.0, h = 3.0, rho = 1800.0;
    std::vector<std::string> sets = coarse(v, h, rho);
    sets.insert(sets.end(), {"fem.meshes.0.material=stiff_elastic", "fem.materials.2.young=30e9", "debris.length=6",
                             "debris.ground_friction=0", "simulation.end_time=0.45", "output.fields=false"});
    app::LoadedScene loaded = app::loadScene(kScene, sets);
    const fs::path out = test::freshFolder();
    const auto j = run(loaded, out);
    ASSERT_TRUE(j["stable"].get<bool>()) << j.dump();
    EXPECT_EQ(j["response"]["eroded_elements"].get<int>(), 0);
    const std::vector<double> t = test::readSeries(out / "timeseries.h5", "time");
    const std::vector<double> force = test::readSeries(out / "timeseries.h5", "response/impact_force");
    ASSERT_EQ(t.size(), force.size());
    // The first 0.15 s (the study's whole run) is the surge: the front compacting against the face
    // at several times rho v^2 h w. After it the flow turns up the face: F = k rho v^2 h w, k ~ 1.
    double surge = 0.0, steady = 0.0;
    std::size_t n_surge = 0, n_steady = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (t[i] > 0.0 && t[i] <= 0.05) surge += force[i], ++n_surge;
        if (t[i] > 0.15 && t[i] <= 0.45) steady += force[i], ++n_steady;
    }
    ASSERT_GT(n_surge, 10u);
    ASSERT_GT(n_steady, 100u);
    const double scale = rho * v * v * h * 3.15;  // w = the building's width = the block's
    const double k_surge = surge / n_surge / scale, k_steady = steady / n_steady / scale;
    std::printf("F / (rho v^2 h w): surge (0-0.05 s) %.2f, quasi-steady (0.15-0.45 s) %.2f\n", k_surge, k_steady);
    EXPECT_GT(k_steady, 0.5);
    EXPECT_LT(k_steady, 2.0);
    EXPECT_GT(k_surge, k_steady);  // the compaction front's surge exceeds the steady push
}
