// `rubble material-test` contracts against the built executable: the CSV columns, one row per
// increment, MAT_003's yield and hardening in uniaxial tension, CSCM's strength and fracture energy from
// --fc and --aggregate-size (cscmDefaults), the plot, and refusals (exit 2, one stderr line naming the option).
#include "cli/cli_support.hpp"
#include "rubble/materials/cscm_concrete.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

using namespace rubble::test;
namespace fs = std::filesystem;


TEST(CliMaterialTest, SteelUniaxialTensionWritesTheContractColumns) {
    const fs::path dir = freshFolder();
    const CliResult r = runRubble(dir, "material-test --material steel --path uniaxial-tension --out f.csv");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::string header;
    const auto rows = readCsv(dir / "f.csv", header);
    EXPECT_EQ(header, "time,strain,stress,pressure,damage");
    ASSERT_EQ(rows.size(), 200u);  // default --increments
    for (const auto& row : rows) ASSERT_EQ(row.size(), 5u);
    // Quasi-static by default: bilinear with sigma0 = 455.7 MPa and E_t = 2000 MPa up to eps = 0.02.
    const auto& last = rows.back();
    EXPECT_NEAR(last[1], 0.02, 1e-12);
    EXPECT_NEAR(last[2], 455.7e6 + 2000e6 * (0.02 - 455.7e6 / 200e9), 1e3);
    EXPECT_NEAR(last[3], -last[2] / 3.0, 1e3);
    EXPECT_EQ(last[4], 0.0);
    EXPECT_NEAR(last[0], 1.0, 1e-12);  // pseudo-time
    EXPECT_TRUE(fs::exists(dir / "f.png"));
    EXPECT_TRUE(contains(r.out, "steel"));
}

TEST(CliMaterialTest, StrainRateRaisesTheYieldByCowperSymonds) {
    const fs::path dir = freshFolder();
    const CliResult r = runRubble(dir, "material-test --material steel --path uniaxial-tension --strain-rate 10 "
                                       "--max-strain 0.01 --increments 100 --no-plots --quiet --out f.csv");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::string header;
    const auto rows = readCsv(dir / "f.csv", header);
    ASSERT_EQ(rows.size(), 100u);
    EXPECT_NEAR(rows.back()[0], 0.01 / 10.0, 1e-12);  // time = strain / rate
    // Well above the quasi-static curve (factor 1.76 at 10 /s on the isochoric plastic flow).
    EXPECT_GT(rows.back()[2], 1.6 * 455.7e6);
    EXPECT_FALSE(fs::exists(dir / "f.png"));
}

TEST(CliMaterialTest, EveryPathRunsForEveryMaterial) {
    const fs::path dir = freshFolder();
    for (const char* material : {"elastic", "steel", "cscm"})
        for (const char* path : {"uniaxial-compression", "uniaxial-tension", "uniaxial-strain", "hydrostatic", "triaxial",
                                 "shear", "cyclic"}) {
            const CliResult r = runRubble(dir, std::string("material-test --quiet --no-plots --increments 20 --material ") +
                                                   material + " --path " + path + " --confinement 1e8 --out x.csv");
            ASSERT_EQ(r.exit_code, 0) << material << " " << path << ": " << r.err;
            std::string header;
            const auto rows = readCsv(dir / "x.csv", header);
            const std::size_t expected = std::string(path) == "triaxial" ? 22u : std::string(path) == "cyclic" ? 80u : 20u;
            EXPECT_EQ(rows.size(), expected) << material << " " << path;
        }
}

TEST(CliMaterialTest, CscmUniaxialCompressionPeaksAtTheSurfaceStrengthAndSoftens) {
    // f'c = 28 MPa defaults: the generated surface (with its initial cap) gives 28.0 MPa in TXC.
    const fs::path dir = freshFolder();
    const CliResult r = runRubble(dir, "material-test --quiet --no-plots --material cscm --path uniaxial-compression "
                                       "--max-strain 0.006 --out c.csv");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::string header;
    const auto rows = readCsv(dir / "c.csv", header);
    double peak = 0.0;
    for (const auto& row : rows) peak = std::min(peak, row[2]);
    EXPECT_NEAR(peak / -28.0e6, 1.0, 0.03);
    EXPECT_GT(rows.back()[2], 0.5 * peak);  // softened to less than half the peak
    EXPECT_GT(rows.back()[4], 0.5);          // with damage
}

TEST(CliMaterialTest, CscmFcSetsTheDefaultParametersAndTheirStrength) {
    // --fc 40e6: the 40 MPa default set; its TXC surface with the initial cap implies q with
    // q / sqrt(3) = Ff(q) sqrt(Fc(q)) (39.9 MPa), well above the 28 MPa set's 28.0 MPa.
    using namespace rubble::materials;
    const CscmParameters p = cscmDefaults(40.0, 19.0, 2400.0);
    const CscmConcrete m(p);
    const cscm::Cap c0 = cscm::cap(p, m.kappa0(), m.kappa0());
    auto g = [&](double q) { return q / std::sqrt(3.0) - cscm::shearSurface(p, q) * std::sqrt(std::max(0.0, cscm::capFunction(q, c0))); };
    double lo = 1e6, hi = 100e6;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        if ((g(mid) > 0.0) == (g(lo) > 0.0)) lo = mid; else hi = mid;
    }
    const double implied = 0.5 * (lo + hi);
    const fs::path dir = freshFolder();
    const CliResult r = runRubble(dir, "material-test --no-plots --material cscm --fc 40e6 --path uniaxial-compression "
                                       "--max-strain 0.006 --out c.csv");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, "f'c 40 MPa"));
    std::string header;
    const auto rows = readCsv(dir / "c.csv", header);
    double peak = 0.0;
    for (const auto& row : rows) peak = std::min(peak, row[2]);
    EXPECT_NEAR(implied / 1e6, 39.9, 0.1);
    EXPECT_NEAR(-peak, implied, 0.03 * implied);
}

TEST(CliMaterialTest, CscmAggregateSizeSetsTheCompressiveFractureEnergy) {
    // Crack band: element size (0.1 m) times the whole area under sigma-eps is G_fc of the set (Dagg 32 mm).
    const double gfc = rubble::materials::cscmDefaults(28.0, 32.0, 2400.0).gfc;
    const fs::path dir = freshFolder();
    const CliResult r = runRubble(dir, "material-test --quiet --no-plots --material cscm --aggregate-size 0.032 "
                                       "--path uniaxial-compression --max-strain 0.03 --increments 3000 --out c.csv");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::string header;
    const auto rows = readCsv(dir / "c.csv", header);
    double work = 0.0, strain = 0.0, stress = 0.0;
    for (const auto& row : rows) {
        work += 0.5 * (stress + row[2]) * (row[1] - strain);
        strain = row[1], stress = row[2];
    }
    EXPECT_GT(rows.back()[4], 0.99);
    EXPECT_NEAR(0.1 * work, gfc, 0.05 * gfc);
}

TEST(CliMaterialTest, ElasticUniaxialStressHasSlopeE) {
    const fs::path dir = freshFolder();
    ASSERT_EQ(runRubble(dir, "material-test --quiet --no-plots --material elastic --path uniaxial-compression "
                             "--max-strain 0.001 --increments 10 --out e.csv")
                  .exit_code,
              0);
    std::string header;
    const auto rows = readCsv(dir / "e.csv", header);
    EXPECT_NEAR(rows.back()[1], -0.001, 1e-15);
    EXPECT_NEAR(rows.back()[2], -200e9 * 0.001, 1.0);
}

TEST(CliMaterialTest, RefusesUnknownMaterial) {
    expectRefused(runRubble(freshFolder(), "material-test --material unobtainium --path uniaxial-tension --out f.csv"),
                  {"--material"});
}

TEST(CliMaterialTest, RefusesUnknownPath) {
    expectRefused(runRubble(freshFolder(), "material-test --material steel --path sideways --out f.csv"), {"--path"});
}

TEST(CliMaterialTest, RefusesNegativeStrainRate) {
    expectRefused(runRubble(freshFolder(), "material-test --material steel --path shear --strain-rate -1 --out f.csv"),
                  {"--strain-rate", "-1"});
}

TEST(CliMaterialTest, RefusesNonPositiveSizesAndStrains) {
    expectRefused(runRubble(freshFolder(), "material-test --material steel --element-size 0 --out f.csv"), {"--element-size"});
    expectRefused(runRubble(freshFolder(), "material-test --material steel --max-strain -0.1 --out f.csv"), {"--max-strain"});
    expectRefused(runRubble(freshFolder(), "material-test --material steel --path triaxial --confinement -5 --out f.csv"),
                  {"--confinement"});
    expectRefused(runRubble(freshFolder(), "material-test --material steel --increments 0 --out f.csv"), {"--increments"});
}

TEST(CliMaterialTest, RefusesConcreteOptionsOutsideTheFitsOrForOtherMaterials) {
    expectRefused(runRubble(freshFolder(), "material-test --material cscm --fc 10e6 --out f.csv"), {"--fc", "1e+07", "20-58 MPa"});
    expectRefused(runRubble(freshFolder(), "material-test --material cscm --fc 60e6 --out f.csv"), {"--fc"});
    expectRefused(runRubble(freshFolder(), "material-test --material steel --fc 40e6 --out f.csv"), {"--fc", "cscm"});
    expectRefused(runRubble(freshFolder(), "material-test --material cscm --aggregate-size 0 --out f.csv"),
                  {"--aggregate-size"});
    expectRefused(runRubble(freshFolder(), "material-test --material elastic --aggregate-size 0.01 --out f.csv"),
                  {"--aggregate-size", "cscm"});
}
