// Scene files: --set overrides into the TOML tree, and loadScene's validation (unknown keys,
// types, ranges, missing tables, CSV / list / generated particle sources) on small scenes
// written to a per-test temporary folder.
#include "rubble/app/scene_error.hpp"
#include "rubble/app/scene_loader.hpp"
#include "rubble/geometry/box_packing.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

using rubble::test::freshFolder;
using rubble::test::readText;
using rubble::test::writeFile;

namespace {

namespace fs = std::filesystem;
using rubble::Vec3;
using rubble::app::applyOverride;
using rubble::app::loadScene;
using rubble::app::LoadedScene;
using rubble::app::SceneError;

/// The SceneError message of loading `path` with `overrides`; fails the test when it loads.
std::string loadError(const fs::path& path, const std::vector<std::string>& overrides = {}) {
    try {
        loadScene(path, overrides);
    } catch (const SceneError& e) {
        const std::string what = e.what();
        EXPECT_EQ(what.find('\n'), std::string::npos) << "the message should be one line: " << what;
        return what;
    } catch (const std::exception& e) {
        ADD_FAILURE() << "expected a SceneError, got another exception: " << e.what();
        return e.what();
    }
    ADD_FAILURE() << "the scene " << path << " loaded although it should have been refused";
    return "";
}

bool contains(const std::string& text, const std::string& needle) { return text.find(needle) != std::string::npos; }

const std::string kListParticles = R"(
[particles]
source = "list"
positions = [[0.0, 0.0, 0.1], [0.05, 0.0, 0.1]]
radii = [0.01, 0.02]
)";

const std::string kGenerated = R"(
[particles]
source = "generate"
d_min = 0.01
d_max = 0.02
density = 2600.0
young = 1.0e9
poisson = 0.3
)";

// ------------------------------------------------------------------------- applyOverride

TEST(ApplyOverride, ReplacesAScalar) {
    toml::table root = toml::parse("[simulation]\nend_time = 1.0\noutput_interval = 0.01\n");
    applyOverride(root, "simulation.end_time=0.25", "s.toml");
    EXPECT_EQ(root["simulation"]["end_time"].value<double>(), 0.25);
    EXPECT_EQ(root["simulation"]["output_interval"].value<double>(), 0.01);
}

TEST(ApplyOverride, CreatesNestedTables) {
    toml::table root;
    applyOverride(root, "a.b.c=3", "s.toml");
    ASSERT_TRUE(root["a"].is_table());
    ASSERT_TRUE(root["a"]["b"].is_table());
    EXPECT_EQ(root["a"]["b"]["c"].value<std::int64_t>(), 3);
}

TEST(ApplyOverride, IndexesArraysOfTables) {
    toml::table root = toml::parse(R"(
[[walls]]
name = "floor"
friction = 0.5
[[walls]]
name = "side"
friction = 0.5
)");
    applyOverride(root, "walls.0.friction=0.2", "s.toml");
    EXPECT_EQ(root["walls"][0]["friction"].value<double>(), 0.2);
    EXPECT_EQ(root["walls"][1]["friction"].value<double>(), 0.5);
    EXPECT_EQ(root["walls"][0]["name"].value<std::string>(), "floor");
}

TEST(ApplyOverride, ReplacesAnArrayElement) {
    toml::table root = toml::parse("[simulation]\ngravity = [0.0, 0.0, -9.81]\n");
    applyOverride(root, "simulation.gravity.2=-1.62", "s.toml");
    ASSERT_TRUE(root["simulation"]["gravity"].is_array());
    EXPECT_EQ(root["simulation"]["gravity"].as_array()->size(), 3u);
    EXPECT_EQ(root["simulation"]["gravity"][2].value<double>(), -1.62);
    EXPECT_EQ(root["simulation"]["gravity"][0].value<double>(), 0.0);
}

TEST(ApplyOverride, ParsesTheValueAsToml) {
    toml::table root;
    applyOverride(root, "v.integer=7", "s.toml");
    applyOverride(root, "v.float=1e3", "s.toml");
    applyOverride(root, "v.flag=true", "s.toml");
    applyOverride(root, "v.list=[1.0, 2.5, 3]", "s.toml");
    applyOverride(root, "v.quoted=\"hello world\"", "s.toml");
    applyOverride(root, "v.bare=auto", "s.toml");
    applyOverride(root, "v.path=/tmp/a,b.csv", "s.toml");
    ASSERT_TRUE(root["v"]["integer"].is_integer());
    EXPECT_EQ(root["v"]["integer"].value<std::int64_t>(), 7);
    ASSERT_TRUE(root["v"]["float"].is_floating_point());
    EXPECT_EQ(root["v"]["float"].value<double>(), 1000.0);
    ASSERT_TRUE(root["v"]["flag"].is_boolean());
    EXPECT_EQ(root["v"]["flag"].value<bool>(), true);
    ASSERT_TRUE(root["v"]["list"].is_array());
    EXPECT_EQ(root["v"]["list"].as_array()->size(), 3u);
    EXPECT_EQ(root["v"]["list"][1].value<double>(), 2.5);
    ASSERT_TRUE(root["v"]["quoted"].is_string());
    EXPECT_EQ(root["v"]["quoted"].value<std::string>(), "hello world");
    ASSERT_TRUE(root["v"]["bare"].is_string()) << "text that is not TOML is taken as a string";
    EXPECT_EQ(root["v"]["bare"].value<std::string>(), "auto");
    ASSERT_TRUE(root["v"]["path"].is_string());
    EXPECT_EQ(root["v"]["path"].value<std::string>(), "/tmp/a,b.csv");
}

TEST(ApplyOverride, ChangesTheTypeOfAnExistingKey) {
    toml::table root = toml::parse("[particles]\nsource = \"generate\"\ncount = 10\n");
    applyOverride(root, "particles.count=2.5e3", "s.toml");
    ASSERT_TRUE(root["particles"]["count"].is_floating_point());
    EXPECT_EQ(root["particles"]["count"].value<double>(), 2500.0);
}

TEST(ApplyOverride, RefusesBadIndicesAndPaths) {
    const toml::table original = toml::parse(R"(
[simulation]
gravity = [0.0, 0.0, -9.81]
end_time = 1.0
[[walls]]
name = "floor"
)");
    const auto refused = [&](const std::string& assignment, const std::string& key_in_message) {
        toml::table root = original;
        try {
            applyOverride(root, assignment, "scenes/s.toml");
            ADD_FAILURE() << assignment << " was accepted";
        } catch (const SceneError& e) {
            EXPECT_TRUE(contains(e.what(), "scenes/s.toml")) << e.what();
            EXPECT_TRUE(contains(e.what(), key_in_message)) << e.what();
        }
    };
    refused("walls.1.friction=0.2", "walls.1.friction");   // past the end of [[walls]]
    refused("walls.x.friction=0.2", "walls.x.friction");   // not an index
    refused("simulation.gravity.3=1.0", "simulation.gravity.3");
    refused("simulation.gravity.x=1.0", "simulation.gravity.x");
    refused("simulation.end_time.x=1.0", "simulation.end_time.x");  // a number is not a table
    refused("simulation..end_time=1.0", "simulation..end_time");
    refused("simulation.end_time", "simulation.end_time");           // no '='
    refused("=3", "=3");
}

// ---------------------------------------------------------------------- loadScene: refusals

TEST(LoadScene, RefusesAnUnknownKeyNamingItsFullPath) {
    const fs::path dir = freshFolder();
    const fs::path scene = writeFile(dir / "typo.toml", "[simulation]\nendtime = 2.0\n" + kListParticles);
    const std::string msg = loadError(scene);
    EXPECT_TRUE(contains(msg, "simulation.endtime")) << msg;
    EXPECT_TRUE(contains(msg, scene.string())) << msg;
    EXPECT_TRUE(contains(msg, "unknown key")) << msg;
}

TEST(LoadScene, RefusesAnUnknownKeyGivenByOverride) {
    const fs::path dir = freshFolder();
    const fs::path scene = writeFile(dir / "ok.toml", kListParticles);
    ASSERT_NO_THROW(loadScene(scene, {}));
    const std::string msg = loadError(scene, {"particles.colour=1"});
    EXPECT_TRUE(contains(msg, "particles.colour")) << msg;
}

TEST(LoadScene, RefusesAWrongType) {
    const fs::path dir = freshFolder();
    const fs::path a = writeFile(dir / "a.toml", "[simulation]\nend_time = \"long\"\n" + kListParticles);
    std::string msg = loadError(a);
    EXPECT_TRUE(contains(msg, "simulation.end_time")) << msg;
    EXPECT_TRUE(contains(msg, "\"long\"")) << msg;
    const fs::path b = writeFile(dir / "b.toml", "[simulation]\ngravity = [0.0, -9.81]\n" + kListParticles);
    msg = loadError(b);
    EXPECT_TRUE(contains(msg, "simulation.gravity")) << msg;
    const fs::path c = writeFile(dir / "c.toml", kGenerated + "count = 12.5\n");
    msg = loadError(c);
    EXPECT_TRUE(contains(msg, "particles.count")) << msg;
    EXPECT_TRUE(contains(msg, "12.5")) << msg;
    const fs::path d = writeFile(dir / "d.toml", "simulation = 3\n" + kListParticles);
    msg = loadError(d);
    EXPECT_TRUE(contains(msg, "simulation")) << msg;
}

struct OutOfRange {
    const char* key;
    const char* value;
};

TEST(LoadScene, RefusesOutOfRangeValuesNamingKeyAndValue) {
    const fs::path dir = freshFolder();
    const fs::path scene = writeFile(dir / "gen.toml", kGenerated + "count = 20\n");
    const OutOfRange cases[] = {{"particles.poisson", "0.5"},       {"particles.young", "0"},
                                {"particles.d_min", "-0.01"},        {"particles.d_max", "0.005"},
                                {"particles.solid_fraction", "0.9"}, {"particles.density", "-1"},
                                {"simulation.end_time", "0"},        {"simulation.dt_safety", "1.5"}};
    for (const auto& c : cases) {
        const std::string msg = loadError(scene, {std::string(c.key) + "=" + c.value});
        EXPECT_TRUE(contains(msg, c.key)) << c.key << ": " << msg;
        EXPECT_TRUE(contains(msg, std::string("= ") + c.value)) << c.key << ": " << msg;
        EXPECT_TRUE(contains(msg, scene.string())) << c.key << ": " << msg;
    }
}

TEST(LoadScene, RefusesAMissingParticlesTable) {
    const fs::path dir = freshFolder();
    const fs::path scene = writeFile(dir / "empty.toml", "[simulation]\nend_time = 0.1\n");
    const std::string msg = loadError(scene);
    EXPECT_TRUE(contains(msg, "particles")) << msg;
    EXPECT_TRUE(contains(msg, scene.string())) << msg;
}

TEST(LoadScene, RefusesAMissingFileAndATomlSyntaxError) {
    const fs::path dir = freshFolder();
    std::string msg = loadError(dir / "absent.toml");
    EXPECT_TRUE(contains(msg, (dir / "absent.toml").string())) << msg;
    const fs::path bad = writeFile(dir / "bad.toml", "[simulation\nend_time = 1\n");
    msg = loadError(bad);
    EXPECT_TRUE(contains(msg, bad.string())) << msg;
}

// --------------------------------------------------------------------- loadScene: sources

TEST(LoadScene, ReadsParticlesFromACsvFile) {
    const fs::path dir = freshFolder();
    const fs::path csv = writeFile(dir / "p.csv",
                                   "id,x,y,z,r,vx,vy,vz\n"
                                   "0,0.1,0.2,0.3,0.01,1.0,0.0,-0.5\n"
                                   "1,-0.1,0.25,0.05,0.02,0.0,2.0,0.0\n"
                                   "2,0.0,0.0,0.5,0.015,0.0,0.0,0.0\n");
    const fs::path scene = writeFile(dir / "csv.toml", "[particles]\nsource = \"file\"\nfile = \"" + csv.string() +
                                                           "\"\ndensity = 2000.0\n");
    const LoadedScene s = loadScene(scene, {});
    const auto& p = s.scene.particles;
    ASSERT_EQ(p.size(), 3u);
    EXPECT_EQ(p.x[0], Vec3(0.1, 0.2, 0.3));
    EXPECT_EQ(p.x[1], Vec3(-0.1, 0.25, 0.05));
    EXPECT_EQ(p.x[2], Vec3(0.0, 0.0, 0.5));
    EXPECT_EQ(p.r[1], 0.02);
    EXPECT_EQ(p.r[2], 0.015);
    EXPECT_EQ(p.v[0], Vec3(1.0, 0.0, -0.5));
    EXPECT_EQ(p.v[1], Vec3(0.0, 2.0, 0.0));
    EXPECT_EQ(p.id[2], 2u);
    EXPECT_NEAR(p.m[1], 2000.0 * 4.0 / 3.0 * M_PI * std::pow(0.02, 3), 1e-15);
}

TEST(LoadScene, RefusesACsvWithANonNumericCellNamingTheLine) {
    const fs::path dir = freshFolder();
    const fs::path csv = writeFile(dir / "p.csv",
                                   "id,x,y,z,r,vx,vy,vz\n"
                                   "0,0.1,0.2,0.3,0.01,0,0,0\n"
                                   "1,0.2,abc,0.3,0.01,0,0,0\n");
    const fs::path scene = writeFile(dir / "csv.toml", "[particles]\nsource = \"file\"\nfile = \"" + csv.string() + "\"\n");
    const std::string msg = loadError(scene);
    EXPECT_TRUE(contains(msg, "particles.file")) << msg;
    EXPECT_TRUE(contains(msg, "line 3")) << msg;
    EXPECT_TRUE(contains(msg, "abc")) << msg;
}

TEST(LoadScene, RefusesACsvWithAnEmptyCellNamingTheLine) {
    const fs::path dir = freshFolder();
    const fs::path csv = writeFile(dir / "p.csv",
                                   "id,x,y,z,r,vx,vy,vz\n"
                                   "0,0.1,0.2,0.3,0.01,0,0,0\n"
                                   "1,0.2,0.2,0.3,0.01,0,0,0\n"
                                   "2,0.4,,0.3,0.01,0,0,0\n");
    const fs::path scene = writeFile(dir / "csv.toml", "[particles]\nsource = \"file\"\nfile = \"" + csv.string() + "\"\n");
    const std::string msg = loadError(scene);
    EXPECT_TRUE(contains(msg, "line 4")) << msg;
}

TEST(LoadScene, RefusesACsvCellWithTrailingTextNamingTheLine) {
    // "0.02m" is not a number: a unit suffix must not be silently dropped.
    const fs::path dir = freshFolder();
    const fs::path csv = writeFile(dir / "p.csv",
                                   "id,x,y,z,r,vx,vy,vz\n"
                                   "0,0.1,0.2,0.3,0.02m,0,0,0\n");
    const fs::path scene = writeFile(dir / "csv.toml", "[particles]\nsource = \"file\"\nfile = \"" + csv.string() + "\"\n");
    const std::string msg = loadError(scene);
    EXPECT_TRUE(contains(msg, "line 2")) << msg;
}

TEST(LoadScene, RefusesACsvWithANonFinitePositionNamingTheLine) {
    const fs::path dir = freshFolder();
    const fs::path csv = writeFile(dir / "p.csv",
                                   "id,x,y,z,r,vx,vy,vz\n"
                                   "0,0.1,0.2,0.3,0.01,0,0,0\n"
                                   "1,nan,0.2,0.3,0.01,0,0,0\n");
    const fs::path scene = writeFile(dir / "csv.toml", "[particles]\nsource = \"file\"\nfile = \"" + csv.string() + "\"\n");
    const std::string msg = loadError(scene);
    EXPECT_TRUE(contains(msg, "line 3")) << msg;
}

TEST(LoadScene, RefusesACsvRowWithMissingColumnsNamingTheLine) {
    const fs::path dir = freshFolder();
    const fs::path csv = writeFile(dir / "p.csv",
                                   "id,x,y,z,r,vx,vy,vz\n"
                                   "0,0.1,0.2,0.3,0.01,0,0,0\n"
                                   "1,0.1,0.2,0.3,0.01\n");
    const fs::path scene = writeFile(dir / "csv.toml", "[particles]\nsource = \"file\"\nfile = \"" + csv.string() + "\"\n");
    const std::string msg = loadError(scene);
    EXPECT_TRUE(contains(msg, "line 3")) << msg;
}

TEST(LoadScene, ReadsAListSource) {
    const fs::path dir = freshFolder();
    const fs::path scene = writeFile(dir / "list.toml", R"(
[particles]
source = "list"
density = 3000.0
positions = [[0.0, 0.0, 0.1], [0.05, 0.0, 0.1], [0.0, 0.07, 0.2]]
radii = [0.01, 0.02, 0.015]
velocities = [[1.0, 0.0, 0.0], [0.0, -2.0, 0.5], [0.0, 0.0, 0.0]]
)");
    const LoadedScene s = loadScene(scene, {});
    const auto& p = s.scene.particles;
    ASSERT_EQ(p.size(), 3u);
    EXPECT_EQ(p.x[1], Vec3(0.05, 0.0, 0.1));
    EXPECT_EQ(p.x[2], Vec3(0.0, 0.07, 0.2));
    EXPECT_EQ(p.r[0], 0.01);
    EXPECT_EQ(p.r[2], 0.015);
    EXPECT_EQ(p.v[1], Vec3(0.0, -2.0, 0.5));
    EXPECT_NEAR(p.m[0], 3000.0 * 4.0 / 3.0 * M_PI * 1e-6, 1e-15);
    EXPECT_EQ(s.generated_solid_fraction, 0.0) << "a list source generates nothing";
}

TEST(LoadScene, RefusesAListWithMismatchedRadii) {
    const fs::path dir = freshFolder();
    const fs::path scene = writeFile(dir / "list.toml", R"(
[particles]
source = "list"
positions = [[0.0, 0.0, 0.1], [0.05, 0.0, 0.1]]
radii = [0.01]
)");
    EXPECT_TRUE(contains(loadError(scene), "particles.radii"));
}

TEST(LoadScene, AppliesOverridesAndKeepsThemInTheResolvedTable) {
    const fs::path dir = freshFolder();
    const fs::path scene = writeFile(dir / "list.toml", "[simulation]\nend_time = 1.0\n" + kListParticles);
    const LoadedScene s = loadScene(scene, {"simulation.end_time=0.125", "particles.radii.1=0.03"});
    EXPECT_EQ(s.scene.settings.end_time, 0.125);
    EXPECT_EQ(s.scene.particles.r[1], 0.03);
    EXPECT_EQ(s.resolved["simulation"]["end_time"].value<double>(), 0.125);
    EXPECT_EQ(s.resolved["particles"]["radii"][1].value<double>(), 0.03);
}

// ------------------------------------------------------------------ loadScene: generation

void expectInsideAndNonOverlapping(const rubble::Particles& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    for (std::size_t i = 0; i < p.size(); ++i) {
        for (int k = 0; k < 3; ++k) {
            EXPECT_GE(p.x[i][k] - p.r[i], lo[k]) << "sphere " << i << " leaves the region on axis " << k;
            EXPECT_LE(p.x[i][k] + p.r[i], hi[k]) << "sphere " << i << " leaves the region on axis " << k;
        }
        for (std::size_t j = i + 1; j < p.size(); ++j)
            EXPECT_GE((p.x[i] - p.x[j]).norm(), p.r[i] + p.r[j]) << "spheres " << i << " and " << j << " overlap";
    }
}

TEST(LoadScene, GeneratedCountIsRespectedInsideTheRegion) {
    const fs::path dir = freshFolder();
    const fs::path scene = writeFile(dir / "gen.toml", kGenerated + R"(
count = 300
region = "box"
region_min = [-0.1, 0.0, 0.0]
region_max = [0.1, 0.2, 0.2]
seed = 5
)");
    const LoadedScene s = loadScene(scene, {});
    const auto& p = s.scene.particles;
    ASSERT_EQ(p.size(), 300u);
    expectInsideAndNonOverlapping(p, Eigen::Vector3d(-0.1, 0.0, 0.0), Eigen::Vector3d(0.1, 0.2, 0.2));
    for (double r : p.r) {
        EXPECT_GE(2.0 * r, 0.01);
        EXPECT_LE(2.0 * r, 0.02);
    }
    double volume = 0.0;
    for (double r : p.r) volume += 4.0 / 3.0 * M_PI * r * r * r;
    EXPECT_NEAR(s.generated_solid_fraction, volume / (0.2 * 0.2 * 0.2), 1e-12);
    EXPECT_NEAR(s.generated_bulk_density, s.generated_solid_fraction * 2600.0, 1e-9);
}

TEST(LoadScene, GeneratedAutoRegionHoldsTheCount) {
    const fs::path dir = freshFolder();
    const fs::path scene = writeFile(dir / "gen.toml", kGenerated + R"(
count = 250
region = "auto"
aspect = 2.0
solid_fraction = 0.25
region_min = [1.0, -1.0, 0.5]
)");
    const LoadedScene s = loadScene(scene, {});
    ASSERT_EQ(s.scene.particles.size(), 250u);
    const Eigen::Vector3d lo(1.0, -1.0, 0.5);
    const Eigen::Vector3d size = rubble::geometry::autoRegionSize(250, 0.01, 0.02, 0.25, 2.0);
    expectInsideAndNonOverlapping(s.scene.particles, lo, lo + size);
    EXPECT_GT(s.generated_solid_fraction, 0.0);
}

TEST(LoadScene, GeneratedFillReachesTheRequestedSolidFraction) {
    const fs::path dir = freshFolder();
    const fs::path scene = writeFile(dir / "gen.toml", kGenerated + R"(
region = "box"
region_min = [-0.1, 0.0, 0.0]
region_max = [0.1, 0.2, 0.15]
solid_fraction = 0.3
seed = 3
)");
    const LoadedScene s = loadScene(scene, {});
    const auto& p = s.scene.particles;
    ASSERT_GT(p.size(), 0u);
    double volume = 0.0;
    for (double r : p.r) volume += 4.0 / 3.0 * M_PI * r * r * r;
    const double box = 0.2 * 0.2 * 0.15;
    EXPECT_NEAR(s.generated_solid_fraction, volume / box, 1e-12) << "the reported fraction is the achieved one";
    EXPECT_NEAR(s.generated_solid_fraction, 0.3, 0.02 * 0.3);
    expectInsideAndNonOverlapping(p, Eigen::Vector3d(-0.1, 0.0, 0.0), Eigen::Vector3d(0.1, 0.2, 0.15));
}

TEST(LoadScene, GeneratedPositionsDependOnlyOnTheSeed) {
    const fs::path dir = freshFolder();
    const fs::path scene = writeFile(dir / "gen.toml", kGenerated + R"(
count = 200
region = "box"
region_min = [0.0, 0.0, 0.0]
region_max = [0.15, 0.15, 0.15]
)");
    const LoadedScene a = loadScene(scene, {"particles.seed=11"});
    const LoadedScene b = loadScene(scene, {"particles.seed=11"});
    const LoadedScene c = loadScene(scene, {"particles.seed=12"});
    ASSERT_EQ(a.scene.particles.size(), 200u);
    ASSERT_EQ(c.scene.particles.size(), 200u);
    EXPECT_EQ(a.scene.particles.x, b.scene.particles.x);
    EXPECT_EQ(a.scene.particles.r, b.scene.particles.r);
    EXPECT_NE(a.scene.particles.x, c.scene.particles.x);
}

TEST(LoadScene, RefusesAnImpossibleFillNamingTheSolidFraction) {
    const fs::path dir = freshFolder();
    const fs::path scene = writeFile(dir / "gen.toml", kGenerated + R"(
region = "box"
region_min = [0.0, 0.0, 0.0]
region_max = [0.06, 0.06, 0.06]
solid_fraction = 0.58
)");
    const std::string msg = loadError(scene);
    EXPECT_TRUE(contains(msg, "particles.solid_fraction")) << msg;
    EXPECT_TRUE(contains(msg, "solid fraction")) << msg;
}

TEST(LoadScene, BoxWallFitsTheGeneratedRegion) {
    const fs::path dir = freshFolder();
    const fs::path scene = writeFile(dir / "gen.toml", kGenerated + R"(
count = 50
region = "box"
region_min = [0.0, 0.0, 0.0]
region_max = [0.1, 0.1, 0.2]

[[walls]]
name = "container"
type = "box"
fit_particles = true
open_top = true
friction = 0.4
)");
    const LoadedScene s = loadScene(scene, {});
    ASSERT_EQ(s.scene.walls.size(), 1u);
    EXPECT_EQ(s.scene.walls.walls[0].name, "container");
    EXPECT_EQ(s.scene.walls.walls[0].box_min, Vec3(0.0, 0.0, 0.0));
    EXPECT_EQ(s.scene.walls.walls[0].box_max, Vec3(0.1, 0.1, 0.2));
    EXPECT_EQ(s.scene.walls.primitives.size(), 5u);
    const std::string msg = loadError(scene, {"walls.0.frictoin=0.2"});
    EXPECT_TRUE(contains(msg, "walls.0.frictoin")) << msg;
}

}  // namespace
