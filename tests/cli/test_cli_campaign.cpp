// `rubble campaign`: a tiny campaign end to end (every file of DESIGN.md's layout), the same results
// for one job or two, a killed campaign resumed to the uninterrupted one's campaign.h5, and bad
// input refused before any run starts.
#include "cli_support.hpp"
#include "hdf5_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <signal.h>

#include <chrono>
#include <cmath>
#include <thread>

using namespace rubble::test;
namespace fs = std::filesystem;

namespace {

/// Four GF samples at a very coarse resolution for a very short time: seconds per run.
const std::string kTiny =
    "--samples 4 --set mesh.element_size=0.5 --set particles.d_min=0.4 --set particles.d_max=0.5 "
    "--set simulation.end_time=0.02 --set relaxation.time=0.02 --set output.fields=false --no-plots --threads 2";

const std::vector<std::string> kCompared = {
    "sample/v", "sample/h", "sample/rho", "sample/probability", "response/drift_ratio_rear", "response/d_wall",
    "response/d_column", "response/eroded_elements", "response/peak_impact_force", "damage/state", "damage/vulnerability",
    "run/stable", "run/steps", "run/digest_high", "run/digest_low"};

/// Every dataset of campaign.h5 but the wall times (NaN equals NaN: a run without a result).
void expectSameCampaign(const fs::path& a, const fs::path& b) {
    for (const std::string& name : kCompared) {
        const auto x = readSeries(a / "campaign.h5", name), y = readSeries(b / "campaign.h5", name);
        ASSERT_EQ(x.size(), 4u) << name;
        ASSERT_EQ(x.size(), y.size()) << name;
        for (std::size_t k = 0; k < x.size(); ++k)
            if (!(std::isnan(x[k]) && std::isnan(y[k]))) {
                EXPECT_EQ(x[k], y[k]) << name << " row " << k;
            }
    }
}

/// Every run directory ends in the same state (summary.json state_digest).
void expectSameRunStates(const fs::path& a, const fs::path& b) {
    for (int k = 0; k < 4; ++k) {
        const std::string run = "runs/000" + std::to_string(k) + "/summary.json";
        EXPECT_EQ(nlohmann::json::parse(readText(a / run))["state_digest"], nlohmann::json::parse(readText(b / run))["state_digest"])
            << run;
    }
}

}  // namespace

TEST(CliCampaign, TinyCampaignWritesEveryFile) {
    const fs::path dir = freshFolder();
    const CliResult r = runRubble(dir, "campaign " + kTiny + " --out c");
    ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
    const fs::path c = dir / "c";
    for (const char* f : {"campaign.toml", "scene.toml", "samples.csv", "campaign.h5", "report.md"})
        EXPECT_TRUE(fs::exists(c / f)) << f;
    for (int k = 0; k < 4; ++k) {
        const fs::path run = c / "runs" / ("000" + std::to_string(k));
        EXPECT_TRUE(fs::exists(run / "summary.json")) << run;
        EXPECT_TRUE(fs::exists(run / "timeseries.h5")) << run;
    }
    std::string header;
    const auto samples = readCsv(c / "samples.csv", header);
    EXPECT_EQ(samples.size(), 4u);
    EXPECT_TRUE(contains(header, "probability")) << header;
    // each run took its sample: summary.json sample{} is the CSV's row
    const auto j = nlohmann::json::parse(readText(c / "runs" / "0002" / "summary.json"));
    const auto v = readSeries(c / "campaign.h5", "sample/v");
    ASSERT_EQ(v.size(), 4u);
    EXPECT_EQ(j["sample"]["v"].get<double>(), v[2]);
    EXPECT_EQ(j["response"]["drift_ratio_rear"].get<double>(), readSeries(c / "campaign.h5", "response/drift_ratio_rear")[2]);
    const std::string settings = readText(c / "campaign.toml");
    EXPECT_TRUE(contains(settings, "preset = 'quick'") || contains(settings, "preset = \"quick\"")) << settings;
    EXPECT_TRUE(contains(settings, "mesh.element_size=0.5")) << settings;
    const std::string report = readText(c / "report.md");
    EXPECT_TRUE(contains(report, "runs/0003")) << report;
    EXPECT_TRUE(contains(report, "mesh.element_size=0.5")) << report;
    EXPECT_TRUE(contains(r.err, "sample 4 (runs/0003)")) << r.err;  // one progress line per finished sample, on stderr
    // the analysis when any case is damaged; the report says why when none is
    if (fs::exists(c / "analysis" / "analysis.json"))
        EXPECT_TRUE(contains(report, "## Analysis")) << report;
    else
        EXPECT_TRUE(contains(report, "No analysis")) << report;
}

TEST(CliCampaign, OneJobAndTwoJobsGiveTheSameResults) {
    const fs::path dir = freshFolder();
    ASSERT_EQ(runRubble(dir, "campaign " + kTiny + " --jobs 1 --out one").exit_code, 0);
    ASSERT_EQ(runRubble(dir, "campaign " + kTiny + " --jobs 2 --out two").exit_code, 0);
    expectSameCampaign(dir / "one", dir / "two");
    expectSameRunStates(dir / "one", dir / "two");
}

TEST(CliCampaign, KilledCampaignResumesToTheUninterruptedResult) {
    const fs::path dir = freshFolder();
    ASSERT_EQ(runRubble(dir, "campaign " + kTiny + " --out whole").exit_code, 0);
    // Start it again elsewhere, kill it once its first sample is complete, resume.
    const std::string start = "cd " + quoted(dir.string()) + " && (" + quoted(RUBBLE_BINARY) + " campaign " + kTiny +
                              " --out killed >/dev/null 2>&1 & echo $! > pid.txt)";
    ASSERT_EQ(std::system(start.c_str()), 0);
    const fs::path first = dir / "killed" / "runs" / "0000" / "summary.json";
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
    while (!fs::exists(first) && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ASSERT_TRUE(fs::exists(first));
    const pid_t pid = static_cast<pid_t>(std::stol(readText(dir / "pid.txt")));
    ASSERT_EQ(kill(pid, SIGKILL), 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    EXPECT_FALSE(fs::exists(dir / "killed" / "campaign.h5"));  // it did not get that far
    const std::string digest_before = nlohmann::json::parse(readText(first))["state_digest"];
    const CliResult resumed = runRubble(dir, "campaign " + kTiny + " --out killed --resume");
    ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
    EXPECT_FALSE(contains(resumed.err, "sample 1 (runs/0000)")) << resumed.err;  // not run again
    EXPECT_EQ(nlohmann::json::parse(readText(first))["state_digest"], digest_before);
    expectSameCampaign(dir / "whole", dir / "killed");
}

TEST(CliCampaign, BadInputIsRefusedBeforeAnyRun) {
    const fs::path dir = freshFolder();
    expectRefused(runRubble(dir, "campaign --preset fast --out a"), {"--preset", "fast"});
    expectRefused(runRubble(dir, "campaign --samples 0 --out a"), {"--samples", "0"});
    expectRefused(runRubble(dir, "campaign --method sobol --out a"), {"--method", "sobol"});
    expectRefused(runRubble(dir, "campaign --set mesh.no_such_key=1 --out a"), {"mesh.no_such_key"});
    expectRefused(runRubble(dir, "campaign --set sample.v=3 --out a"), {"sample.v"});
    EXPECT_FALSE(fs::exists(dir / "a" / "runs" / "0000"));
    fs::create_directories(dir / "b");
    writeFile(dir / "b" / "campaign.toml", "preset = 'paper'\n");
    expectRefused(runRubble(dir, "campaign --out b"), {"campaign", "--resume"});
    writeFile(dir / "c.txt", "x");
    fs::create_directories(dir / "d");
    writeFile(dir / "d" / "notes.txt", "mine");
    expectRefused(runRubble(dir, "campaign --out d"), {"not empty"});
    expectRefused(runRubble(dir, "campaign --out e --resume"), {"no campaign"});
}

TEST(CliCampaign, TwoMpiRanksGiveTheLocalResults) {
    if (std::system("command -v mpirun >/dev/null 2>&1") != 0) GTEST_SKIP() << "no mpirun (Debian openmpi-bin)";
    const fs::path dir = freshFolder();
    ASSERT_EQ(runRubble(dir, "campaign " + kTiny + " --out local").exit_code, 0);
    std::string oneThread = kTiny;  // a thread per rank: the results do not depend on it
    oneThread.replace(oneThread.find("--threads 2"), 11, "--threads 1");
    // OpenMPI as root (CI containers) needs its two consent variables; shared memory between the ranks.
    const std::string cmd = "cd " + quoted(dir.string()) +
                            " && OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np 2 "
                            "--mca btl self,vader " + quoted(RUBBLE_BINARY) + " campaign " + oneThread +
                            " --out ranks > mpi_out.txt 2> mpi_err.txt";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << readText(dir / "mpi_err.txt");
    expectSameCampaign(dir / "local", dir / "ranks");
    expectSameRunStates(dir / "local", dir / "ranks");
    EXPECT_TRUE(contains(readText(dir / "ranks" / "report.md"), "2 MPI ranks"));
}

TEST(CliCampaign, SampleThatCannotBeBuiltIsRecordedAndTheCampaignGoesOn) {
    // Three GF samples with 0.4-0.5 m spheres: sample 2 (h 1.44 m: about three sphere layers) does
    // not pack to the block's solid fraction; samples 1 and 3 do.
    const fs::path dir = freshFolder();
    const CliResult r = runRubble(dir, "campaign --samples 3 --set mesh.element_size=0.5 --set particles.d_min=0.4 "
                                       "--set particles.d_max=0.5 --set simulation.end_time=0.01 --set relaxation.time=0.01 "
                                       "--set output.fields=false --no-plots --threads 2 --out c");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string why = readText(dir / "c" / "runs" / "0001" / "refused.txt");
    EXPECT_TRUE(contains(why, "could not be built")) << why;
    EXPECT_TRUE(fs::exists(dir / "c" / "runs" / "0000" / "summary.json"));
    EXPECT_TRUE(fs::exists(dir / "c" / "runs" / "0002" / "summary.json"));
    const auto stable = readSeries(dir / "c" / "campaign.h5", "run/stable");
    ASSERT_EQ(stable.size(), 3u);
    EXPECT_EQ(stable[0], 1.0);
    EXPECT_EQ(stable[1], 0.0);
    EXPECT_TRUE(std::isnan(readSeries(dir / "c" / "campaign.h5", "response/d_wall")[1]));
    EXPECT_TRUE(contains(readText(dir / "c" / "report.md"), "1 run(s) without a result"));
}
