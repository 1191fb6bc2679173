// `rubble run` on a coupled scene (particles and a mesh): the coupling engines in their stages,
// summary.json's coupling record and energy terms, the contact force series in timeseries.h5 and
// the plot; [coupling] keys that have no meaning for the mesh contact, or a [coupling] table in a
// scene without both particles and a mesh, exit 2 naming the key.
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
using rubble::test::writeFile;
namespace fs = std::filesystem;

namespace {
const std::string kWall = std::string(RUBBLE_SOURCE_DIR) + "/scenes/debris_on_wall.toml";
const std::string kPacking = std::string(RUBBLE_SOURCE_DIR) + "/scenes/packing.toml";
const std::string kShort = "--set simulation.end_time=0.006";

}  // namespace

TEST(CliRunCoupling, DebrisOnAWallRunsCoupledAndRecordsTheContact) {
    const fs::path dir = freshFolder();
    const auto r = runRubble(dir, "run " + quoted(kWall) + " " + kShort + " --quiet --out " + quoted((dir / "run").string()));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(readText(dir / "run" / "summary.json"));
    EXPECT_TRUE(j["stable"].get<bool>());
    ASSERT_EQ(j["stages"]["coupling forces"].size(), 1u);
    EXPECT_TRUE(contains(j["stages"]["coupling forces"][0].get<std::string>(), "ParticleMeshContacts"));
    EXPECT_EQ(j["stages"]["search"].size(), 2u);
    EXPECT_EQ(j["stages"]["erosion"].size(), 2u);
    EXPECT_GT(j["coupling"]["contacts"].get<int>(), 0);
    EXPECT_GT(j["coupling"]["peak_force"]["wall"].get<double>(), 0.0);
    EXPECT_GT(j["energy"]["coupling_work_on_mesh"].get<double>(), 0.0);
    EXPECT_LT(j["energy"]["max_balance_error"].get<double>(), 0.01);
    const fs::path ts = dir / "run" / "timeseries.h5";
    for (const char* s : {"coupling/wall/force_normal", "coupling/rebar/force_x", "energy/coupling_elastic", "energy/coupling_work_on_mesh"})
        EXPECT_TRUE(hasDataset(ts, s)) << s;
    const std::string plot = std::string(RUBBLE_PLOT_PYTHON) + " " + quoted(std::string(RUBBLE_SOURCE_DIR) + "/scripts/plots/plot_run.py") +
                             " " + quoted((dir / "run").string()) + " > /dev/null";
    EXPECT_EQ(std::system(plot.c_str()), 0);
    EXPECT_TRUE(fs::exists(dir / "run" / "run.png"));
}

TEST(CliRunCoupling, ExplainNamesTheCouplingStagesAndTheLimitingEngine) {
    const fs::path dir = freshFolder();
    const auto r = runRubble(dir, "run " + quoted(kWall) + " --explain");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "coupling forces: ParticleMeshContacts")) << r.out;
    EXPECT_TRUE(contains(r.out, "search: VerletBroadPhase")) << r.out;
    EXPECT_TRUE(contains(r.out, "MeshSurfaceSearch")) << r.out;
    EXPECT_TRUE(contains(r.out, "limited by penalty spring")) << r.out;
}

TEST(CliRunCoupling, SwitchedOffTheCouplingLeavesNoEngine) {
    const fs::path dir = freshFolder();
    const auto r = runRubble(dir, "run " + quoted(kWall) + " " + kShort + " --set coupling.enabled=false --quiet --out " +
                                      quoted((dir / "run").string()));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(readText(dir / "run" / "summary.json"));
    EXPECT_TRUE(j["stages"]["coupling forces"].empty());
    EXPECT_FALSE(j.contains("coupling"));
    EXPECT_FALSE(hasDataset(dir / "run" / "timeseries.h5", "coupling/wall/force_normal"));
}

TEST(CliRunCoupling, StiffnessKeysAndUncoupledScenesAreRefused) {
    const fs::path dir = freshFolder();
    expectRefused(runRubble(dir, "run " + quoted(kWall) + " --set coupling.norm_k=1 --explain"), {"debris_on_wall.toml", "coupling.norm_k", "slsfac"});
    expectRefused(runRubble(dir, "run " + quoted(kWall) + " --set coupling.sofscl=2 --explain"), {"coupling.sofscl", "2"});
    expectRefused(runRubble(dir, "run " + quoted(kWall) + " --set coupling.slsfac=0 --explain"), {"coupling.slsfac"});
    expectRefused(runRubble(dir, "run " + quoted(kPacking) + " --set coupling.friction=0.3 --explain"), {"packing.toml", "coupling", "[fem]"});
}

TEST(CliRunCoupling, EnergyLostThroughNoBookedSinkBeyondTheLimitStopsTheRun) {
    // A 0.1 m sphere on a node of 0.1 m faces loses about 1 % of its energy at first touch (the
    // dashpot's onset against a node as light as the sphere): under a 0.5 % limit the run stops there.
    const fs::path dir = freshFolder();
    const std::string sphere = std::string(RUBBLE_SOURCE_DIR) + "/scenes/stability/big_sphere.toml";
    const std::string small = " --set particles.positions=[[-0.055,0.5,0.5]] --set particles.radii=[0.05]";
    const auto r = runRubble(dir, "run " + quoted(sphere) + small + " --set simulation.max_energy_loss=0.005 --quiet --out " +
                                      quoted((dir / "run").string()));
    EXPECT_EQ(r.exit_code, 3) << r.err;
    EXPECT_TRUE(contains(r.err, "energy fell by")) << r.err;
    EXPECT_TRUE(contains(r.err, "limit simulation.max_energy_loss = 0.5 %")) << r.err;
    const auto j = nlohmann::json::parse(readText(dir / "run" / "summary.json"));
    EXPECT_FALSE(j["stable"].get<bool>());
    EXPECT_LT(j["end_time"].get<double>(), 0.005) << "stopped at the impact, not at the end";
    // The default limit (5 %) lets the same run finish.
    const auto fine = runRubble(dir, "run " + quoted(sphere) + small + " --quiet --out " + quoted((dir / "fine").string()));
    EXPECT_EQ(fine.exit_code, 0) << fine.err;
}
