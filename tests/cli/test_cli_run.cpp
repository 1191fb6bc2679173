// `rubble run` contracts, checked against the built executable in per-test temporary folders:
// --help, exit codes (0 ok, 2 bad input with one stderr line naming file/key/value, 3 unstable),
// the run directory (summary.json keys, HDF5/XDMF, resolved scene.toml, no *.tmp left),
// --quiet, --explain, --keys, and bitwise-repeatable state digests across runs and thread counts.
#include "cli/cli_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

using rubble::test::freshFolder;
using rubble::test::readText;
using rubble::test::writeFile;

namespace {

namespace fs = std::filesystem;
using rubble::test::contains;
using rubble::test::expectRefused;
using rubble::test::quoted;
using rubble::test::runRubble;
using Result = rubble::test::CliResult;

const std::string kPacking = std::string(RUBBLE_SOURCE_DIR) + "/scenes/packing.toml";
/// The tiny packing run of every successful case (well under a second).
const std::string kTiny = "--set particles.count=200 --set simulation.end_time=0.01";

nlohmann::json summaryOf(const fs::path& run_dir) {
    const std::string text = readText(run_dir / "summary.json");
    EXPECT_FALSE(text.empty()) << run_dir / "summary.json";
    return nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
}

TEST(CliRun, HelpExitsZero) {
    const fs::path dir = freshFolder();
    const Result r = runRubble(dir, "run --help");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    for (const char* option : {"--set", "--threads", "--out", "--quiet", "--explain", "--keys"})
        EXPECT_TRUE(contains(r.out, option)) << "help lacks " << option << ":\n" << r.out;
    const Result top = runRubble(dir, "--help");
    EXPECT_EQ(top.exit_code, 0) << top.err;
    EXPECT_TRUE(contains(top.out, "run")) << top.out;
}

TEST(CliRun, MissingSceneFileExitsTwoNamingTheFile) {
    const fs::path dir = freshFolder();
    const std::string missing = (dir / "no_such_scene.toml").string();
    const Result r = runRubble(dir, "run " + quoted(missing) + " --out " + quoted((dir / "run").string()));
    expectRefused(r, {missing});
    EXPECT_FALSE(fs::exists(dir / "run"));
}

TEST(CliRun, UnknownKeyExitsTwoNamingTheKey) {
    const fs::path dir = freshFolder();
    const Result r = runRubble(dir, "run " + quoted(kPacking) + " " + kTiny + " --set simulation.endtime=0.01 --out " +
                                     quoted((dir / "run").string()));
    expectRefused(r, {kPacking, "simulation.endtime", "0.01"});
}

TEST(CliRun, NegativeDiameterExitsTwoNamingTheKey) {
    const fs::path dir = freshFolder();
    const Result r = runRubble(dir, "run " + quoted(kPacking) + " " + kTiny + " --set particles.d_min=-0.01 --out " +
                                     quoted((dir / "run").string()));
    expectRefused(r, {kPacking, "particles.d_min", "-0.01"});
}

TEST(CliRun, ZeroYoungModulusExitsTwoNamingTheKey) {
    const fs::path dir = freshFolder();
    const Result r = runRubble(dir, "run " + quoted(kPacking) + " " + kTiny + " --set particles.young=0 --out " +
                                     quoted((dir / "run").string()));
    expectRefused(r, {kPacking, "particles.young", "= 0"});
}

TEST(CliRun, PoissonRatioOneHalfExitsTwoNamingTheKey) {
    const fs::path dir = freshFolder();
    const Result r = runRubble(dir, "run " + quoted(kPacking) + " " + kTiny + " --set particles.poisson=0.5 --out " +
                                     quoted((dir / "run").string()));
    expectRefused(r, {kPacking, "particles.poisson", "0.5"});
}

TEST(CliRun, FixedStepAboveTheCriticalStepExitsTwoQuotingIt) {
    const fs::path dir = freshFolder();
    const Result r = runRubble(dir, "run " + quoted(kPacking) + " " + kTiny + " --set simulation.dt=0.001 --out " +
                                     quoted((dir / "run").string()));
    expectRefused(r, {kPacking, "simulation.dt", "critical"});
    // The critical step is quoted as a number, and it is below the requested 1 ms.
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.err, m, std::regex(R"(critical[^0-9]*([0-9]+(\.[0-9]*)?([eE][-+]?[0-9]+)?))")))
        << r.err;
    const double critical = std::stod(m[1].str());
    EXPECT_GT(critical, 0.0);
    EXPECT_LT(critical, 0.001);
}

TEST(CliRun, BadThreadCountExitsTwo) {
    const fs::path dir = freshFolder();
    const Result r = runRubble(dir, "run " + quoted(kPacking) + " " + kTiny + " --threads 0 --out " + quoted((dir / "run").string()));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "--threads")) << r.err;
    EXPECT_FALSE(fs::exists(dir / "run"));
}

TEST(CliRun, TinyRunWritesTheWholeRunDirectory) {
    const fs::path dir = freshFolder();
    const fs::path run = dir / "run";
    const Result r = runRubble(dir, "run " + quoted(kPacking) + " " + kTiny + " --threads 2 --out " + quoted(run.string()));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    EXPECT_FALSE(contains(r.out, "\r")) << "no progress bar when stdout is not a terminal";
    for (const char* file : {"summary.json", "timeseries.h5", "fields.h5", "fields.xdmf", "scene.toml"}) {
        EXPECT_TRUE(fs::is_regular_file(run / file)) << file;
        EXPECT_GT(fs::exists(run / file) ? fs::file_size(run / file) : 0u, 0u) << file;
    }
    for (const auto& entry : fs::recursive_directory_iterator(dir))
        EXPECT_NE(entry.path().extension(), ".tmp") << "left behind: " << entry.path();

    const nlohmann::json s = summaryOf(run);
    ASSERT_TRUE(s.is_object());
    for (const char* key : {"scene", "steps", "end_time", "dt", "wall_seconds", "threads", "particles", "elements", "beams",
                            "particle_steps_per_second", "element_steps_per_second", "energy", "stable", "state_digest"})
        EXPECT_TRUE(s.contains(key)) << "summary.json lacks " << key;
    ASSERT_TRUE(s["energy"].is_object());
    EXPECT_TRUE(s["energy"].contains("kinetic"));
    EXPECT_TRUE(s["energy"].contains("balance_error"));
    EXPECT_EQ(s["scene"], "packing");
    EXPECT_EQ(s["particles"], 200);
    EXPECT_EQ(s["threads"], 2);
    EXPECT_EQ(s["elements"], 0);
    EXPECT_EQ(s["beams"], 0);
    EXPECT_EQ(s["stable"], true);
    ASSERT_TRUE(s["steps"].is_number_integer());
    ASSERT_TRUE(s["dt"].is_number());
    EXPECT_GT(s["steps"].get<long long>(), 0);
    EXPECT_GT(s["dt"].get<double>(), 0.0);
    EXPECT_GE(s["end_time"].get<double>(), 0.01 - 1e-12);
    EXPECT_LT(s["end_time"].get<double>(), 0.01 + s["dt"].get<double>());
    EXPECT_NEAR(s["steps"].get<double>() * s["dt"].get<double>(), s["end_time"].get<double>(), 1e-9);
    EXPECT_GT(s["particle_steps_per_second"].get<double>(), 0.0);
    EXPECT_TRUE(s["energy"]["kinetic"].is_number());
    EXPECT_TRUE(s["energy"]["balance_error"].is_number());
    ASSERT_TRUE(s["state_digest"].is_string());
    EXPECT_FALSE(s["state_digest"].get<std::string>().empty());

    // The resolved scene holds the overrides and parses as TOML.
    toml::table resolved;
    ASSERT_NO_THROW(resolved = toml::parse_file((run / "scene.toml").string()));
    EXPECT_EQ(resolved["particles"]["count"].value<std::int64_t>(), 200);
    EXPECT_EQ(resolved["simulation"]["end_time"].value<double>(), 0.01);
    EXPECT_EQ(resolved["particles"]["d_max"].value<double>(), 0.020) << "keys not overridden are kept";

    const std::string xdmf = readText(run / "fields.xdmf");
    EXPECT_TRUE(contains(xdmf, "fields.h5")) << "the XDMF points ParaView at the HDF5 file";
}

TEST(CliRun, ResolvedSceneRunsAgainToTheSameState) {
    const fs::path dir = freshFolder();
    const Result first = runRubble(dir, "run " + quoted(kPacking) + " " + kTiny + " --quiet --out " + quoted((dir / "a").string()));
    ASSERT_EQ(first.exit_code, 0) << first.err;
    const Result again = runRubble(dir, "run " + quoted((dir / "a" / "scene.toml").string()) + " --quiet --out " +
                                         quoted((dir / "b").string()));
    ASSERT_EQ(again.exit_code, 0) << again.err;
    EXPECT_EQ(summaryOf(dir / "a")["state_digest"], summaryOf(dir / "b")["state_digest"]);
}

TEST(CliRun, QuietPrintsNothingOnStdout) {
    const fs::path dir = freshFolder();
    const Result r = runRubble(dir, "run " + quoted(kPacking) + " " + kTiny + " --quiet --out " + quoted((dir / "run").string()));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(r.out.empty()) << "stdout: " << r.out;
    EXPECT_TRUE(fs::exists(dir / "run" / "summary.json"));
}

TEST(CliRun, ExplainPrintsThePipelineWithoutWritingARunDirectory) {
    const fs::path dir = freshFolder();
    const Result r = runRubble(dir, "run " + quoted(kPacking) + " " + kTiny + " --explain --out " + quoted((dir / "run").string()));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "pipeline")) << r.out;
    EXPECT_TRUE(contains(r.out, "BroadPhase")) << r.out;
    EXPECT_TRUE(contains(r.out, "critical")) << r.out;
    EXPECT_FALSE(fs::exists(dir / "run"));
    // Nor the default run directory.
    const Result no_out = runRubble(dir, "run " + quoted(kPacking) + " " + kTiny + " --explain");
    ASSERT_EQ(no_out.exit_code, 0) << no_out.err;
    EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(CliRun, KeysListsEveryKeyReadWithItsResolvedValueWithoutRunning) {
    const fs::path dir = freshFolder();
    const Result r = runRubble(dir, "run " + quoted(kPacking) + " " + kTiny + " --keys --out " + quoted((dir / "run").string()));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_FALSE(fs::exists(dir / "run")) << "--keys loads the scene and stops";
    std::istringstream lines(r.out);
    std::map<std::string, std::string> keys;
    for (std::string line; std::getline(lines, line);) {
        const auto eq = line.find(" = ");
        ASSERT_NE(eq, std::string::npos) << "not `dotted.key = value`: " << line;
        EXPECT_TRUE(keys.emplace(line.substr(0, eq), line.substr(eq + 3)).second) << "listed twice: " << line;
    }
    EXPECT_EQ(keys["simulation.end_time"], "0.01") << "the --set value, as resolved";
    EXPECT_EQ(keys["particles.d_max"], "0.02") << "the file's value";
    EXPECT_EQ(keys["simulation.max_overlap_ratio"], "0.5") << "a default the file does not give";
    EXPECT_EQ(keys["contact.clip_tension"], "true") << "a default the file does not give";
    EXPECT_EQ(keys["particles.source"], "\"generate\"");
    EXPECT_EQ(keys["walls.0.name"], "\"container\"") << "array-of-tables entries are numbered";
    EXPECT_EQ(keys["walls.0.friction"], "0.5");
    EXPECT_EQ(keys.count("walls"), 0u) << "tables are listed by their keys";
    // A scene the loader refuses is refused with --keys too.
    const Result bad = runRubble(dir, "run " + quoted(kPacking) + " --set simulation.endtime=1 --keys");
    expectRefused(bad, {kPacking, "simulation.endtime"});
}

TEST(CliRun, SameSceneTwiceGivesTheSameStateDigest) {
    const fs::path dir = freshFolder();
    const Result a = runRubble(dir, "run " + quoted(kPacking) + " " + kTiny + " --quiet --out " + quoted((dir / "a").string()));
    const Result b = runRubble(dir, "run " + quoted(kPacking) + " " + kTiny + " --quiet --out " + quoted((dir / "b").string()));
    ASSERT_EQ(a.exit_code, 0) << a.err;
    ASSERT_EQ(b.exit_code, 0) << b.err;
    const auto da = summaryOf(dir / "a")["state_digest"], db = summaryOf(dir / "b")["state_digest"];
    EXPECT_EQ(da, db);
    // The digest sees the state: another seed gives another one.
    const Result c = runRubble(dir, "run " + quoted(kPacking) + " " + kTiny + " --set particles.seed=2 --quiet --out " +
                                     quoted((dir / "c").string()));
    ASSERT_EQ(c.exit_code, 0) << c.err;
    EXPECT_NE(summaryOf(dir / "c")["state_digest"], da);
}

TEST(CliRun, OneAndTwoThreadsGiveTheSameStateDigest) {
    const fs::path dir = freshFolder();
    const Result one = runRubble(dir, "run " + quoted(kPacking) + " " + kTiny + " --threads 1 --quiet --out " +
                                       quoted((dir / "t1").string()));
    const Result two = runRubble(dir, "run " + quoted(kPacking) + " " + kTiny + " --threads 2 --quiet --out " +
                                       quoted((dir / "t2").string()));
    ASSERT_EQ(one.exit_code, 0) << one.err;
    ASSERT_EQ(two.exit_code, 0) << two.err;
    const auto s1 = summaryOf(dir / "t1"), s2 = summaryOf(dir / "t2");
    EXPECT_EQ(s1["threads"], 1);
    EXPECT_EQ(s2["threads"], 2);
    EXPECT_EQ(s1["steps"], s2["steps"]);
    EXPECT_EQ(s1["state_digest"], s2["state_digest"]);
}

TEST(CliRun, UnstableRunExitsThreeAfterWritingTheSummary) {
    // Two spheres starting 80 % overlapped: beyond simulation.max_overlap_ratio (50 %) at once.
    const fs::path dir = freshFolder();
    const fs::path scene = dir / "overlap.toml";
    std::ofstream(scene) << "[simulation]\nend_time = 0.01\n[particles]\nsource = \"list\"\n"
                            "positions = [[0.0, 0.0, 0.1], [0.012, 0.0, 0.1]]\nradii = [0.01, 0.01]\n";
    const Result r = runRubble(dir, "run " + quoted(scene.string()) + " --quiet --out " + quoted((dir / "run").string()));
    EXPECT_EQ(r.exit_code, 3) << r.err;
    EXPECT_TRUE(contains(r.err, "unstable")) << r.err;
    EXPECT_TRUE(contains(r.err, "overlap")) << r.err;
    const nlohmann::json s = summaryOf(dir / "run");
    ASSERT_TRUE(s.is_object());
    EXPECT_EQ(s["stable"], false);
    EXPECT_TRUE(s.contains("instability"));
    for (const auto& entry : fs::recursive_directory_iterator(dir))
        EXPECT_NE(entry.path().extension(), ".tmp") << "left behind: " << entry.path();
}

TEST(CliRun, RunPlotRendersEnergyAndWallForces) {
    const fs::path dir = freshFolder();
    const fs::path run = dir / "run";
    ASSERT_EQ(runRubble(dir, "run " + quoted(kPacking) + " " + kTiny + " --quiet --out " + quoted(run.string())).exit_code, 0);
    const std::string cmd = quoted(RUBBLE_PLOT_PYTHON) + " " + quoted(std::string(RUBBLE_SOURCE_DIR) + "/scripts/plots/plot_run.py") +
                            " " + quoted(run.string()) + " > " + quoted((dir / "plot.txt").string()) + " 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << readText(dir / "plot.txt");
    ASSERT_TRUE(fs::exists(run / "run.png"));
    const std::string png = readText(run / "run.png");
    EXPECT_GT(png.size(), 10000u);                    // a real figure, not an empty canvas
    EXPECT_EQ(png.substr(1, 3), std::string("PNG"));  // PNG signature
}

}  // namespace
