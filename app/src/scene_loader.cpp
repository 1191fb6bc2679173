// Scene loading: the TOML schema of docs/scenes.md, validated key by key, turned into an
// engine Scene (particles generated or read, walls, contact table, settings).
#include "rubble/app/scene_loader.hpp"

#include "rubble/app/building_scene.hpp"

#include "rubble/app/toml_reader.hpp"
#include "rubble/geometry/box_packing.hpp"
#include "rubble/geometry/debris_block.hpp"

#include <cmath>
#include <optional>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

namespace rubble::app {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string fmt(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

void readSimulation(TableReader t, SimulationSettings& s) {
    s.end_time = t.number("end_time", s.end_time, Range::positive());
    s.dt_fixed = t.number("dt", 0.0, Range::nonNegative());
    s.dt_safety = t.number("dt_safety", s.dt_safety, {0.0, 1.0, true, false});
    s.output_interval = t.number("output_interval", s.output_interval, Range::positive());
    s.gravity = t.vector3("gravity", s.gravity);
    s.skin = t.number("skin", 0.0, Range::nonNegative());
    s.max_overlap_ratio = t.number("max_overlap_ratio", s.max_overlap_ratio, {0.0, 1.0, true, false});
    s.max_energy_growth = t.number("max_energy_growth", s.max_energy_growth, Range::positive());
    s.max_energy_loss = t.number("max_energy_loss", s.max_energy_loss, Range::positive());
    t.finish();
}

void readOutput(TableReader t, OutputSettings& o) {
    o.fields = t.boolean("fields", o.fields);
    o.fields_interval = t.number("fields_interval", 0.0, Range::nonNegative());
    o.final_particles = t.boolean("final_particles", o.final_particles);
    o.particle_forces = t.boolean("particle_forces", o.particle_forces);
    o.contact_network = t.boolean("contact_network", o.contact_network);
    o.wall_meshes = t.boolean("wall_meshes", o.wall_meshes);
    o.eroded_elements = t.boolean("eroded_elements", o.eroded_elements);
    const std::pair<const char*, bool> extras[] = {{"particle_forces", o.particle_forces},
                                                   {"contact_network", o.contact_network},
                                                   {"wall_meshes", o.wall_meshes},
                                                   {"eroded_elements", o.eroded_elements}};
    for (const auto& [key, on] : extras)
        if (on && !o.fields) t.fail(key, "true", "adds to the fields snapshots: needs output.fields = true");
    t.finish();
}

/// The [output] extras that the scene has nothing to show for are refused.
void checkOutputExtras(const LoadedScene& out) {
    const OutputSettings& o = out.output;
    const Scene& s = out.scene;
    const auto refuse = [&](const char* key, const char* why) { throw sceneError(out.file, std::string("output.") + key, "true", why); };
    if (o.particle_forces && s.particles.size() == 0) refuse("particle_forces", "the scene has no particles");
    if (o.contact_network && s.particles.size() == 0) refuse("contact_network", "the scene has no particles");
    if (o.wall_meshes && s.walls.empty()) refuse("wall_meshes", "the scene has no walls");
    if (o.eroded_elements && s.mesh.empty()) refuse("eroded_elements", "the scene has no finite-element mesh");
}

/// Contact keys shared by [contact] and each wall; `base` supplies what is not given.
ContactPairParameters readContact(TableReader& t, const ContactPairParameters& base) {
    ContactPairParameters p = base;
    p.norm_k = t.number("norm_k", base.norm_k, Range::positive());
    p.shear_k = t.number("shear_k", base.shear_k, Range::nonNegative());
    p.kn_absolute = t.number("kn", base.kn_absolute, Range::nonNegative());
    p.damping_normal = t.number("damping_normal", base.damping_normal, {0.0, 1.0, false, true});
    p.damping_tangential = t.number("damping_tangential", base.damping_tangential, {0.0, 1.0, false, true});
    p.friction = t.number("friction", base.friction, Range::nonNegative());
    p.rolling_friction = t.number("rolling_friction", base.rolling_friction, Range::nonNegative());
    p.clip_tension = t.boolean("clip_tension", base.clip_tension);
    return p;
}

/// [coupling]: the particles' contact with the mesh. Friction, damping, ShearK and the no-tension clip
/// default to the particles' own [contact] values; the stiffness is the penalty rule's (Eq. 22 and
/// the soft constraint), so norm_k, kn and rolling_friction have no meaning here and are refused.
/// `mesh_default`: the mesh contact's parameters where [coupling] does not set them (the particles'
/// own, or the flume barrier's friction).
void readCoupling(TableReader t, Scene& s, const ContactPairParameters& mesh_default) {
    for (const char* key : {"norm_k", "kn", "rolling_friction"})
        if (t.has(key))
            t.fail(key, "", "the mesh contact's stiffness is the penalty rule's: set coupling.slsfac and coupling.sofscl instead");
    CouplingSettings& c = s.coupling;
    c.enabled = t.boolean("enabled", c.enabled);
    c.rebar = t.boolean("rebar", c.rebar);
    c.penalty.slsfac = t.number("slsfac", c.penalty.slsfac, Range::positive());
    c.penalty.sofscl = t.number("sofscl", c.penalty.sofscl, {0.0, 1.0, true, false});
    c.node_skin = t.number("node_skin", c.node_skin, Range::nonNegative());
    ContactPairParameters mesh = mesh_default;
    mesh.rolling_friction = 0.0;
    mesh.friction = t.number("friction", mesh.friction, Range::nonNegative());
    mesh.damping_normal = t.number("damping_normal", mesh.damping_normal, {0.0, 1.0, false, true});
    mesh.damping_tangential = t.number("damping_tangential", mesh.damping_tangential, {0.0, 1.0, false, true});
    mesh.shear_k = t.number("shear_k", mesh.shear_k, Range::nonNegative());
    mesh.clip_tension = t.boolean("clip_tension", mesh.clip_tension);
    t.finish();
    if (s.particles.size() > 0 && !s.mesh.empty()) s.setMeshContact(mesh);
}

struct ParticleMaterial {
    double density, young, poisson;
};

std::vector<std::vector<double>> readCsv(const std::string& scene_file, const std::string& key, const std::string& path,
                                         std::vector<std::string>& header) {
    std::ifstream in(path);
    if (!in) throw sceneError(scene_file, key, "\"" + path + "\"", "cannot open the file");
    std::string line;
    std::getline(in, line);
    std::stringstream hs(line);
    for (std::string h; std::getline(hs, h, ',');) header.push_back(h);
    std::vector<std::vector<double>> rows;
    std::size_t line_no = 1;
    while (std::getline(in, line)) {
        ++line_no;
        if (line.empty()) continue;
        std::vector<double> row;
        std::stringstream ls(line);
        for (std::string cell; std::getline(ls, cell, ',');) {
            char* end = nullptr;
            const double v = std::strtod(cell.c_str(), &end);
            while (end && (*end == ' ' || *end == '\r')) ++end;
            if (cell.empty() || end == cell.c_str() || *end != '\0' || !std::isfinite(v))
                throw sceneError(scene_file, key, "\"" + path + "\"",
                                 "line " + std::to_string(line_no) + ": '" + cell + "' is not a finite number");
            row.push_back(v);
        }
        if (row.size() != header.size())
            throw sceneError(scene_file, key, "\"" + path + "\"", "line " + std::to_string(line_no) + " has " +
                                                                 std::to_string(row.size()) + " values for " +
                                                                 std::to_string(header.size()) + " columns");
        rows.push_back(std::move(row));
    }
    return rows;
}

/// Region of generated particles, for walls that fit themselves to it.
struct Region {
    Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
    bool defined = false;
};

/// particles.source = "debris_block": the debris block of PAPER §8 (3 m long, the building's width,
/// height sample.h, bulk density sample.rho, speed sample.v) against the building's impact face
/// (x = 0), on a ground plane at the foundation's top (z = 0), densely packed.
void addDebrisBlock(TableReader& t, TableReader debris, LoadedScene& out, double kappa, const geometry::BuildingLayout* layout,
                    ContactPairParameters ground_contact) {
    if (!layout) t.fail("source", "\"debris_block\"", "needs the scene's [building] (the block is placed against its impact face)");
    if (!out.sample.given) t.fail("source", "\"debris_block\"", "needs the [sample] table (v, h, rho)");
    for (const char* key : {"density", "velocity", "count"})
        if (t.has(key)) t.fail(key, "", "the debris block takes its density and speed from [sample] (rho, v) and fills its box");
    geometry::DebrisBlockSpec spec;
    spec.h = out.sample.h;
    spec.v = out.sample.v;
    spec.rho = out.sample.rho;
    spec.width = layout->spec.width;
    spec.impact_face_x = layout->envelope.lo.x();
    spec.ground_z = 0.0;
    spec.d_min = t.number("d_min", spec.d_min, Range::positive());
    spec.d_max = t.number("d_max", std::max(spec.d_max, spec.d_min), Range::positive());
    spec.solid_fraction = t.number("solid_fraction", spec.solid_fraction, {0.0, 0.6, true, false});
    spec.seed = static_cast<std::uint64_t>(t.integer("seed", 1, 0, std::numeric_limits<long long>::max()));
    spec.length = debris.number("length", spec.length, Range::positive());
    if (debris.has("gap")) spec.gap = debris.number("gap", 0.0, Range::nonNegative());
    ground_contact.friction = debris.number("ground_friction", ground_contact.friction, Range::nonNegative());
    debris.finish();
    geometry::DebrisBlock block;
    try {
        block = geometry::debrisBlock(spec);
    } catch (const std::invalid_argument& e) {
        const std::string what = e.what();
        const std::string key = what.substr(0, what.find(' '));
        throw sceneError(out.file, key.rfind("sample.", 0) == 0 || key.rfind("particles.", 0) == 0 ? key : "particles.source", "", what);
    }
    Particles& p = out.scene.particles;
    for (std::size_t i = 0; i < block.packing.centres.size(); ++i)
        p.add(block.packing.centres[i], block.velocities[i], block.packing.radii[i], block.particle_density, kappa, 0);
    out.generated_solid_fraction = block.packing.solid_fraction;
    out.generated_bulk_density = spec.rho;
    const Index ground = out.scene.addWall("ground", ground_contact);
    out.scene.walls.addPlane(ground, block.ground.point, block.ground.normal);
}

void readParticles(TableReader t, LoadedScene& out, Region& region, TableReader debris, const geometry::BuildingLayout* layout,
                   const std::optional<FlumeSettings>& flume, const ContactPairParameters& particle_contact) {
    Particles& p = out.scene.particles;
    const std::string file = out.file;
    ParticleMaterial mat;
    mat.density = t.number("density", 2650.0, Range::positive());
    mat.young = t.number("young", 5.0e9, Range::positive());
    mat.poisson = t.number("poisson", 0.25, Range::open(-1.0, 0.5));
    const double kappa = bulkModulus(mat.young, mat.poisson);
    const Eigen::Vector3d velocity = t.vector3("velocity", Eigen::Vector3d::Zero());
    const std::string source = t.string("source", "generate", {"generate", "file", "list", "debris_block", "flume"});
    if (flume && source != "flume") t.fail("source", "\"" + source + "\"", "a scene with [flume] takes its particles from it: particles.source = \"flume\"");
    if (!flume && source == "flume") t.fail("source", "\"flume\"", "needs the scene's [flume] table");
    const auto addAll = [&](const std::vector<Eigen::Vector3d>& x, const std::vector<double>& r,
                            const std::vector<Eigen::Vector3d>& v) {
        for (std::size_t i = 0; i < x.size(); ++i) p.add(x[i], v.empty() ? velocity : v[i], r[i], mat.density, kappa, 0);
    };
    if (source != "debris_block") debris.finish();  // [debris] keys belong to the debris block only
    if (source == "debris_block") {
        addDebrisBlock(t, debris, out, kappa, layout, particle_contact);
    } else if (source == "flume") {
        out.flume = addFlume(*flume, t, out.scene, particle_contact, kappa);
        out.generated_solid_fraction = flume->spec.bulk_density / flume->spec.particle_density;
        out.generated_bulk_density = flume->spec.bulk_density;
    } else if (source == "list") {
        const auto x = t.vectorList("positions");
        const auto r = t.numberList("radii", Range::positive());
        const auto v = t.vectorList("velocities");
        if (x.empty()) t.fail("positions", "", "a list source needs at least one position");
        if (r.size() != x.size())
            t.fail("radii", std::to_string(r.size()) + " values", "needs one radius per position (" + std::to_string(x.size()) + ")");
        if (!v.empty() && v.size() != x.size())
            t.fail("velocities", std::to_string(v.size()) + " values", "needs one velocity per position or none");
        addAll(x, r, v);
    } else if (source == "file") {
        std::string path = t.string("file", "");
        if (path.empty()) t.fail("file", "", "source = \"file\" needs particles.file");
        if (std::filesystem::path(path).is_relative())  // relative to the scene file's folder
            path = (std::filesystem::path(file).parent_path() / path).lexically_normal().string();
        std::vector<std::string> header;
        const auto rows = readCsv(file, t.fullKey("file"), path, header);
        std::map<std::string, std::size_t> col;
        for (std::size_t c = 0; c < header.size(); ++c) col[header[c]] = c;
        for (const char* need : {"x", "y", "z", "r"})
            if (!col.count(need)) t.fail("file", "\"" + path + "\"", std::string("the CSV has no column '") + need + "'");
        const bool has_v = col.count("vx") && col.count("vy") && col.count("vz");
        for (std::size_t k = 0; k < rows.size(); ++k) {
            const auto& row = rows[k];
            if (!(row[col["r"]] > 0.0))
                t.fail("file", "\"" + path + "\"", "row " + std::to_string(k + 1) + " has a non-positive radius");
            const Eigen::Vector3d v = has_v ? Eigen::Vector3d(row[col["vx"]], row[col["vy"]], row[col["vz"]]) : velocity;
            p.add({row[col["x"]], row[col["y"]], row[col["z"]]}, v, row[col["r"]], mat.density, kappa, 0);
        }
        if (p.size() == 0) t.fail("file", "\"" + path + "\"", "the CSV holds no particles");
    } else {
        const double d_min = t.number("d_min", 0.01, Range::positive());
        const double d_max = t.number("d_max", d_min, Range::positive());
        if (d_max < d_min) t.fail("d_max", fmt(d_max), "must be >= particles.d_min (" + fmt(d_min) + ")");
        const long long count = t.integer("count", 0, 0, 50'000'000);
        std::optional<double> phi = t.optionalNumber("solid_fraction", {0.0, 0.6, true, false});
        if (auto bulk = t.optionalNumber("bulk_density", Range::positive())) {
            if (phi) t.fail("bulk_density", fmt(*bulk), "give solid_fraction or bulk_density, not both");
            phi = *bulk / mat.density;
            if (!(*phi > 0.0 && *phi <= 0.6))
                t.fail("bulk_density", fmt(*bulk), "implies a solid fraction of " + fmt(*phi) + " (must be in (0, 0.6])");
        }
        const std::string shape = t.string("region", "box", {"box", "auto"});
        geometry::BoxPackingSpec spec;
        spec.d_min = d_min;
        spec.d_max = d_max;
        spec.seed = static_cast<std::uint64_t>(t.integer("seed", 1, 0, std::numeric_limits<long long>::max()));
        spec.solid_fraction = phi.value_or(0.3);
        if (shape == "auto") {
            if (count <= 0) t.fail("count", std::to_string(count), "region = \"auto\" needs a positive particles.count");
            const double aspect = t.number("aspect", 1.0, Range::positive());
            const Eigen::Vector3d origin = t.vector3("region_min", Eigen::Vector3d::Zero());
            spec.lo = origin;
            spec.hi = origin + geometry::autoRegionSize(static_cast<std::size_t>(count), d_min, d_max, spec.solid_fraction, aspect);
        } else {
            spec.lo = t.vector3("region_min", Eigen::Vector3d::Zero());
            spec.hi = t.vector3("region_max", Eigen::Vector3d::Ones());
            for (int k = 0; k < 3; ++k)
                if (!(spec.hi[k] > spec.lo[k]))
                    t.fail("region_max", fmt(spec.hi[k]), "must exceed particles.region_min in every coordinate");
        }
        spec.count = static_cast<std::size_t>(count);
        if (count == 0 && !phi) t.fail("count", "0", "give particles.count, or solid_fraction / bulk_density to fill the region");
        geometry::SpherePacking packing;
        try {
            packing = geometry::packBox(spec);
        } catch (const std::runtime_error& e) {
            t.fail(count > 0 ? "count" : "solid_fraction", count > 0 ? std::to_string(count) : fmt(spec.solid_fraction), e.what());
        }
        addAll(packing.centres, packing.radii, {});
        out.generated_solid_fraction = packing.solid_fraction;
        out.generated_bulk_density = packing.solid_fraction * mat.density;
        region = {spec.lo, spec.hi, true};
    }
    t.finish();
}

void readWalls(std::vector<TableReader> tables, LoadedScene& out, const ContactPairParameters& particle_contact,
               const Region& region) {
    Scene& s = out.scene;
    std::map<std::string, std::size_t> names;
    for (std::size_t w = 0; w < s.walls.size(); ++w) names[s.walls.walls[w].name] = w;  // the debris block's ground
    for (std::size_t w = 0; w < tables.size(); ++w) {
        TableReader& t = tables[w];
        const std::string name = t.string("name", "wall" + std::to_string(w));
        if (names.count(name)) t.fail("name", "\"" + name + "\"", "another wall has this name");
        names[name] = w;
        const Eigen::Vector3d velocity = t.vector3("velocity", Eigen::Vector3d::Zero());
        const std::string type = t.string("type", "", {"plane", "box", "solid_box", "mesh"});
        if (type.empty()) t.fail("type", "", "each wall needs type = plane | box | solid_box | mesh");
        const Index id = s.addWall(name, readContact(t, particle_contact), velocity);
        if (type == "plane") {
            const Eigen::Vector3d normal = t.vector3("normal", Eigen::Vector3d::UnitZ());
            if (!(normal.norm() > 0.0)) t.fail("normal", "[0, 0, 0]", "must be non-zero");
            s.walls.addPlane(id, t.vector3("point", Eigen::Vector3d::Zero()), normal);
        } else if (type == "box" || type == "solid_box") {
            Eigen::Vector3d lo = t.vector3("min", Eigen::Vector3d::Zero());
            Eigen::Vector3d hi = t.vector3("max", Eigen::Vector3d::Ones());
            const bool fit = type == "box" && t.boolean("fit_particles", false);
            if (fit) {
                if (!region.defined) t.fail("fit_particles", "true", "needs generated particles (particles.source = \"generate\")");
                lo = region.lo;
                hi = region.hi;
            }
            for (int k = 0; k < 3; ++k)
                if (!(hi[k] > lo[k])) t.fail("max", fmt(hi[k]), "must exceed min in every coordinate");
            if (type == "box") s.walls.addBoxContainer(id, lo, hi, t.boolean("open_top", false));
            else s.walls.addSolidBox(id, lo, hi);
        } else {
            const auto vertices = t.vectorList("vertices");
            const auto triangles = t.indexTriples("triangles");
            if (triangles.empty()) t.fail("triangles", "", "a mesh wall needs at least one triangle");
            for (std::size_t k = 0; k < triangles.size(); ++k) {
                for (long long v : triangles[k])
                    if (v < 0 || static_cast<std::size_t>(v) >= vertices.size())
                        t.fail("triangles", "index " + std::to_string(v), "triangle " + std::to_string(k) + " refers past the " +
                                                                              std::to_string(vertices.size()) + " vertices");
                const auto& a = vertices[triangles[k][0]];
                const auto& b = vertices[triangles[k][1]];
                const auto& c = vertices[triangles[k][2]];
                if (!((b - a).cross(c - a).norm() > 0.0)) t.fail("triangles", "triangle " + std::to_string(k), "is degenerate");
                s.walls.addTriangle(id, a, b, c);
            }
        }
        t.finish();
    }
}

}  // namespace

namespace {

/// Overrides, validates and builds the scene whose table `out.resolved` holds.
LoadedScene buildScene(LoadedScene out, const std::filesystem::path& path, const std::vector<std::string>& overrides) {
    for (const auto& o : overrides) applyOverride(out.resolved, o, out.file);

    TableReader root(&out.resolved, "", out.file);
    out.scene.name = root.string("name", path.stem().string());
    root.string("description", "");
    readSimulation(root.table("simulation"), out.scene.settings);
    readOutput(root.table("output"), out.output);
    TableReader contact = root.table("contact");
    const ContactPairParameters particle_contact = readContact(contact, ContactPairParameters{});
    contact.finish();
    out.scene.contact_table = ContactTable(1, particle_contact);
    Region region;
    if (!root.has("particles") && !root.has("fem"))
        throw sceneError(out.file, "particles", "", "the scene needs a [particles] table, an [fem] mesh or both");
    out.sample = readSample(root.table("sample"));
    out.relaxation = readRelaxation(root.table("relaxation"));
    std::optional<io::MeshData> building;
    std::optional<geometry::BuildingLayout> layout;
    if (root.has("building") || root.has("mesh")) {
        TableReader b = root.table("building"), m = root.table("mesh");
        const geometry::BuildingSpec spec = readBuildingSpec(b);
        const double element_size = readElementSize(m);
        m.finish();
        const geometry::BuildingModel model = buildBuilding(spec, element_size, out.file);
        building = buildingMeshData(model);
        layout = model.layout;
        out.building.floor_levels = model.layout.floor_levels;
    }
    std::optional<FlumeSettings> flume;
    if (root.has("flume")) {
        if (root.table("simulation").has("gravity"))
            throw sceneError(out.file, "simulation.gravity", "", "the flume sets gravity (flume.gravity, straight down); leave simulation.gravity out");
        flume = readFlume(root.table("flume"));
    }
    if (root.has("particles"))
        readParticles(root.table("particles"), out, region, root.table("debris"), layout ? &*layout : nullptr, flume, particle_contact);
    else root.table("debris").finish();
    readWalls(root.tableArray("walls"), out, particle_contact, region);
    if (root.has("fem")) readFem(root.table("fem"), out.scene, building ? &*building : nullptr, out.building.sets);
    if (root.has("coupling") && (out.scene.particles.size() == 0 || out.scene.mesh.empty()))
        throw sceneError(out.file, "coupling", "", "couples particles with a mesh: the scene needs both [particles] and [fem]");
    readCoupling(root.table("coupling"), out.scene, out.flume ? out.flume->barrier_contact : particle_contact);
    out.monitors = readMonitors(root.tableArray("monitors"), out.scene.mesh);
    checkOutputExtras(out);
    root.finish();
    out.keys = root.keys().entries();
    return out;
}

}  // namespace

LoadedScene loadScene(const std::filesystem::path& path, const std::vector<std::string>& overrides) {
    LoadedScene out;
    out.file = path.string();
    if (!std::filesystem::exists(path)) throw SceneError(out.file + ": no such scene file");
    out.resolved = readTomlFile(out.file);
    return buildScene(std::move(out), path, overrides);
}

LoadedScene loadSceneText(std::string_view text, const std::filesystem::path& path, const std::vector<std::string>& overrides) {
    LoadedScene out;
    out.file = path.string();
    out.resolved = parseToml(text, out.file);
    return buildScene(std::move(out), path, overrides);
}

}  // namespace rubble::app
