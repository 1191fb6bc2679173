// `rubble mesh`: the study's building to mesh.h5 + mesh.xdmf + mesh_summary.json (DESIGN.md
// contract keys), read back by the mesh reader; bad building input exits 2 naming the key; a scene
// with a [building] table runs the same model in the FE engine.
#include "cli/cli_support.hpp"
#include "rubble/engine/io/mesh_file.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>

using rubble::test::contains;
using rubble::test::expectRefused;
using rubble::test::freshFolder;
using rubble::test::quoted;
using rubble::test::readText;
using rubble::test::runRubble;
namespace fs = std::filesystem;

namespace {
// PAPER.md §8 building, hand-summed: foundation 6.4 x 3.15 x 0.4; 6 columns 0.3^2 x 5.9; per storey
// beams 2 x 2 x 2.75 + 3 x 2.55 (x 0.3 x 0.4), slabs 2 x 2.75 x 2.55 x 0.1, walls 2 x 2.55 + 4 x 2.75
// (x 2.55 x 0.2).
constexpr double kConcreteVolume = 8.064 + 3.186 + 2 * 2.238 + 2 * 1.4025 + 2 * 8.211;
}  // namespace

TEST(CliMesh, WritesTheMeshFilesAndTheSummaryContract) {
    const fs::path dir = freshFolder();
    const auto r = runRubble(dir, "mesh --set mesh.element_size=0.2 --out " + quoted((dir / "m").string()));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "min scaled Jacobian")) << r.out;
    const auto j = nlohmann::json::parse(readText(dir / "m" / "mesh_summary.json"));
    for (const char* key : {"nodes", "elements", "elements_by_component", "beams", "rebar_length_by_component",
                            "concrete_volume", "min_scaled_jacobian", "max_aspect_ratio"})
        EXPECT_TRUE(j.contains(key)) << key;
    std::size_t by_component = 0;
    for (const char* c : {"wall", "column", "beam", "slab", "foundation"}) by_component += j["elements_by_component"][c].get<std::size_t>();
    EXPECT_EQ(by_component, j["elements"].get<std::size_t>());
    EXPECT_NEAR(j["concrete_volume"].get<double>(), kConcreteVolume, 1e-9 * kConcreteVolume);
    EXPECT_DOUBLE_EQ(j["min_scaled_jacobian"].get<double>(), 1.0);

    const rubble::io::MeshData mesh = rubble::io::readMeshFile(dir / "m" / "mesh.h5");
    EXPECT_EQ(mesh.hexahedra.size(), j["elements"].get<std::size_t>());
    EXPECT_EQ(mesh.beams.size(), j["beams"].get<std::size_t>());
    EXPECT_EQ(mesh.nodes.size(), j["nodes"].get<std::size_t>());
    EXPECT_EQ(mesh.beam_host.size(), mesh.beams.size());
    EXPECT_EQ(mesh.node_fixed.size(), mesh.nodes.size());
    std::size_t sets = 0;
    for (const auto& set : mesh.node_sets) {
        EXPECT_FALSE(set.nodes.empty()) << set.name;
        sets += set.name == "line_A" || set.name == "line_B" || set.name == "line_C" || set.name == "wall_foot" ||
                set.name == "column_foot";
    }
    EXPECT_EQ(sets, 5u);
    EXPECT_TRUE(fs::exists(dir / "m" / "mesh.png"));
    const std::string xdmf = readText(dir / "m" / "mesh.xdmf");
    EXPECT_TRUE(contains(xdmf, "Polyvertex") && contains(xdmf, "Hexahedron") && contains(xdmf, "Polyline"));
}

TEST(CliMesh, AnOpeningRemovesItsVolume) {
    const fs::path dir = freshFolder();
    const auto r = runRubble(dir, "mesh --quiet --no-plots --set mesh.element_size=0.2 --set "
                                  "'building.openings=[{wall=\"front\", storey=1, bay=0, offset=0.7, sill=0.8, width=1.1, height=1.3}]' "
                                  "--out " + quoted((dir / "m").string()));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(r.out.empty());
    EXPECT_FALSE(fs::exists(dir / "m" / "mesh.png"));
    const auto j = nlohmann::json::parse(readText(dir / "m" / "mesh_summary.json"));
    EXPECT_NEAR(j["concrete_volume"].get<double>(), kConcreteVolume - 1.1 * 1.3 * 0.2, 1e-9 * kConcreteVolume);
}

TEST(CliMesh, BadBuildingInputExitsTwoNamingTheKey) {
    const fs::path dir = freshFolder();
    const std::string out = " --out " + quoted((dir / "m").string());
    expectRefused(runRubble(dir, "mesh --set building.wall_thickness=3.5" + out), {"building.wall_thickness", "3.5"});
    expectRefused(runRubble(dir, "mesh --set mesh.element_size=-0.1" + out), {"mesh.element_size"});
    expectRefused(runRubble(dir, "mesh --set building.colour=2" + out), {"building.colour", "unknown key"});
    expectRefused(runRubble(dir, "mesh --set simulation.end_time=2" + out), {"simulation.end_time"});
    expectRefused(runRubble(dir, "mesh --set 'building.openings=[{wall=\"left\", width=3.0}]'" + out),
                  {"building.openings.0.width", "outside"});
    expectRefused(runRubble(dir, "mesh --set 'building.openings=[{wall=\"left\", offset=0.2, width=1.0},"
                                 "{wall=\"left\", offset=0.8, width=1.0}]'" + out),
                  {"building.openings.1", "overlaps"});
    expectRefused(runRubble(dir, "mesh --set 'building.openings=[{wall=\"roof\"}]'" + out), {"building.openings.0.wall"});
    EXPECT_FALSE(fs::exists(dir / "m" / "mesh.h5"));
}

TEST(CliMesh, BuildingSceneRunsTheParametricModelWithTheFoundationFixed) {
    const fs::path dir = freshFolder();
    const std::string scene = std::string(RUBBLE_SOURCE_DIR) + "/scenes/building_gravity.toml";
    // at 0.1 m (the scene's 0.2 m halved): rebar ties 6 m from the origin in 0.1 m cells
    const auto r = runRubble(dir, "run " + quoted(scene) + " --quiet --set simulation.end_time=0.001 --set mesh.element_size=0.1 --out " +
                                      quoted((dir / "run").string()));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(readText(dir / "run" / "summary.json"));
    EXPECT_TRUE(j["stable"].get<bool>());
    const auto m = runRubble(dir, "mesh --quiet --no-plots --set mesh.element_size=0.1 --out " + quoted((dir / "m").string()));
    ASSERT_EQ(m.exit_code, 0) << m.err;
    const auto mesh = nlohmann::json::parse(readText(dir / "m" / "mesh_summary.json"));
    EXPECT_EQ(j["elements"].get<std::size_t>(), mesh["elements"].get<std::size_t>());
    EXPECT_EQ(j["beams"].get<std::size_t>(), mesh["beams"].get<std::size_t>());
    // under gravity the roof settles downwards, the fixed foundation does not move
    EXPECT_LT(j["monitors"]["roof_rear"]["displacement"][2].get<double>(), 0.0);
}
