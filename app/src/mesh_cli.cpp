// `rubble mesh [--set building.KEY=VALUE | mesh.element_size=H]... --out DIR [--no-plot] [--quiet]`:
// the study's building from parameters (PAPER.md §8) to DIR/mesh.h5 + mesh.xdmf (ParaView) +
// mesh_summary.json + mesh.png (front and side elevations, scripts/plots/plot_mesh.py), with counts
// by component and the mesh quality printed.
#include "rubble/app/building_scene.hpp"
#include "rubble/app/json_identity.hpp"
#include "rubble/app/plot_script.hpp"
#include "rubble/app/scene_error.hpp"
#include "rubble/app/scene_loader.hpp"
#include "rubble/app/subcommand.hpp"
#include "rubble/engine/io/atomic_file.hpp"
#include "rubble/engine/io/file_format.hpp"
#include "rubble/engine/io/mesh_file.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <memory>

namespace rubble::app {

namespace {

struct MeshArguments {
    std::vector<std::string> overrides;
    std::string out;
    bool no_plots = false, quiet = false;
};

int meshCommand(const MeshArguments& a) {
    const std::string source = "--set";
    toml::table root;
    for (const std::string& assignment : a.overrides) {
        const std::string key = assignment.substr(0, assignment.find('='));
        if (key.rfind("building.", 0) != 0 && key.rfind("mesh.", 0) != 0)
            throw sceneError(source, key, "", "rubble mesh takes building.* and mesh.* keys only");
        applyOverride(root, assignment, source);
    }
    TableReader top(&root, "", source);
    TableReader building = top.table("building"), mesh = top.table("mesh");
    const geometry::BuildingSpec spec = readBuildingSpec(building);
    const double element_size = readElementSize(mesh);
    mesh.finish();
    top.finish();
    const geometry::BuildingModel model = buildBuilding(spec, element_size, source);

    const std::filesystem::path dir(a.out);
    std::filesystem::create_directories(dir);
    io::writeMeshFile(dir / "mesh.h5", buildingMeshData(model), dir / "mesh.xdmf");
    nlohmann::json summary = buildingMeshSummary(model, element_size);
    stampIdentity(summary, io::kMeshSummaryFormat);
    io::writeFileAtomically(dir / "mesh_summary.json", summary.dump(2) + "\n");
    if (!a.no_plots) runPlotScript("plot_mesh.py", {(dir / "mesh.h5").string(), (dir / "mesh.png").string()});
    if (!a.quiet) {
        std::printf("rubble mesh: %zu hexahedra, %zu nodes, %zu rebar segments at element size %g m -> %s\n",
                    model.mesh.hexahedra.size(), static_cast<std::size_t>(summary["nodes"]),
                    model.rebar.segments.size(), element_size, (dir / "mesh.h5").c_str());
        std::printf("  %-10s %10s %12s\n", "component", "elements", "rebar (m)");
        for (const char* name : {"foundation", "column", "beam", "wall", "slab"})
            std::printf("  %-10s %10zu %12.2f\n", name, static_cast<std::size_t>(summary["elements_by_component"][name]),
                        static_cast<double>(summary["rebar_length_by_component"][name]));
        std::printf("  concrete %.6f m^3 (CGAL solid %.6f m^3); min scaled Jacobian %.4f, max aspect ratio %.3f, "
                    "edges %.4g..%.4g m; %.2f s\n",
                    model.mesh.volume(), model.solid_volume, model.quality.min_scaled_jacobian,
                    model.quality.max_aspect_ratio, model.quality.min_edge, model.quality.max_edge, model.seconds);
        std::fflush(stdout);
    }
    return 0;
}

}  // namespace

Subcommand addMeshCommand(CLI::App& app) {
    auto a = std::make_shared<MeshArguments>();
    CLI::App* c = app.add_subcommand("mesh", "the RC building from parameters: hexahedra, rebar, node sets (mesh.h5 + .xdmf)");
    c->add_option("--set", a->overrides, "building.KEY=VALUE or mesh.element_size=H (m, default 0.1); repeatable");
    c->add_option("-o,--out", a->out, "output directory (mesh.h5, mesh.xdmf, mesh_summary.json)")->required();
    addNoPlotsFlag(c, a->no_plots, "no mesh.png");
    c->add_flag("-q,--quiet", a->quiet, "no summary");
    return {c, [a] { return meshCommand(*a); }};
}

}  // namespace rubble::app
