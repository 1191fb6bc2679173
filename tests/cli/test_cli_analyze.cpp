// `rubble analyze` contracts against the built executable, on SYNTHETIC inputs written here
// (tests/unit/analysis/synthetic_campaign.hpp; not simulation results): the files of --out DIR and the
// analysis.json keys of DESIGN.md, the Fig. 11-13 PNGs, byte-identical reruns, run directories, and
// bad input refused with exit 2 and one line naming the file and row.
#include "cli_support.hpp"
#include "test_support.hpp"
#include "unit/analysis/synthetic_campaign.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

using rubble::test::contains;
using rubble::test::expectRefused;
using rubble::test::freshFolder;
using rubble::test::quoted;
using rubble::test::readText;
using rubble::test::runRubble;
using rubble::test::writeFile;

namespace {

namespace fs = std::filesystem;

/// The synthetic campaign as a CSV in `dir`.
fs::path syntheticCsv(const fs::path& dir, bool with_probability = true) {
    return writeFile(dir / "synthetic_cases.csv",
                     rubble::test::syntheticCampaignCsv(rubble::test::syntheticCampaign(), with_probability));
}

const std::string kHeader = "v,h,rho,drift_ratio_rear,d_wall,d_column\n";

TEST(CliAnalyze, HelpListsTheOptions) {
    const fs::path dir = freshFolder();
    const auto r = runRubble(dir, "analyze --help");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    for (const char* option : {"--out", "--weights", "--curve-width", "--exceedance-width", "--interval-x", "--loess-span",
                               "--loess-degree", "--loess-normalise", "--no-plots", "--quiet"})
        EXPECT_TRUE(contains(r.out, option)) << "help lacks " << option;
}

TEST(CliAnalyze, SyntheticCampaignWritesEveryOutputAndThePlots) {
    const fs::path dir = freshFolder();
    const fs::path csv = syntheticCsv(dir), out = dir / "out";
    const auto r = runRubble(dir, "analyze " + quoted(csv.string()) + " --out " + quoted(out.string()));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    EXPECT_TRUE(contains(r.out, "134 cases")) << r.out;

    const nlohmann::json a = nlohmann::json::parse(readText(out / "analysis.json"));
    const auto cases = rubble::test::syntheticCampaign();
    ASSERT_EQ(a["cases"].size(), cases.size());
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const auto& c = a["cases"][i];
        for (const char* key : {"v", "h", "rho", "state", "vulnerability"}) ASSERT_TRUE(c.contains(key)) << key;
        EXPECT_NEAR(c["v"].get<double>(), cases[i].v, 1e-12 * cases[i].v) << "cases keep the input order";
        const std::string state = c["state"];
        EXPECT_TRUE(state.size() == 2 && state[0] == 'L' && state[1] >= '1' && state[1] <= '5') << state;
    }
    ASSERT_EQ(a["curves"].size(), 12u);
    for (const auto& c : a["curves"]) {
        for (const char* key : {"measure", "kind", "a", "b", "r2", "x_at_0_8"}) ASSERT_TRUE(c.contains(key)) << key;
        ASSERT_TRUE(c["a"].is_number()) << c.dump();
        EXPECT_LT(c["a"].get<double>(), 0.0);
        const std::string name = c["measure"].get<std::string>() + "_" + c["kind"].get<std::string>() + ".csv";
        EXPECT_TRUE(fs::is_regular_file(out / "curves" / name)) << name;
    }
    ASSERT_EQ(a["exceedance"].size(), 16u);
    for (const auto& e : a["exceedance"])
        for (const char* key : {"measure", "state", "x_at_0_8"}) EXPECT_TRUE(e.contains(key)) << key;
    for (const char* key : {"grid", "degree", "span", "normalisation", "loo_rmse", "values_by_v_then_h"})
        EXPECT_TRUE(a["surface"].contains(key)) << key;
    for (const char* file : {"cases.csv", "surface.csv", "report.md", "exceedance/hv.csv", "exceedance/fr_hv_h0v0.csv"})
        EXPECT_TRUE(fs::is_regular_file(out / file)) << file;
    const std::string report = readText(out / "report.md");
    EXPECT_TRUE(contains(report, "**Flag:** the published limit pair for h v"));
    EXPECT_TRUE(contains(report, "> SYNTHETIC test data")) << "the input's own label reaches the report";
    ASSERT_EQ(a["input_notes"].size(), 1u);
    EXPECT_TRUE(contains(a["input_notes"][0].get<std::string>(), "SYNTHETIC"));

    for (const char* png : {"fig11_vulnerability_curves.png", "fig12_vulnerability_surface.png", "fig13_exceedance.png"}) {
        ASSERT_TRUE(fs::is_regular_file(out / png)) << png;
        const std::string bytes = readText(out / png);
        EXPECT_GT(bytes.size(), 20000u) << png << " is a real figure, not an empty canvas";
        EXPECT_EQ(bytes.substr(1, 3), std::string("PNG")) << png;
    }
    for (const auto& entry : fs::recursive_directory_iterator(dir))
        EXPECT_NE(entry.path().extension(), ".tmp") << "left behind: " << entry.path();
}

TEST(CliAnalyze, OutputsAreByteIdenticalRunToRun) {
    const fs::path dir = freshFolder();
    const fs::path csv = syntheticCsv(dir);
    ASSERT_EQ(runRubble(dir, "analyze " + quoted(csv.string()) + " --quiet --out a").exit_code, 0);
    ASSERT_EQ(runRubble(dir, "analyze " + quoted(csv.string()) + " --quiet --out b").exit_code, 0);
    std::size_t files = 0;
    for (const auto& entry : fs::recursive_directory_iterator(dir / "a")) {
        if (!entry.is_regular_file()) continue;
        const fs::path twin = dir / "b" / fs::relative(entry.path(), dir / "a");
        ASSERT_TRUE(fs::exists(twin)) << twin;
        EXPECT_EQ(readText(entry.path()), readText(twin)) << "differs: " << fs::relative(entry.path(), dir / "a");
        ++files;
    }
    EXPECT_EQ(files, 1u + 1u + 1u + 1u + 12u + 4u + 3u);  // json, cases, surface, report, curves, exceedance, PNGs
}

nlohmann::json runSummary(const rubble::analysis::ImpactCase& c, bool stable = true) {
    return {{"format", "rubble-summary-1"},
            {"scene", "building_impact"},
            {"stable", stable},
            {"sample", {{"v", c.v}, {"h", c.h}, {"rho", c.rho}, {"probability", c.probability}}},
            {"response", {{"drift_ratio_rear", c.drift_ratio_rear}, {"d_wall", c.d_wall}, {"d_column", c.d_column}, {"eroded_elements", 0}}}};
}

std::string fourDigits(std::size_t k) {
    const std::string s = std::to_string(k);
    return std::string(s.size() < 4 ? 4 - s.size() : 0, '0') + s;
}

/// A campaign-shaped results directory RESULTS/runs/NNNN/summary.json of the synthetic cases, written
/// in reverse order so that the listing must be sorted.
fs::path resultsDirectory(const fs::path& dir, const std::vector<rubble::analysis::ImpactCase>& cases) {
    const fs::path results = dir / "results";
    for (std::size_t k = cases.size(); k-- > 0;) {
        const std::string name = fourDigits(k + 1);
        fs::create_directories(results / "runs" / name);
        writeFile(results / "runs" / name / "summary.json", runSummary(cases[k]).dump(1));
    }
    return results;
}

TEST(CliAnalyze, ResultsDirectoryOfRunsInDirectoryNameOrder) {
    const fs::path dir = freshFolder();
    const auto cases = rubble::test::syntheticCampaign();
    const fs::path results = resultsDirectory(dir, cases);
    const auto r = runRubble(dir, "analyze " + quoted(results.string()) + " --weights probability --no-plots --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    const fs::path out = results / "analysis";  // the default beside the runs
    const nlohmann::json a = nlohmann::json::parse(readText(out / "analysis.json"));
    ASSERT_EQ(a["cases"].size(), cases.size());
    for (std::size_t i = 0; i < cases.size(); ++i) {
        EXPECT_EQ(a["cases"][i]["id"], "runs/" + fourDigits(i + 1));
        EXPECT_EQ(a["cases"][i]["v"].get<double>(), cases[i].v);
    }
    EXPECT_EQ(a["options"]["weighting"], "probability");
    EXPECT_FALSE(fs::exists(out / "fig11_vulnerability_curves.png")) << "--no-plots";
}

TEST(CliAnalyze, MissingColumnIsRefusedNamingTheFileAndHeader) {
    const fs::path dir = freshFolder();
    const fs::path csv = writeFile(dir / "cases.csv", "v,h,rho,drift_ratio_rear,d_wall\n3,2,1800,0.001,0\n");
    expectRefused(runRubble(dir, "analyze " + quoted(csv.string()) + " --no-plots"),
                  {csv.string(), "line 1 (header)", "missing column 'd_column'"});
    EXPECT_FALSE(fs::exists(dir / "analysis"));
}

TEST(CliAnalyze, NanResponseIsRefusedNamingTheFileAndRow) {
    const fs::path dir = freshFolder();
    const fs::path csv = writeFile(dir / "cases.csv", "# SYNTHETIC\n" + kHeader + "3,2,1800,0.001,0,0\n4,3,1800,nan,0,0\n");
    expectRefused(runRubble(dir, "analyze " + quoted(csv.string()) + " --no-plots"),
                  {csv.string(), "row 2 (line 4)", "drift_ratio_rear = nan", "not a finite number"});
}

TEST(CliAnalyze, SpeedOutsideTheSampledRangeIsRefusedNamingTheFileAndRow) {
    const fs::path dir = freshFolder();
    const fs::path csv = writeFile(dir / "cases.csv", kHeader + "3,2,1800,0.001,0,0\n4,3,1800,0.001,0,0\n13.5,3,1800,0.02,0,0\n");
    expectRefused(runRubble(dir, "analyze " + quoted(csv.string()) + " --no-plots"),
                  {csv.string(), "row 3 (line 4)", "v = 13.5", "outside the sampled range [1, 12]"});
}

TEST(CliAnalyze, NullResponseInARunSummaryIsRefusedNamingTheFile) {
    const fs::path dir = freshFolder();
    const auto cases = rubble::test::syntheticCampaign({5, 3, 0.25});
    const fs::path results = resultsDirectory(dir, cases);
    nlohmann::json broken = runSummary(cases[2]);
    broken["response"]["d_column"] = nullptr;  // how a NaN is written to JSON
    const fs::path summary = results / "runs" / "0003" / "summary.json";
    writeFile(summary, broken.dump());
    expectRefused(runRubble(dir, "analyze " + quoted(results.string()) + " --no-plots"),
                  {summary.string(), "response.d_column = null", "not a finite number"});
}

TEST(CliAnalyze, RunSummaryOfAnUnknownFormatIsRefusedNamingTheWriter) {
    const fs::path dir = freshFolder();
    const auto cases = rubble::test::syntheticCampaign({5, 3, 0.25});
    const fs::path results = resultsDirectory(dir, cases);
    const fs::path summary = results / "runs" / "0002" / "summary.json";
    nlohmann::json newer = runSummary(cases[1]);
    newer["format"] = "rubble-summary-7";
    newer["rubble_version"] = "9.0.0";
    newer["rubble_commit"] = "feedfacecafe";
    writeFile(summary, newer.dump());
    expectRefused(runRubble(dir, "analyze " + quoted(results.string()) + " --no-plots"),
                  {summary.string(), "format \"rubble-summary-7\" is not one", "reads \"rubble-summary-1\"",
                   "written by rubble 9.0.0 (commit feedfacecafe)"});
    nlohmann::json bare = runSummary(cases[1]);
    bare.erase("format");
    writeFile(summary, bare.dump());
    expectRefused(runRubble(dir, "analyze " + quoted(results.string()) + " --no-plots"),
                  {summary.string(), "names no format"});
}

TEST(CliAnalyze, UnstableRunIsRefusedNamingTheFile) {
    const fs::path dir = freshFolder();
    const auto cases = rubble::test::syntheticCampaign({5, 3, 0.25});
    const fs::path results = resultsDirectory(dir, cases);
    const fs::path summary = results / "runs" / "0004" / "summary.json";
    writeFile(summary, runSummary(cases[3], false).dump());
    expectRefused(runRubble(dir, "analyze " + quoted(results.string()) + " --no-plots"), {summary.string(), "stable = false"});
}

TEST(CliAnalyze, OtherBadInputIsRefused) {
    const fs::path dir = freshFolder();
    expectRefused(runRubble(dir, "analyze " + quoted((dir / "nothing").string())), {(dir / "nothing").string(), "no such file"});
    fs::create_directories(dir / "empty");
    expectRefused(runRubble(dir, "analyze " + quoted((dir / "empty").string())), {(dir / "empty").string(), "no runs"});
    const fs::path intact = writeFile(dir / "intact.csv", kHeader + "3,2,1800,0.001,0,0\n4,3,1800,0.0001,0,0\n");
    expectRefused(runRubble(dir, "analyze " + quoted(intact.string()) + " --no-plots"), {intact.string(), "all 2 cases are intact"});
    const fs::path csv = syntheticCsv(dir, /*with_probability=*/false);
    expectRefused(runRubble(dir, "analyze " + quoted(csv.string()) + " --weights probability --no-plots"),
                  {csv.string(), "no probability column"});
    expectRefused(runRubble(dir, "analyze " + quoted(csv.string()) + " --curve-width hv=-1 --no-plots"), {"--curve-width", "hv=-1"});
    expectRefused(runRubble(dir, "analyze " + quoted(csv.string()) + " --exceedance-width h=1 --no-plots"),
                  {"--exceedance-width", "h=1", "fr_hv_h0v0"});
    EXPECT_EQ(runRubble(dir, "analyze " + quoted(csv.string()) + " --loess-degree 3").exit_code, 2);
    expectRefused(runRubble(dir, "analyze " + quoted(csv.string()) + " --loess-span 0.02 --no-plots"),
                  {"--loess-span 0.02", "span >= "});
}

TEST(CliAnalyze, OptionsReachTheAnalysis) {
    const fs::path dir = freshFolder();
    const fs::path csv = syntheticCsv(dir);
    const auto r = runRubble(dir, "analyze " + quoted(csv.string()) +
                                     " --curve-width h=0.7 --exceedance-width hv=4 --interval-x centre --loess-span 0.35 "
                                     "--loess-degree 1 --loess-normalise range --no-plots --quiet --out out");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json a = nlohmann::json::parse(readText(dir / "out" / "analysis.json"));
    EXPECT_EQ(a["curves"][0]["measure"], "h");
    EXPECT_EQ(a["curves"][0]["width"], 0.7);
    EXPECT_NEAR(a["curves"][1]["points"][0]["x"].get<double>(), 1.05, 1e-12) << "centre of [0.7, 1.4), the first holding h >= 1";
    EXPECT_EQ(a["exceedance_intervals"][0]["width"], 4.0);
    EXPECT_EQ(a["surface"]["span"], 0.35);
    EXPECT_EQ(a["surface"]["degree"], 1);
    EXPECT_EQ(a["surface"]["normalisation"], "range");
}

}  // namespace
