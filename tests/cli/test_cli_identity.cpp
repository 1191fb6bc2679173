// Which build wrote what: `rubble --version` names the version and the commit of the source tree,
// and every file of a run directory carries its format and that build (file_format.hpp); the
// command-line habits every verb shares (short options, --no-plots).
#include "cli/cli_support.hpp"
#include "hdf5_support.hpp"
#include "rubble/engine/build_info.hpp"
#include "rubble/engine/io/file_format.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using rubble::test::contains;
using rubble::test::freshFolder;
using rubble::test::quoted;
using rubble::test::readText;
using rubble::test::rootAttribute;
using rubble::test::writeStringAttribute;
using rubble::test::runRubble;

const std::string kPacking = std::string(RUBBLE_SOURCE_DIR) + "/scenes/packing.toml";

/// The first line `command` prints ("" when it fails).
std::string firstLine(const std::string& command) {
    std::string line;
    if (FILE* pipe = popen(command.c_str(), "r")) {
        char buffer[256];
        if (std::fgets(buffer, sizeof buffer, pipe)) line = buffer;
        pclose(pipe);
    }
    while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
    return line;
}

TEST(CliIdentity, VersionNamesTheVersionTheCommitTheBuildAndTheSimdWidth) {
    const fs::path dir = freshFolder();
    const auto r = runRubble(dir, "--version");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const rubble::BuildInfo& b = rubble::buildInfo();
    EXPECT_TRUE(contains(r.out, "rubble " + b.version + " (commit " + b.commit + ")")) << r.out;
    EXPECT_TRUE(contains(r.out, "build type: " + b.build_type)) << r.out;
    EXPECT_TRUE(contains(r.out, "compiler: ")) << r.out;
    EXPECT_TRUE(contains(r.out, "SIMD: " + std::to_string(b.simd_doubles) + " doubles")) << r.out;
    // The commit is the source tree's (where git can say it).
    const std::string head = firstLine("git -C " + quoted(RUBBLE_SOURCE_DIR) + " rev-parse --short=12 HEAD 2>/dev/null");
    if (head.empty()) GTEST_SKIP() << "no git repository at " << RUBBLE_SOURCE_DIR;
    EXPECT_EQ(b.commit.substr(0, b.commit.find('+')), head) << "rebuild after committing: the build reads the commit";
}

TEST(CliIdentity, EveryFileOfARunDirectoryNamesItsFormatAndTheBuild) {
    const fs::path dir = freshFolder();
    const fs::path run = dir / "run";
    const auto r = runRubble(dir, "run " + quoted(kPacking) +
                                      " --set particles.count=100 --set simulation.end_time=0.005 -q -t 1 -o " + quoted(run.string()));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(r.out.empty()) << "-q is --quiet: " << r.out;
    const rubble::BuildInfo& b = rubble::buildInfo();
    const nlohmann::json s = nlohmann::json::parse(readText(run / "summary.json"));
    EXPECT_EQ(s["format"], std::string(rubble::io::kSummaryFormat));
    EXPECT_EQ(s["rubble_version"], b.version);
    EXPECT_EQ(s["rubble_commit"], b.commit);
    EXPECT_EQ(s["threads"], 1) << "-t is --threads";
    for (const auto& [file, format] : {std::pair{"timeseries.h5", rubble::io::kTimeseriesFormat},
                                       std::pair{"fields.h5", rubble::io::kFieldsFormat}}) {
        EXPECT_EQ(rootAttribute(run / file, "format"), format) << file;
        EXPECT_EQ(rootAttribute(run / file, "rubble_version"), b.version) << file;
        EXPECT_EQ(rootAttribute(run / file, "rubble_commit"), b.commit) << file;
    }
}

TEST(CliIdentity, EveryVerbSpellsItsCommonOptionsAlike) {
    const fs::path dir = freshFolder();
    for (const char* verb : {"run", "sample", "analyze", "mesh", "material-test", "campaign"}) {
        const auto help = runRubble(dir, std::string(verb) + " --help");
        ASSERT_EQ(help.exit_code, 0) << verb << ": " << help.err;
        EXPECT_TRUE(contains(help.out, "-o,--out")) << verb << ":\n" << help.out;
        EXPECT_TRUE(contains(help.out, "-q,--quiet")) << verb << ":\n" << help.out;
        EXPECT_FALSE(contains(help.out, "--no-plot ")) << verb << ": the one spelling is --no-plots";
    }
    EXPECT_TRUE(contains(runRubble(dir, "campaign --help").out, "-j,--jobs"));
    // The old spelling is refused and names the new one.
    const auto old = runRubble(dir, "mesh --no-plot -o " + quoted((dir / "m").string()));
    EXPECT_EQ(old.exit_code, 2);
    EXPECT_TRUE(contains(old.err, "--no-plots")) << old.err;
    EXPECT_FALSE(fs::exists(dir / "m"));
}

TEST(CliIdentity, PlotScriptsRefuseAFileOfAnotherFormatNamingTheBuildThatWroteIt) {
    const fs::path dir = freshFolder();
    const fs::path run = dir / "run";
    fs::create_directories(run);
    {
        const hid_t f = H5Fcreate((run / "timeseries.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
        ASSERT_GE(f, 0);
        for (const auto& [name, value] : {std::pair{"format", "rubble-timeseries-9"}, std::pair{"rubble_version", "9.1.0"},
                                          std::pair{"rubble_commit", "abcdefabcdef"}})
            EXPECT_TRUE(writeStringAttribute(f, name, value)) << name;
        H5Fclose(f);
    }
    const std::string cmd = quoted(RUBBLE_PLOT_PYTHON) + " " + quoted(std::string(RUBBLE_SOURCE_DIR) + "/scripts/plots/plot_run.py") +
                            " " + quoted(run.string()) + " > " + quoted((dir / "plot.txt").string()) + " 2>&1";
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 2);
    const std::string said = readText(dir / "plot.txt");
    EXPECT_TRUE(contains(said, "format \"rubble-timeseries-9\" is not one this script reads (\"rubble-timeseries-1\")")) << said;
    EXPECT_TRUE(contains(said, "written by rubble 9.1.0 (commit abcdefabcdef)")) << said;
    EXPECT_FALSE(fs::exists(run / "run.png"));
}

TEST(CliIdentity, ProgressGoesToStderrAndResultsToStdout) {
    // A terminal on stderr (script(1) gives the command a pseudo-terminal), stdout into a file.
    if (std::system("command -v script >/dev/null 2>&1") != 0) GTEST_SKIP() << "script(1) is not installed";
    const fs::path dir = freshFolder();
    const std::string run = quoted(RUBBLE_BINARY) + " run " + quoted(kPacking) +
                            " --set particles.count=2000 --set simulation.end_time=0.3 -o " + quoted((dir / "run").string()) +
                            " > " + quoted((dir / "stdout.txt").string());
    // The command in double quotes: its paths are single-quoted.
    const std::string cmd = "script -qec \"" + run + "\" " + quoted((dir / "terminal.txt").string()) + " > /dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << readText(dir / "terminal.txt");
    const std::string terminal = readText(dir / "terminal.txt"), out = readText(dir / "stdout.txt");
    EXPECT_TRUE(contains(terminal, "steps/s")) << "the progress bar on the terminal:\n" << terminal;
    EXPECT_TRUE(contains(out, "rubble run: 2000 particles")) << out;
    EXPECT_FALSE(contains(out, "\r")) << "no progress on stdout: " << out;
}

}  // namespace
