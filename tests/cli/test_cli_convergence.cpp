// `rubble convergence` on a tiny scene: three time steps give the CSV, Markdown and JSON tables,
// the plot, the observed order against a given reference and the Richardson reference, and the
// cheapest step within a budget; bad input (an unknown key, fewer than two values, an output key, a quantity no run
// reports) exits 2 naming it.
#include "cli/cli_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

using rubble::test::contains;
using rubble::test::expectRefused;
using rubble::test::freshFolder;
using rubble::test::quoted;
using rubble::test::readText;
using rubble::test::runRubble;
namespace fs = std::filesystem;

namespace {
const std::string kPacking = std::string(RUBBLE_SOURCE_DIR) + "/scenes/packing.toml";
const std::string kTiny = "--set particles.count=200 --set simulation.end_time=0.1 --set output.fields=false";
}  // namespace

// The leapfrog's energy error falls as dt^2: the balance error of the tiny packing against its exact
// value 0, and the Richardson extrapolation of the three runs, both find order 2.
TEST(CliConvergence, ThreeTimeStepsGiveTheTablesThePlotAndTheSecondOrderOfTheEnergyError) {
    const fs::path dir = freshFolder();
    const std::string study = "convergence " + quoted(kPacking) + " " + kTiny +
                              " --param simulation.dt_safety --values 0.4,0.2,0.1 --quantity energy.max_balance_error";
    const auto r = runRubble(dir, study + " --reference 0 --budget 0.005 --out given");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.err, "simulation.dt_safety = 0.1: ")) << "one progress line per run: " << r.err;
    for (const char* f : {"convergence.csv", "convergence.md", "convergence.json", "convergence.png", "runs/00_0.4/summary.json",
                          "runs/02_0.1/summary.json"})
        EXPECT_TRUE(fs::exists(dir / "given" / f)) << f;
    const auto j = nlohmann::json::parse(readText(dir / "given" / "convergence.json"));
    EXPECT_EQ(j["format"], "rubble-convergence-1");
    ASSERT_EQ(j["runs"].size(), 3u);
    const auto& q = j["quantities"][0];
    EXPECT_EQ(q["name"], "energy.max_balance_error");
    EXPECT_EQ(q["reference"].get<double>(), 0.0);
    for (const auto& run : j["runs"]) {
        ASSERT_TRUE(run["ok"].get<bool>()) << run.dump();
        EXPECT_GT(run["wall_seconds"].get<double>(), 0.0);
        const auto own = nlohmann::json::parse(readText(dir / "given" / run["directory"].get<std::string>() / "summary.json"));
        EXPECT_EQ(run["quantity"][0].get<double>(), own["energy"]["max_balance_error"].get<double>()) << "the run's own value";
    }
    ASSERT_TRUE(q["order"].is_number()) << q.dump();
    std::printf("balance error against dt_safety: order %.3f (against run time %.3f), recommended %s\n", q["order"].get<double>(),
                q["order_in_time"].get<double>(), j["recommended"].dump().c_str());
    EXPECT_NEAR(q["order"].get<double>(), 2.0, 0.3);
    EXPECT_LT(q["order_in_time"].get<double>(), 0.0) << "the error falls as the run time grows";
    EXPECT_EQ(j["recommended"], "0.2") << "the cheapest within 0.005";
    const std::string md = readText(dir / "given" / "convergence.md");
    EXPECT_TRUE(contains(md, "| simulation.dt_safety | run time (s) | energy.max_balance_error | error |")) << md;
    EXPECT_TRUE(contains(md, "`simulation.dt_safety = 0.2`")) << md;
    std::string header;
    const auto rows = rubble::test::readCsv(dir / "given" / "convergence.csv", header);
    EXPECT_EQ(header, "simulation.dt_safety,h,wall_seconds,ok,energy.max_balance_error,energy.max_balance_error_error");
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[2][0], 0.1);

    const auto x = runRubble(dir, study + " --quiet --no-plots --out richardson");
    ASSERT_EQ(x.exit_code, 0) << x.err;
    const auto k = nlohmann::json::parse(readText(dir / "richardson" / "convergence.json"))["quantities"][0];
    std::printf("without a reference: %s, %.4g\n", k["reference_from"].get<std::string>().c_str(), k["reference"].get<double>());
    EXPECT_TRUE(contains(k["reference_from"].get<std::string>(), "Richardson of the three finest runs (p = 2.")) << k.dump();
    EXPECT_FALSE(fs::exists(dir / "richardson" / "convergence.png")) << "--no-plots";
}

TEST(CliConvergence, BadInputExitsTwoNamingIt) {
    const fs::path dir = freshFolder();
    const std::string base = "convergence " + quoted(kPacking) + " " + kTiny + " --quiet --no-plots --out study ";
    expectRefused(runRubble(dir, base + "--param simulation.dtsafety --values 0.4,0.2"), {"simulation.dtsafety"});
    expectRefused(runRubble(dir, base + "--param simulation.dt_safety --values 0.4"), {"--values", "at least two"});
    expectRefused(runRubble(dir, base + "--param simulation.dt_safety --values 0.4,fine"), {"--values", "fine"});
    expectRefused(runRubble(dir, base + "--param output.fields_interval --values 0.1,0.05"), {"output.fields_interval", "not a resolution knob"});
    expectRefused(runRubble(dir, base + "--param simulation.dt_safety --values 0.4,0.2 --quantity response.drift_ratio_rear"),
                  {"--quantity", "response.drift_ratio_rear", "does not report"});
    EXPECT_FALSE(fs::exists(dir / "study" / "runs" / "01_0.2")) << "stops after the first run";
}

TEST(CliConvergence, TiedKeysFollowTheKnobAndBadTiesAreRefused) {
    const fs::path dir = freshFolder();
    const std::string study = "convergence " + quoted(kPacking) + " " + kTiny + " --set simulation.end_time=0.01 --no-plots --quiet" +
                              " --param particles.d_min --values 0.01,0.012 --with particles.d_max=2 --quantity energy.max_balance_error";
    const auto r = runRubble(dir, study + " --reference 0 --out tied");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(readText(dir / "tied" / "convergence.json"));
    EXPECT_EQ(j["tied"]["particles.d_max"].get<double>(), 2.0);
    const std::string scene = readText(dir / "tied" / "runs" / "01_0.012" / "scene.toml");
    EXPECT_TRUE(contains(scene, "d_max = 0.024")) << scene;
    EXPECT_TRUE(contains(scene, "d_min = 0.012")) << scene;
    EXPECT_TRUE(contains(readText(dir / "tied" / "convergence.md"), "`particles.d_max` = 2 × the knob"));
    for (const std::string& bad : {std::string("particles.d_max"), std::string("particles.d_max=0"), std::string("output.fields=2"),
                                   std::string("particles.d_min=2")})
        expectRefused(runRubble(dir, study + " --with " + bad + " --reference 0 --out bad"), {"--with"});
}
