// `rubble material-test --material NAME --path PATH --out FILE.csv [--strain-rate R] [--element-size H]
// [--max-strain E] [--increments N] [--confinement PA] [--cycles C] [--fc PA] [--aggregate-size M]
// [--no-plot] [--quiet]`: one integration point along a test path (material_test.hpp); the CSV, then
// FILE.png (stress-strain, damage). --fc and --aggregate-size set the cscm default set (cscmDefaults,
// physics.md §1.8) and are refused for other materials and outside its 20-58 MPa fits.
#include "rubble/app/material_test.hpp"
#include "rubble/app/plot_script.hpp"
#include "rubble/app/scene_error.hpp"
#include "rubble/app/subcommand.hpp"
#include "rubble/app/toml_reader.hpp"
#include "rubble/engine/io/atomic_file.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

namespace rubble::app {

namespace {

struct MaterialTestArguments {
    std::string material, out;
    MaterialTestPath path;
    MaterialTestConcrete concrete;
    bool fc_given = false, aggregate_size_given = false;
    bool no_plots = false, quiet = false;
};

constexpr auto number = formatNumber;

void checkArguments(const MaterialTestArguments& a) {
    const MaterialTestPath& p = a.path;
    if (a.out.empty()) throw sceneError("material-test", "--out", "", "needs the CSV file to write");
    if (!(p.strain_rate >= 0.0) || !std::isfinite(p.strain_rate))
        throw sceneError("material-test", "--strain-rate", number(p.strain_rate), "must be >= 0 (1/s; 0 = quasi-static)");
    if (!(p.element_size > 0.0) || !std::isfinite(p.element_size))
        throw sceneError("material-test", "--element-size", number(p.element_size), "must be > 0 (m)");
    if (!(p.max_strain > 0.0 && p.max_strain <= 1.0))
        throw sceneError("material-test", "--max-strain", number(p.max_strain), "must lie in (0, 1]");
    if (!(p.confinement >= 0.0) || !std::isfinite(p.confinement))
        throw sceneError("material-test", "--confinement", number(p.confinement), "must be >= 0 (Pa)");
    const MaterialTestConcrete& c = a.concrete;
    const bool concrete = materialTestTakesConcrete(a.material);
    if (a.fc_given && !concrete)
        throw sceneError("material-test", "--fc", number(c.fc), "applies to --material cscm only");
    if (a.aggregate_size_given && !concrete)
        throw sceneError("material-test", "--aggregate-size", number(c.aggregate_size), "applies to --material cscm only");
    if (!(c.fc >= 20e6 && c.fc <= 58e6))
        throw sceneError("material-test", "--fc", number(c.fc),
                         "must lie in [2e7, 5.8e7] Pa (20-58 MPa, the range of the CSCM default-parameter fits)");
    if (!(c.aggregate_size > 0.0) || !std::isfinite(c.aggregate_size))
        throw sceneError("material-test", "--aggregate-size", number(c.aggregate_size), "must be > 0 (m)");
}

int materialTestCommand(const MaterialTestArguments& a) {
    checkArguments(a);
    MaterialTestResult result;
    try {
        result = runMaterialTest(a.material, a.path, a.concrete);
    } catch (const std::invalid_argument& e) {
        throw SceneError(std::string("material-test: ") + e.what());
    }
    io::writeFileAtomically(a.out, materialTestCsv(result));
    const std::string png = std::filesystem::path(a.out).replace_extension(".png").string();
    const std::string name =
        materialTestTakesConcrete(a.material) ? a.material + " f'c " + number(a.concrete.fc / 1e6) + " MPa" : a.material;
    if (!a.no_plots) runPlotScript("plot_material_test.py", {a.out, png, name + ", " + a.path.path});
    if (!a.quiet) {
        double peak = 0.0;
        for (const auto& r : result.rows)
            if (std::abs(r.stress) > std::abs(peak)) peak = r.stress;
        std::cout << "rubble material-test: " << name << ", " << a.path.path << ", " << result.rows.size()
                  << " increments -> " << a.out << (a.no_plots ? "" : ", " + png) << "\n";
        std::printf("  peak stress %.6g Pa, final plastic strain %.6g%s", peak, result.plastic_strain,
                    result.eroded ? ", eroded" : "");
        if (result.unconverged > 0) std::printf(", %d increments short of the stress targets", result.unconverged);
        std::printf("\n");
        std::fflush(stdout);
    }
    return 0;
}

}  // namespace

Subcommand addMaterialTestCommand(CLI::App& app) {
    auto a = std::make_shared<MaterialTestArguments>();
    CLI::App* c = app.add_subcommand("material-test", "one integration point of a material along a test path (CSV + plot)");
    std::string names;
    for (const auto& name : materialTestMaterials()) names += (names.empty() ? "" : " | ") + name;
    c->add_option("--material", a->material, "material: " + names)->required()->check(CLI::IsMember(materialTestMaterials()));
    c->add_option("--path", a->path.path,
                  "uniaxial-compression | uniaxial-tension | uniaxial-strain | hydrostatic | triaxial | shear | cyclic "
                  "(default uniaxial-tension)")
        ->check(CLI::IsMember(materialTestPaths()));
    c->add_option("-o,--out", a->out, "CSV file (columns: time,strain,stress,pressure,damage); the plot goes next to it as .png")
        ->required();
    c->add_option("--strain-rate", a->path.strain_rate, "rate of the controlled strain, 1/s (default 0: quasi-static)");
    c->add_option("--element-size", a->path.element_size, "characteristic length, m (default 0.1)");
    c->add_option("--max-strain", a->path.max_strain, "final |strain| of the controlled component (default 0.02)");
    c->add_option("--increments", a->path.increments, "increments (default 200; cyclic: per quarter cycle)")
        ->check(CLI::Range(1, 10'000'000));
    c->add_option("--confinement", a->path.confinement, "triaxial confining pressure, Pa (default 0)");
    c->add_option("--cycles", a->path.cycles, "cyclic: full cycles (default 1)")->check(CLI::Range(1, 1000));
    CLI::Option* fc = c->add_option("--fc", a->concrete.fc,
                                    "cscm: compressive strength f'c, Pa, 20e6-58e6 (default 28e6; sets the default parameters)");
    CLI::Option* dagg = c->add_option("--aggregate-size", a->concrete.aggregate_size,
                                      "cscm: maximum aggregate size, m (default 0.019; sets the fracture energies)");
    addNoPlotsFlag(c, a->no_plots, "write the CSV only");
    c->add_flag("-q,--quiet", a->quiet, "no summary");
    return {c, [a, fc, dagg] {
                a->fc_given = fc->count() > 0;
                a->aggregate_size_given = dagg->count() > 0;
                return materialTestCommand(*a);
            }};
}

}  // namespace rubble::app
