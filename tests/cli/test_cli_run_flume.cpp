// `rubble run scenes/flume.toml`, shortened (the barrier 0.25 m below the mass, 0.35 s, coarser
// grains): the barrier force, flow front and deposit reach summary.json, timeseries.h5 and flume.h5,
// the plot draws them; the elastic barrier runs through the coupling; keys that do not belong to the
// flume are refused.
#include "cli/cli_support.hpp"
#include "hdf5_support.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

using rubble::test::contains;
using rubble::test::expectRefused;
using rubble::test::freshFolder;
using rubble::test::hasDataset;
using rubble::test::quoted;
using rubble::test::readText;
using rubble::test::runRubble;
namespace fs = std::filesystem;

namespace {
const std::string kFlume = std::string(RUBBLE_SOURCE_DIR) + "/scenes/flume.toml";
const std::string kShort =
    "--set flume.barrier_distance=0.25 --set simulation.end_time=0.35 --set particles.d_min=0.016 --set particles.d_max=0.02 --quiet";

}  // namespace

TEST(CliRunFlume, ShortFlumeRecordsTheBarrierForceFrontAndDeposit) {
    const fs::path dir = freshFolder();
    const fs::path run = dir / "run";
    const auto r = runRubble(dir, "run " + quoted(kFlume) + " " + kShort + " --out " + quoted(run.string()));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(readText(run / "summary.json"));
    EXPECT_TRUE(j["stable"].get<bool>());
    EXPECT_LT(j["energy"]["max_balance_error"].get<double>(), 0.01);
    const auto& f = j["flume"];
    EXPECT_EQ(f["barrier"], "rigid");
    EXPECT_NEAR(f["barrier_position"].get<double>(), 0.44 + 0.25, 1e-12);
    EXPECT_NEAR(f["angle_deg"].get<double>(), 50.0, 1e-9);
    // The mass reaches the barrier and leans on it: a force, an arrival, a deposit against it.
    EXPECT_GT(f["front_arrival_time"].get<double>(), 0.0);
    EXPECT_GT(f["peak_force"].get<double>(), 0.0);
    EXPECT_GT(f["peak_force_smoothed"].get<double>(), 0.0);
    EXPECT_LE(f["final_front_position"].get<double>(), f["barrier_position"].get<double>());
    EXPECT_GT(f["deposit_length_perpendicular"].get<double>(), 0.0);
    EXPECT_GT(f["deposit_length_parallel"].get<double>(), 0.0);
    EXPECT_LE(f["deposit_length_parallel"].get<double>(), 0.4 + 0.02);
    for (const char* s : {"time", "barrier_force", "barrier_force_smoothed", "front_position", "front_velocity"})
        EXPECT_TRUE(hasDataset(run / "flume.h5", s)) << s;
    for (const char* s : {"barrier_force", "front_position", "front_velocity"})
        EXPECT_TRUE(hasDataset(run / "timeseries.h5", std::string("flume/") + s)) << s;
    const std::string plot = std::string(RUBBLE_PLOT_PYTHON) + " " + quoted(std::string(RUBBLE_SOURCE_DIR) + "/scripts/plots/plot_flume.py") +
                             " " + quoted(run.string()) + " > /dev/null";
    EXPECT_EQ(std::system(plot.c_str()), 0);
    EXPECT_TRUE(fs::exists(run / "flume.png"));
}

TEST(CliRunFlume, ElasticBarrierIsAPlateMetThroughTheCoupling) {
    const fs::path dir = freshFolder();
    const fs::path run = dir / "run";
    const auto r = runRubble(dir, "run " + quoted(kFlume) + " " + kShort + " --set flume.barrier=elastic --set coupling.slsfac=0.002 --out " + quoted(run.string()));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(readText(run / "summary.json"));
    EXPECT_TRUE(j["stable"].get<bool>());
    EXPECT_LT(j["energy"]["max_balance_error"].get<double>(), 0.01);
    EXPECT_EQ(j["flume"]["barrier"], "elastic");
    EXPECT_EQ(j["walls"].size(), 3u);  // floor and side walls; the barrier is the mesh
    EXPECT_GT(j["elements"].get<int>(), 0);
    ASSERT_EQ(j["stages"]["coupling forces"].size(), 1u);
    EXPECT_GT(j["flume"]["peak_force"].get<double>(), 0.0);
    EXPECT_GT(j["coupling"]["peak_force"]["none"].get<double>(), 0.0);
}

TEST(CliRunFlume, KeysThatDoNotBelongToTheFlumeAreRefused) {
    const fs::path dir = freshFolder();
    expectRefused(runRubble(dir, "run " + quoted(kFlume) + " --set particles.source=generate --explain"), {"flume.toml", "particles.source", "flume"});
    expectRefused(runRubble(dir, "run " + quoted(kFlume) + " --set flume.barrier_young=1e9 --explain"), {"flume.barrier_young", "elastic"});
    expectRefused(runRubble(dir, "run " + quoted(kFlume) + " --set simulation.gravity=[0,0,-9.81] --explain"), {"simulation.gravity", "flume.gravity"});
    expectRefused(runRubble(dir, "run " + quoted(kFlume) + " --set flume.angle_deg=95 --explain"), {"flume.angle_deg", "95"});
    expectRefused(runRubble(dir, "run " + quoted(kFlume) + " --set flume.barrier_distance=5 --explain"), {"flume.barrier_distance"});
    expectRefused(runRubble(dir, "run " + quoted(kFlume) + " --set particles.density=2000 --explain"), {"particles.density", "flume"});
}
