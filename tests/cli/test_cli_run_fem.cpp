// `rubble run` on the finite-element scenes: the run directory holds the FE summary keys, the mesh
// in fields.xdmf and the monitors in timeseries.h5; bad FE input exits 2 naming the key.
#include "cli/cli_support.hpp"
#include "rubble/engine/io/mesh_file.hpp"
#include "rubble/geometry/hex_block.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

using rubble::test::contains;
using rubble::test::expectRefused;
using rubble::test::freshFolder;
using rubble::test::quoted;
using rubble::test::readText;
using rubble::test::runRubble;
using rubble::test::writeFile;
namespace fs = std::filesystem;

namespace {
const std::string kWaveBar = std::string(RUBBLE_SOURCE_DIR) + "/scenes/wave_bar.toml";
const std::string kRebar = std::string(RUBBLE_SOURCE_DIR) + "/scenes/rebar_block.toml";
}  // namespace

TEST(CliRunFem, WaveBarWritesTheFiniteElementSummaryFieldsAndMonitors) {
    const fs::path dir = freshFolder();
    const auto r = runRubble(dir, "run " + quoted(kWaveBar) + " --quiet --out " + quoted((dir / "run").string()));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(readText(dir / "run" / "summary.json"));
    EXPECT_TRUE(j["stable"].get<bool>());
    EXPECT_EQ(j["elements"].get<int>(), 200);
    EXPECT_EQ(j["particles"].get<int>(), 0);
    EXPECT_GT(j["element_steps_per_second"].get<double>(), 0.0);
    EXPECT_LT(j["energy"]["max_balance_error"].get<double>(), 0.01);
    EXPECT_EQ(j["fem"]["nodes"].get<int>(), 804);
    // Behind the front the bar moves at the driven end's 1 m/s.
    EXPECT_NEAR(j["monitors"]["quarter"]["velocity"][0].get<double>(), 1.0, 0.05);
    const std::string xdmf = readText(dir / "run" / "fields.xdmf");
    EXPECT_TRUE(contains(xdmf, "TopologyType=\"Hexahedron\"")) << xdmf.substr(0, 400);
    EXPECT_TRUE(fs::exists(dir / "run" / "timeseries.h5"));
}

TEST(CliRunFem, EmbeddedRebarSceneRunsWithTheTieInItsPipeline) {
    const fs::path dir = freshFolder();
    const auto r = runRubble(dir, "run " + quoted(kRebar) + " --quiet --out " + quoted((dir / "run").string()));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(readText(dir / "run" / "summary.json"));
    EXPECT_TRUE(j["stable"].get<bool>());
    EXPECT_EQ(j["beams"].get<int>(), 10);
    bool tie = false;
    for (const auto& e : j["pipeline"]) tie = tie || contains(e.get<std::string>(), "BeamInSolid");
    EXPECT_TRUE(tie) << j["pipeline"].dump();
    EXPECT_TRUE(contains(readText(dir / "run" / "fields.xdmf"), "Polyline"));
}

TEST(CliRunFem, PlasticKinematicMaterialDefaultsToThePapersRebar) {
    // PAPER.md Table 3: a "plastic_kinematic" material that gives no density, E or nu is the rebar
    // steel (7850 kg/m^3, 200 GPa, 0.3), not the concrete-like defaults of "elastic".
    const fs::path dir = freshFolder();
    const std::string gravity = std::string(RUBBLE_SOURCE_DIR) + "/scenes/building_gravity.toml";
    const auto r = runRubble(dir, "run " + quoted(gravity) + " --keys");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "fem.materials.1.type = \"plastic_kinematic\"")) << r.out;
    EXPECT_TRUE(contains(r.out, "fem.materials.1.density = 7850\n")) << r.out;
    EXPECT_TRUE(contains(r.out, "fem.materials.1.young = 2e+11\n")) << r.out;
    EXPECT_TRUE(contains(r.out, "fem.materials.1.poisson = 0.3\n")) << r.out;
}

TEST(CliRunFem, StepAboveTheElementsCriticalStepExitsTwoWithTheValue) {
    const fs::path dir = freshFolder();
    const auto r = runRubble(dir, "run " + quoted(kWaveBar) + " --set simulation.dt=1e-5 --quiet --out " + quoted((dir / "run").string()));
    expectRefused(r, {"simulation.dt", "critical step", "hexahedron"});
}

TEST(CliRunFem, BadFiniteElementInputExitsTwoNamingTheKey) {
    const fs::path dir = freshFolder();
    const std::string out = " --quiet --out " + quoted((dir / "run").string());
    expectRefused(runRubble(dir, "run " + quoted(kWaveBar) + " --set fem.blocks.0.material=\"granite\"" + out),
                  {"fem.blocks.0.material", "granite"});
    expectRefused(runRubble(dir, "run " + quoted(kWaveBar) + " --set fem.blocks.0.cells=[0,1,1]" + out), {"fem.blocks.0.cells"});
    expectRefused(runRubble(dir, "run " + quoted(kWaveBar) + " --set fem.boundary.0.fix=\"xw\"" + out), {"fem.boundary.0.fix"});
    expectRefused(runRubble(dir, "run " + quoted(kWaveBar) + " --set fem.materials.0.poisson=0.5" + out), {"fem.materials.0.poisson"});
    expectRefused(runRubble(dir, "run " + quoted(kWaveBar) + " --set fem.blocks.0.full_integration_damage=1.5" + out),
                  {"fem.blocks.0.full_integration_damage"});
    expectRefused(runRubble(dir, "run " + quoted(kWaveBar) + " --set fem.blocks.0.full_integration_damage=0.1 --set fem.blocks.0.thickness_points=2" + out),
                  {"fem.blocks.0.full_integration_damage", "thickness_points = 2"});
    expectRefused(runRubble(dir, "run " + quoted(kRebar) + " --set fem.beam_lines.0.from=[0,0.1,0.5]" + out), {"fem.beam_lines"});
    // The block in CSCM concrete: a bar of concrete is refused, as is an f'c outside the fits.
    std::string cscm = readText(kRebar);
    const std::string elastic = "type = \"elastic\"\ndensity = 2400.0\nyoung = 30e9\npoisson = 0.2";
    ASSERT_NE(cscm.find(elastic), std::string::npos);
    cscm.replace(cscm.find(elastic), elastic.size(), "type = \"cscm\"\ndensity = 2400.0\nfc = 28e6");
    writeFile(dir / "cscm.toml", cscm);
    const std::string scene = quoted((dir / "cscm.toml").string());
    expectRefused(runRubble(dir, "run " + scene + " --set fem.beam_lines.0.material=\"concrete\"" + out),
                  {"fem.beam_lines.0.material", "solid-only"});
    expectRefused(runRubble(dir, "run " + scene + " --set fem.materials.0.fc=70e6" + out), {"fem.materials.0.fc", "7e+07", "[2e7, 5.8e7] Pa"});
    // SI like every key: f'c in Pa and the aggregate size in m; the old MPa and mm are refused with the new spelling.
    expectRefused(runRubble(dir, "run " + scene + " --set fem.materials.0.fc=28" + out),
                  {"fem.materials.0.fc = 28", "fc is in Pa", "fc = 28e6"});
    expectRefused(runRubble(dir, "run " + scene + " --set fem.materials.0.aggregate_size=19" + out),
                  {"fem.materials.0.aggregate_size = 19", "in m", "aggregate_size = 0.019"});
    expectRefused(runRubble(dir, "run " + scene + " --set fem.materials.0.pre_damage=1" + out), {"fem.materials.0.pre_damage"});
    expectRefused(runRubble(dir, "run " + scene + " --set fem.materials.0.recov=5" + out), {"RECOV", "[10, 11]"});
}

TEST(CliRunFem, MeshFromAnHdf5FileRunsLikeTheSameMeshFromBlocks) {
    // scenes/rebar_block.toml's block and bar, written to mesh.h5 and read back through [[fem.meshes]]:
    // the same nodes and elements in the same order, so the same final state bit for bit.
    const fs::path dir = freshFolder();
    rubble::io::MeshData mesh;
    const auto block = rubble::geometry::hexBlock(Eigen::Vector3d::Zero(), Eigen::Vector3d(1.0, 0.2, 0.2), {10, 2, 2});
    mesh.nodes = block.nodes;
    mesh.hexahedra = block.hexahedra;
    const auto first = static_cast<std::uint32_t>(mesh.nodes.size());
    for (int k = 0; k <= 10; ++k) mesh.nodes.emplace_back(k / 10.0, 0.1, 0.1);  // as [[fem.beam_lines]] places them
    for (std::uint32_t k = 0; k < 10; ++k) {
        mesh.beams.push_back({first + k, first + k + 1});
        mesh.beam_diameter.push_back(0.025);
    }
    rubble::io::writeMeshFile(dir / "mesh.h5", mesh);
    std::string scene = readText(kRebar);
    const auto cut = [&](const std::string& from, const std::string& to) {
        const auto a = scene.find(from), b = scene.find(to, a);
        scene.erase(a, b - a);
    };
    cut("[[fem.blocks]]", "[[fem.boundary]]");
    scene += "\n[[fem.meshes]]\nfile = \"mesh.h5\"\nmaterial = \"concrete\"\nbeam_material = \"steel\"\n";
    writeFile(dir / "from_file.toml", scene);
    const auto a = runRubble(dir, "run " + quoted((dir / "from_file.toml").string()) + " --quiet --out " + quoted((dir / "a").string()));
    ASSERT_EQ(a.exit_code, 0) << a.err;
    const auto b = runRubble(dir, "run " + quoted(kRebar) + " --quiet --out " + quoted((dir / "b").string()));
    ASSERT_EQ(b.exit_code, 0) << b.err;
    const auto ja = nlohmann::json::parse(readText(dir / "a" / "summary.json"));
    const auto jb = nlohmann::json::parse(readText(dir / "b" / "summary.json"));
    EXPECT_EQ(ja["elements"], jb["elements"]);
    EXPECT_EQ(ja["beams"], jb["beams"]);
    EXPECT_EQ(ja["state_digest"], jb["state_digest"]);
    // A file that is not a mesh is refused naming the key and the file.
    writeFile(dir / "bad.h5", "not hdf5");
    const std::string bad = std::regex_replace(scene, std::regex("mesh\\.h5"), "bad.h5");
    writeFile(dir / "bad.toml", bad);
    expectRefused(runRubble(dir, "run " + quoted((dir / "bad.toml").string()) + " --quiet --out " + quoted((dir / "c").string())),
                  {"fem.meshes.0.file", "bad.h5"});
}
