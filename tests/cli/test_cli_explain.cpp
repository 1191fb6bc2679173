// `rubble run --explain`: the stages and engines each shipped kind of scene gets (and leaves out),
// the state it keeps, and each engine's cost per step from a trial and from the last run.
#include "cli/cli_support.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

namespace {

namespace fs = std::filesystem;
using rubble::test::contains;
using rubble::test::freshFolder;
using rubble::test::quoted;
using rubble::test::runRubble;

std::string scene(const std::string& name) { return quoted(std::string(RUBBLE_SOURCE_DIR) + "/scenes/" + name); }

/// The line of `out` that starts (after indentation) with `prefix`.
std::string lineStarting(const std::string& out, const std::string& prefix) {
    std::istringstream lines(out);
    for (std::string line; std::getline(lines, line);) {
        const auto first = line.find_first_not_of(' ');
        if (first != std::string::npos && line.compare(first, prefix.size(), prefix) == 0) return line;
    }
    return {};
}

/// Whether the trial's cost table lists `engine` with a positive time per step.
bool costed(const std::string& out, const std::string& engine) {
    const std::regex row("\\s+([0-9.]+) us/step\\s+[0-9.]+ %  " + engine);
    std::smatch m;
    for (auto it = std::sregex_iterator(out.begin(), out.end(), row); it != std::sregex_iterator(); ++it)
        if (std::stod((*it)[1].str()) > 0.0) return true;
    return false;
}

TEST(CliExplain, PackingIsDemOnlyAndCostsItsDemEngines) {
    const fs::path dir = freshFolder();
    const auto r = runRubble(dir, "run " + scene("packing.toml") + " --set particles.count=300 --explain");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(lineStarting(r.out, "search:"), "VerletBroadPhase")) << r.out;
    EXPECT_FALSE(contains(lineStarting(r.out, "search:"), "MeshSurfaceSearch")) << r.out;
    EXPECT_EQ(lineStarting(r.out, "element forces:"), "  element forces: (none)") << r.out;
    EXPECT_EQ(lineStarting(r.out, "coupling forces:"), "  coupling forces: (none)") << r.out;
    EXPECT_EQ(lineStarting(r.out, "erosion:"), "  erosion: (none)") << r.out;
    EXPECT_TRUE(contains(r.out, "FE workspace none; coupling workspace none")) << r.out;
    EXPECT_TRUE(contains(r.out, "cost per step, from a trial of 20 steps")) << r.out;
    EXPECT_TRUE(costed(r.out, "ParticlePairContacts")) << r.out;
    EXPECT_TRUE(costed(r.out, "WallContacts")) << r.out;
    EXPECT_FALSE(contains(r.out, "Hexahedra")) << r.out;
    EXPECT_FALSE(contains(r.out, "ParticleMeshContacts")) << r.out;
    EXPECT_FALSE(fs::exists(dir / "out")) << "--explain writes nothing";
}

TEST(CliExplain, FrictionlessPackingKeepsNoRotationOrTangentialHistory) {
    const fs::path dir = freshFolder();
    const auto r = runRubble(dir, "run " + scene("packing.toml") +
                                      " --set particles.count=300 --set contact.friction=0 --set walls.0.friction=0 --explain");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "rotation and tangential history no (frictionless)")) << r.out;
    EXPECT_TRUE(contains(r.out, "Leapfrog(translation)")) << r.out;
    EXPECT_FALSE(contains(r.out, "Coulomb history")) << r.out;
}

TEST(CliExplain, FlumeHasTheDemEnginesAndItsWallsButNoMesh) {
    const fs::path dir = freshFolder();
    const auto r = runRubble(dir, "run " + scene("flume.toml") + " --explain --explain-steps 5");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(lineStarting(r.out, "particle forces:"), "ParticlePairContacts")) << r.out;
    EXPECT_TRUE(contains(lineStarting(r.out, "integration:"), "WallContacts")) << r.out;
    EXPECT_EQ(lineStarting(r.out, "element forces:"), "  element forces: (none)") << r.out;
    EXPECT_TRUE(contains(r.out, "FE workspace none; coupling workspace none")) << r.out;
    EXPECT_TRUE(contains(r.out, "cost per step, from a trial of 5 steps")) << r.out;
    EXPECT_TRUE(costed(r.out, "ParticlePairContacts")) << r.out;
}

TEST(CliExplain, BuildingImpactHasEveryStageAndCostsTheCoupling) {
    const fs::path dir = freshFolder();
    const auto r = runRubble(dir, "run " + scene("building_impact.toml") + " --set mesh.element_size=0.3 --set particles.d_min=0.25 "
                                      "--set particles.d_max=0.35 --explain --explain-steps 5");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(lineStarting(r.out, "search:"), "MeshSurfaceSearch")) << r.out;
    EXPECT_TRUE(contains(lineStarting(r.out, "element forces:"), "Hexahedra(part 'building/1'")) << r.out;
    EXPECT_TRUE(contains(lineStarting(r.out, "element forces:"), "Beams(part 'building/rebar")) << r.out;
    EXPECT_TRUE(contains(lineStarting(r.out, "coupling forces:"), "ParticleMeshContacts")) << r.out;
    EXPECT_TRUE(contains(lineStarting(r.out, "constraints:"), "BeamInSolid")) << r.out;
    EXPECT_TRUE(contains(lineStarting(r.out, "erosion:"), "Erosion")) << r.out;
    EXPECT_TRUE(contains(r.out, "FE workspace yes; coupling workspace yes")) << r.out;
    EXPECT_TRUE(contains(r.out, "relaxation:")) << r.out;
    EXPECT_TRUE(costed(r.out, "Hexahedra")) << r.out;
    EXPECT_TRUE(costed(r.out, "ParticleMeshContacts")) << r.out;
}

TEST(CliExplain, CostsOfTheLastRunComeFromItsSummary) {
    const fs::path dir = freshFolder();
    const std::string run_dir = quoted((dir / "run").string());
    const std::string tiny = " --set particles.count=200 --set simulation.end_time=0.01";
    ASSERT_EQ(runRubble(dir, "run " + scene("packing.toml") + tiny + " --quiet --out " + run_dir).exit_code, 0);
    const auto r = runRubble(dir, "run " + scene("packing.toml") + tiny + " --explain --explain-steps 0 --out " + run_dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_FALSE(contains(r.out, "from a trial")) << r.out;
    EXPECT_TRUE(contains(r.out, "cost per step, from the last run in")) << r.out;
    EXPECT_TRUE(costed(r.out, "ParticlePairContacts")) << r.out;
}

}  // namespace
