// `rubble run` and the fields extras of [output] (particle_forces, contact_network, wall_meshes,
// eroded_elements): each dataset only when asked, with the shapes and values of a scene whose forces
// are known (three spheres in a row pressed together, one apart, in a closed box above a ground
// plane), and the keys refused where they have nothing to show.
#include "cli/cli_support.hpp"
#include "hdf5_support.hpp"

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

using rubble::test::datasetShape;
using rubble::test::freshFolder;
using rubble::test::hasDataset;
using rubble::test::readSeries;
using rubble::test::readText;
using rubble::test::writeFile;

namespace {

namespace fs = std::filesystem;
using rubble::test::contains;
using rubble::test::expectRefused;
using rubble::test::quoted;
using rubble::test::runRubble;

constexpr double kKn = 1.0e5, kRadius = 0.01, kOverlap = 2.0e-4;
constexpr int kParticles = 4;

/// Spheres 0-1-2 in a row along x, each pair overlapping by kOverlap, sphere 3 apart; no gravity,
/// an absolute normal stiffness kKn and no damping, so a pair pushes with kKn x its overlap. The
/// run ends (2e-4 s) before the pairs fly apart (about 3.7e-4 s, a quarter period of the contact).
std::string rowScene(const std::string& output, bool walls = true) {
    const double step = 2 * kRadius - kOverlap;
    std::string scene = R"(name = "row"
[simulation]
end_time = 2e-4
output_interval = 5e-5
gravity = [0.0, 0.0, 0.0]
[output]
fields_interval = 1e-4
)" + output + R"(
[particles]
source = "list"
positions = [[0.05, 0.05, 0.05], [)" + std::to_string(0.05 + step) + R"(, 0.05, 0.05], [)" +
                        std::to_string(0.05 + 2 * step) + R"(, 0.05, 0.05], [0.05, 0.15, 0.05]]
radii = [0.01, 0.01, 0.01, 0.01]
[contact]
kn = 1e5
)";
    if (walls)
        scene += R"(
[[walls]]
name = "box"
type = "box"
min = [0.0, 0.0, 0.0]
max = [0.2, 0.2, 0.1]
[[walls]]
name = "ground"
type = "plane"
point = [0.0, 0.0, -0.5]
normal = [0.0, 0.0, 1.0]
)";
    return scene;
}

/// Runs `scene` in a fresh folder; returns the run directory (empty on failure, reported).
fs::path runScene(const fs::path& dir, const std::string& scene, const std::string& extra = "") {
    const fs::path file = writeFile(dir / "scene.toml", scene), run = dir / "run";
    const auto r = runRubble(dir, "run " + quoted(file.string()) + " --quiet --out " + quoted(run.string()) + extra);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.exit_code == 0 ? run : fs::path();
}

std::vector<std::string> snapshots(const fs::path& h5) {
    std::vector<std::string> out;
    for (int s = 0; hasDataset(h5, "snapshot_00000" + std::to_string(s)); ++s) out.push_back("snapshot_00000" + std::to_string(s));
    return out;
}

}  // namespace

TEST(CliFields, NothingExtraUnlessAsked) {
    const fs::path dir = freshFolder();
    const fs::path run = runScene(dir, rowScene(""));
    ASSERT_FALSE(run.empty());
    const fs::path h5 = run / "fields.h5";
    const auto groups = snapshots(h5);
    ASSERT_GE(groups.size(), 2u) << "t = 0 and the end at least";
    for (const std::string& g : groups) {
        EXPECT_TRUE(hasDataset(h5, g + "/position"));
        for (const char* extra : {"/force", "/torque", "/contacts", "/contact_normal_force", "/walls"})
            EXPECT_FALSE(hasDataset(h5, g + extra)) << g << extra;
    }
    const std::string xdmf = readText(run / "fields.xdmf");
    EXPECT_FALSE(contains(xdmf, "Spatial")) << "particles alone: one Polyvertex grid per step";
}

TEST(CliFields, ForcesContactsAndWallsWhenAskedHoldTheKnownValues) {
    const fs::path dir = freshFolder();
    const fs::path run = runScene(dir, rowScene("particle_forces = true\ncontact_network = true\nwall_meshes = true"));
    ASSERT_FALSE(run.empty());
    const fs::path h5 = run / "fields.h5";
    const auto groups = snapshots(h5);
    ASSERT_GE(groups.size(), 2u);
    for (const std::string& g : groups) {
        ASSERT_EQ(datasetShape(h5, g + "/force"), (std::vector<hsize_t>{kParticles, 3})) << g;
        ASSERT_EQ(datasetShape(h5, g + "/torque"), (std::vector<hsize_t>{kParticles, 3})) << g;
        const auto x = readSeries(h5, g + "/position"), r = readSeries(h5, g + "/radius");
        const auto id = readSeries(h5, g + "/id"), force = readSeries(h5, g + "/force"), torque = readSeries(h5, g + "/torque");
        // The force of the step's own positions: at t = 0 those of the scene, pair by pair kn x overlap.
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (int i = 0; i < kParticles; ++i) {
            const Eigen::Vector3d f(force[3 * i], force[3 * i + 1], force[3 * i + 2]);
            sum += f;
            EXPECT_EQ(Eigen::Vector3d(torque[3 * i], torque[3 * i + 1], torque[3 * i + 2]), Eigen::Vector3d::Zero());
            if (g != groups.front()) continue;
            const double expected_x = id[i] == 0 ? -kKn * kOverlap : id[i] == 2 ? kKn * kOverlap : 0.0;
            EXPECT_NEAR(f.x(), expected_x, 1e-6 * kKn * kOverlap) << "particle " << id[i];
            EXPECT_NEAR(f.norm(), std::abs(expected_x), 1e-6 * kKn * kOverlap) << "particle " << id[i];
        }
        EXPECT_LT(sum.norm(), 1e-9 * kKn * kOverlap) << g << ": the pair forces cancel, no wall is touched";

        // The network: every overlapping pair of the snapshot once, its normal force kn x overlap.
        std::size_t touching = 0;
        for (int i = 0; i < kParticles; ++i)
            for (int j = i + 1; j < kParticles; ++j) {
                const Eigen::Vector3d d(x[3 * i] - x[3 * j], x[3 * i + 1] - x[3 * j + 1], x[3 * i + 2] - x[3 * j + 2]);
                touching += d.norm() < r[i] + r[j];
            }
        EXPECT_EQ(touching, 2u) << g;
        ASSERT_EQ(datasetShape(h5, g + "/contacts"), (std::vector<hsize_t>{touching, 2})) << g;
        const auto pairs = readSeries(h5, g + "/contacts"), fn = readSeries(h5, g + "/contact_normal_force");
        ASSERT_EQ(fn.size(), touching);
        for (std::size_t k = 0; k < touching; ++k) {
            const auto i = static_cast<std::size_t>(pairs[2 * k]), j = static_cast<std::size_t>(pairs[2 * k + 1]);
            const Eigen::Vector3d d(x[3 * i] - x[3 * j], x[3 * i + 1] - x[3 * j + 1], x[3 * i + 2] - x[3 * j + 2]);
            EXPECT_LT(d.norm(), r[i] + r[j]) << "pair " << k << " is in touch";
            EXPECT_NEAR(fn[k], kKn * (r[i] + r[j] - d.norm()), 1e-9 * kKn * kOverlap) << "pair " << k;
            EXPECT_FALSE(id[i] == 3 || id[j] == 3) << "the lone sphere is in no pair";
        }

        // The walls: the closed box as its six faces exactly, the plane over the run's reach.
        EXPECT_EQ(datasetShape(h5, g + "/walls/wall_0/triangles"), (std::vector<hsize_t>{12, 3}));
        const auto box = readSeries(h5, g + "/walls/wall_0/vertices");
        ASSERT_EQ(box.size(), 8u * 3u) << "the faces share the box's corners";
        for (int k = 0; k < 3; ++k) {
            double lo = 1e9, hi = -1e9;
            for (int v = 0; v < 8; ++v) {
                lo = std::min(lo, box[3 * v + k]);
                hi = std::max(hi, box[3 * v + k]);
            }
            EXPECT_DOUBLE_EQ(lo, 0.0) << "axis " << k;
            EXPECT_DOUBLE_EQ(hi, k == 2 ? 0.1 : 0.2) << "axis " << k;
        }
        EXPECT_EQ(datasetShape(h5, g + "/walls/wall_1/triangles"), (std::vector<hsize_t>{2, 3}));
        const auto ground = readSeries(h5, g + "/walls/wall_1/vertices");
        ASSERT_EQ(ground.size(), 4u * 3u);
        for (int v = 0; v < 4; ++v) {
            EXPECT_DOUBLE_EQ(ground[3 * v + 2], -0.5) << "in the plane";
            EXPECT_TRUE(ground[3 * v] < 0.0 || ground[3 * v] > 0.2) << "beyond the box in x";
        }
    }
    const std::string xdmf = readText(run / "fields.xdmf");
    EXPECT_TRUE(contains(xdmf, "<Grid Name=\"contacts\""));
    EXPECT_TRUE(contains(xdmf, "<Grid Name=\"box\""));
    EXPECT_TRUE(contains(xdmf, "<Grid Name=\"ground\""));
    EXPECT_TRUE(contains(xdmf, "Name=\"force\""));
}

TEST(CliFields, ErodedElementsOnlyWhenAsked) {
    const fs::path dir = freshFolder();
    const std::string bar = std::string(RUBBLE_SOURCE_DIR) + "/scenes/wave_bar.toml";
    const std::string shorter = " --set simulation.end_time=2e-5 --set output.fields_interval=1e-5 --quiet";
    for (const bool asked : {false, true}) {
        const fs::path run = dir / (asked ? "asked" : "plain");
        const auto r = runRubble(dir, "run " + quoted(bar) + shorter + " --out " + quoted(run.string()) +
                                              (asked ? " --set output.eroded_elements=true" : ""));
        ASSERT_EQ(r.exit_code, 0) << r.err;
        const fs::path h5 = run / "fields.h5";
        EXPECT_EQ(hasDataset(h5, "snapshot_000000/mesh/eroded"), asked);
        EXPECT_EQ(hasDataset(h5, "snapshot_000000/mesh/hexahedra_eroded"), asked);
        if (asked) {
            EXPECT_EQ(datasetShape(h5, "snapshot_000000/mesh/eroded"), std::vector<hsize_t>{200});
            EXPECT_EQ(datasetShape(h5, "snapshot_000000/mesh/hexahedra_eroded"), (std::vector<hsize_t>{0, 8}))
                    << "an elastic bar erodes nothing";
        }
        EXPECT_FALSE(contains(readText(run / "fields.xdmf"), "Name=\"eroded\"")) << "no eroded grid while none is";
        // Every run's snapshots carry the elements' energy densities.
        EXPECT_EQ(datasetShape(h5, "snapshot_000001/mesh/hourglass_energy_density_alive"), std::vector<hsize_t>{200});
        EXPECT_EQ(datasetShape(h5, "snapshot_000001/mesh/internal_energy_density_alive"), std::vector<hsize_t>{200});
    }
}

TEST(CliFields, ExtrasAreRefusedWhereTheyHaveNothingToShow) {
    const fs::path dir = freshFolder();
    const fs::path row = writeFile(dir / "row.toml", rowScene("")), bare = writeFile(dir / "bare.toml", rowScene("", false));
    const auto run = [&](const fs::path& scene, const std::string& set) {
        return runRubble(dir, "run " + quoted(scene.string()) + " --quiet --out run " + set);
    };
    expectRefused(run(row, "--set output.fields=false --set output.particle_forces=true"),
                  {"output.particle_forces", "output.fields"});
    expectRefused(run(bare, "--set output.wall_meshes=true"), {"output.wall_meshes", "no walls"});
    expectRefused(run(row, "--set output.eroded_elements=true"), {"output.eroded_elements", "mesh"});
    expectRefused(run(row, "--set output.contact_forces=true"), {"output.contact_forces"});
    const std::string bar = std::string(RUBBLE_SOURCE_DIR) + "/scenes/wave_bar.toml";
    expectRefused(run(bar, "--set output.contact_network=true"), {"output.contact_network", "no particles"});
}
