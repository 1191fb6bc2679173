// The building-impact scene (PAPER §8-9): the sample's variables ([sample] v, h, rho), the debris
// block they set in front of the building's impact face, the dynamic-relaxation stage that puts the
// building in equilibrium under its own weight before the impact ([relaxation]), and the damage
// indicators of Table 7 recorded over the run.
#pragma once

#include "rubble/app/scene_recorder.hpp"
#include "rubble/app/toml_reader.hpp"
#include "rubble/engine/io/mesh_file.hpp"
#include "rubble/engine/io/timeseries_writer.hpp"
#include "rubble/engine/simulation.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace rubble::app {

/// [sample]: impact velocity v (m/s), flow height h (m), bulk density rho (kg/m^3) of the debris.
struct ImpactSample {
    double v = 0.0, h = 0.0, rho = 0.0;
    bool given = false;
};
ImpactSample readSample(TableReader t);

/// [relaxation]: the building alone under gravity with mass damping -alpha m v (dynamic
/// relaxation, LS-DYNA's *CONTROL_DYNAMIC_RELAXATION in spirit) until its kinetic energy falls
/// below `tolerance` of its peak, at most `time`; then every velocity is zeroed and the impact run
/// starts from that state at t = 0. time = 0: no relaxation.
struct RelaxationSettings {
    double time = 0.0;
    double mass_damping = 400.0;  ///< 1/s; the building_impact.toml default (see physics.md)
    double tolerance = 1e-4;      ///< kinetic energy / its peak
    double residual = 1e-3;       ///< out-of-balance force / weight (RMS over the free components)
};
RelaxationSettings readRelaxation(TableReader t);

struct RelaxationResult {
    bool ran = false;
    bool converged = false;       ///< kinetic energy below tolerance x its peak and out-of-balance force below residual
    double time = 0.0;            ///< simulated, s
    std::uint64_t steps = 0;
    double wall_seconds = 0.0;
    double kinetic_ratio = 0.0;   ///< kinetic energy at the end / its peak
    double max_displacement = 0.0;///< largest node displacement under gravity, m
    double residual = 0.0;        ///< out-of-balance force at the end / the weight (free components, RMS)
};

/// Runs the relaxation on scene.mesh (the particles wait); scene.mesh keeps the relaxed state with
/// zero velocities. Throws SceneRefused when the relaxation goes unstable.
RelaxationResult relaxUnderGravity(Scene& scene, const RelaxationSettings& settings);

/// The building's node sets (PAPER §8-9: lines A, B, C, the rear column at each floor level, the
/// feet of the first-hit wall and column; geometry/monitor_sets.hpp) in the scene's node numbering,
/// and its floor levels.
struct BuildingMonitors {
    std::vector<io::MeshNodeSet> sets;
    std::vector<double> floor_levels;
    const io::MeshNodeSet* find(const std::string& name) const;
};

/// The damage indicators of PAPER Table 7 over a run, from the state it starts in: the rear
/// column's inter-storey drift ratio of every storey (the mean x-displacement of the column's nodes
/// at the floor above less that at the floor below, over the storey height), D_wall and D_column
/// (the largest displacement magnitude among the nodes of the first-hit wall's and column's foot
/// still in the model), the eroded hexahedra, the impact force (the particles' force on the mesh
/// along the flow, +x); and the displacement of every node of the lines A, B and C.
class DamageIndicators final : public SceneRecorder {
public:
    /// Takes the mesh's current positions as the reference of every displacement. Throws
    /// std::invalid_argument when a node set the indicators need is missing.
    DamageIndicators(const BuildingMonitors& monitors, const FeMesh& mesh);
    /// response/... and lines/... series.
    std::vector<std::string> seriesNames() const override;
    /// Each response series' meaning, each line node's reference height "z".
    void describe(io::TimeseriesWriter& timeseries) const override;
    /// Measures the frame into `row` and keeps the maxima.
    void appendRow(const Scene& scene, const OutputFrame& frame, std::vector<double>& row) override;
    std::string summaryKey() const override { return "response"; }
    /// summary.json "response": drift_ratio_rear, d_wall, d_column, eroded_elements,
    /// peak_impact_force (each the largest over the run; eroded at the end), drift_ratio_by_storey.
    nlohmann::json finish(const Scene& scene, const std::filesystem::path& run_dir) override;

private:
    struct Line {
        std::string name;
        std::vector<Index> nodes;
        std::string series(std::size_t k, const char* component) const {
            return "lines/" + name + "/node_" + std::to_string(k) + "/" + component;
        }
    };
    std::vector<std::vector<Index>> floors_;  ///< rear column nodes at floor level s
    std::vector<double> storey_heights_;
    std::vector<Index> wall_foot_, column_foot_;
    std::vector<Line> lines_;
    std::vector<Vec3> reference_;
    std::vector<double> max_drift_;
    double max_d_wall_ = 0.0, max_d_column_ = 0.0, peak_force_ = 0.0;
    std::size_t eroded_ = 0;
};

}  // namespace rubble::app
