// Building impact: [sample] and [relaxation] keys, the dynamic-relaxation stage, and the damage
// indicators of PAPER §9 measured at every output frame.
#include "rubble/app/impact_scene.hpp"

#include "rubble/engine/number_text.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace rubble::app {

ImpactSample readSample(TableReader t) {
    ImpactSample s;
    s.given = t.has("v") || t.has("h") || t.has("rho");
    s.v = t.number("v", 0.0, Range::nonNegative());
    s.h = t.number("h", 0.0, Range::nonNegative());
    s.rho = t.number("rho", 0.0, Range::nonNegative());
    t.finish();
    return s;
}

RelaxationSettings readRelaxation(TableReader t) {
    RelaxationSettings r;
    r.time = t.number("time", r.time, Range::nonNegative());
    r.mass_damping = t.number("mass_damping", r.mass_damping, Range::positive());
    r.tolerance = t.number("tolerance", r.tolerance, {0.0, 1.0, true, true});
    r.residual = t.number("residual", r.residual, {0.0, 1.0, true, true});
    t.finish();
    return r;
}

namespace {

/// Follows the kinetic energy of the relaxation; stops the run once it fell below the tolerance of
/// its peak (after the peak).
struct RelaxationWatch final : OutputSink {
    double peak = 0.0, last = 0.0;
    void frame(const Scene&, const OutputFrame& f) override {
        last = f.energy.kinetic();
        peak = std::max(peak, last);
    }
};

/// RMS over the free node components of the out-of-balance force (FeNodes::f: gravity, element
/// and tie forces of the last step) over the RMS of the weight on the same components.
double outOfBalance(const FeMesh& mesh, const Vec3& gravity) {
    const FeNodes& n = mesh.nodes;
    double residual = 0.0, weight = 0.0;
    for (std::size_t k = 0; k < n.size(); ++k) {
        if (n.orphan[k] || !(n.mass[k] > 0.0)) continue;
        for (int i = 0; i < 3; ++i) {
            if (n.prescribed[k] & (1u << i)) continue;
            residual += n.f[k][i] * n.f[k][i];
            const double w = n.mass[k] * gravity[i];
            weight += w * w;
        }
    }
    return weight > 0.0 ? std::sqrt(residual / weight) : 0.0;
}

}  // namespace

RelaxationResult relaxUnderGravity(Scene& scene, const RelaxationSettings& settings) {
    RelaxationResult result;
    if (!(settings.time > 0.0) || scene.mesh.empty()) return result;
    result.ran = true;
    Scene fe;
    fe.name = scene.name + " (relaxation)";
    fe.settings = scene.settings;
    fe.settings.output_interval = std::min(1e-3, settings.time / 20.0);
    fe.mesh = std::move(scene.mesh);
    const double damping = fe.mesh.settings.mass_damping;
    fe.mesh.settings.mass_damping = settings.mass_damping;
    const auto start = std::chrono::steady_clock::now();
    RelaxationWatch watch;
    try {
        Simulation sim(fe);
        // One output interval at a time: stop once the kinetic energy is down to the tolerance of its
        // peak and the out-of-balance force to the residual tolerance of the weight.
        while (fe.time < settings.time * (1.0 - 1e-12)) {
            fe.settings.end_time = std::min(settings.time, fe.time + fe.settings.output_interval);
            const RunOutcome out = sim.run(watch);
            result.steps += out.steps;
            if (!out.stable)
                throw SceneRefused("relaxation.time", "relaxation.time: the building went unstable under its own weight: " + out.reason);
            if (watch.peak > 0.0 && watch.last < settings.tolerance * watch.peak &&
                outOfBalance(fe.mesh, fe.settings.gravity) < settings.residual) {
                result.converged = true;
                break;
            }
        }
    } catch (...) {
        scene.mesh = std::move(fe.mesh);
        throw;
    }
    result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    result.time = fe.time;
    result.kinetic_ratio = watch.peak > 0.0 ? watch.last / watch.peak : 0.0;
    FeMesh& mesh = fe.mesh;
    result.residual = outOfBalance(mesh, fe.settings.gravity);
    for (std::size_t n = 0; n < mesh.nodes.size(); ++n) {
        result.max_displacement = std::max(result.max_displacement, (mesh.nodes.x[n] - mesh.nodes.x0[n]).norm());
        mesh.nodes.v[n].setZero();
    }
    for (Vec3& w : mesh.beams.rotations.angular_velocity) w.setZero();
    mesh.settings.mass_damping = damping;
    scene.mesh = std::move(mesh);
    return result;
}

const io::MeshNodeSet* BuildingMonitors::find(const std::string& name) const {
    for (const io::MeshNodeSet& s : sets)
        if (s.name == name) return &s;
    return nullptr;
}

DamageIndicators::DamageIndicators(const BuildingMonitors& monitors, const FeMesh& mesh) : reference_(mesh.nodes.x) {
    const auto need = [&](const std::string& name) -> const io::MeshNodeSet& {
        const io::MeshNodeSet* s = monitors.find(name);
        if (!s || s->nodes.empty()) throw std::invalid_argument("the building has no node set '" + name + "'");
        return *s;
    };
    const auto nodes = [](const io::MeshNodeSet& s) { return std::vector<Index>(s.nodes.begin(), s.nodes.end()); };
    const std::size_t storeys = monitors.floor_levels.size() - 1;
    for (std::size_t s = 0; s <= storeys; ++s) floors_.push_back(nodes(need("rear_column_floor_" + std::to_string(s))));
    for (std::size_t s = 0; s < storeys; ++s) storey_heights_.push_back(monitors.floor_levels[s + 1] - monitors.floor_levels[s]);
    wall_foot_ = nodes(need("wall_foot"));
    column_foot_ = nodes(need("column_foot"));
    for (const char* line : {"line_A", "line_B", "line_C"}) lines_.push_back({line, nodes(need(line))});
    max_drift_.assign(storeys, 0.0);
}

std::vector<std::string> DamageIndicators::seriesNames() const {
    std::vector<std::string> names;
    for (std::size_t s = 0; s < storey_heights_.size(); ++s) names.push_back("response/drift_ratio_storey_" + std::to_string(s));
    for (const char* n : {"response/d_wall", "response/d_column", "response/eroded_elements", "response/impact_force"})
        names.push_back(n);
    for (const Line& l : lines_)
        for (std::size_t k = 0; k < l.nodes.size(); ++k)
            for (const char* c : {"u_x", "u_y", "u_z"}) names.push_back(l.series(k, c));
    return names;
}

void DamageIndicators::describe(io::TimeseriesWriter& ts) const {
    for (std::size_t s = 0; s < storey_heights_.size(); ++s)
        ts.describe("response/drift_ratio_storey_" + std::to_string(s), "meaning",
                    "rear column: (mean u_x at floor " + std::to_string(s + 1) + " - at floor " + std::to_string(s) + ") / storey height");
    ts.describe("response/d_wall", "meaning", "largest displacement among the first-hit wall's foot nodes, m");
    ts.describe("response/d_column", "meaning", "largest displacement among the first-hit column's foot nodes, m");
    ts.describe("response/eroded_elements", "meaning", "eroded hexahedra");
    ts.describe("response/impact_force", "meaning", "force of the particles on the mesh along +x, N");
    for (const Line& l : lines_)
        for (std::size_t k = 0; k < l.nodes.size(); ++k)
            for (const char* c : {"u_x", "u_y", "u_z"}) ts.describe(l.series(k, c), "z", numberText(reference_[l.nodes[k]].z()));
}

void DamageIndicators::appendRow(const Scene& scene, const OutputFrame& frame, std::vector<double>& row) {
    const FeNodes& n = scene.mesh.nodes;
    const auto u = [&](Index k) { return Vec3(n.x[k] - reference_[k]); };
    const auto mean_ux = [&](const std::vector<Index>& set) {
        double sum = 0.0;
        for (Index k : set) sum += u(k).x();
        return sum / static_cast<double>(set.size());
    };
    for (std::size_t s = 0; s < storey_heights_.size(); ++s) {
        const double drift = (mean_ux(floors_[s + 1]) - mean_ux(floors_[s])) / storey_heights_[s];
        max_drift_[s] = std::max(max_drift_[s], std::abs(drift));
        row.push_back(drift);
    }
    const auto foot = [&](const std::vector<Index>& set) {
        double d = 0.0;
        for (Index k : set)
            if (!n.orphan[k]) d = std::max(d, u(k).norm());
        return d;
    };
    const double d_wall = foot(wall_foot_), d_column = foot(column_foot_);
    max_d_wall_ = std::max(max_d_wall_, d_wall);
    max_d_column_ = std::max(max_d_column_, d_column);
    eroded_ = static_cast<std::size_t>(std::count(scene.mesh.hexahedra.alive.begin(), scene.mesh.hexahedra.alive.end(), 0));
    double force = 0.0;
    for (const WallForce& w : frame.mesh_contact) force += w.resultant.x();
    peak_force_ = std::max(peak_force_, force);
    row.insert(row.end(), {d_wall, d_column, static_cast<double>(eroded_), force});
    for (const Line& l : lines_)
        for (Index k : l.nodes) {
            const Vec3 d = u(k);
            row.insert(row.end(), {d.x(), d.y(), d.z()});
        }
}

nlohmann::json DamageIndicators::finish(const Scene&, const std::filesystem::path&) {
    const double drift = max_drift_.empty() ? 0.0 : *std::max_element(max_drift_.begin(), max_drift_.end());
    return {{"drift_ratio_rear", drift},
            {"drift_ratio_by_storey", max_drift_},
            {"d_wall", max_d_wall_},
            {"d_column", max_d_column_},
            {"eroded_elements", eroded_},
            {"peak_impact_force", peak_force_}};
}

}  // namespace rubble::app
