// The flume validation scene (PAPER.md §7, Jiang & Towhata 2013): the [flume] keys, the channel's
// surfaces as walls, the sliding mass as particles, the barrier rigid or elastic (hexahedra met
// through the DEM-FEM coupling), and what the study compares: the barrier's normal force (raw and
// FFT low-pass smoothed), the flow front's position and speed, and the deposit lengths at the end.
#pragma once

#include "rubble/app/scene_recorder.hpp"
#include "rubble/app/toml_reader.hpp"
#include "rubble/engine/scene.hpp"
#include "rubble/geometry/flume.hpp"

#include <string>
#include <vector>

namespace rubble::app {

/// [flume]: the channel, the mass and the frictions of geometry::FlumeSpec (the mass's diameters
/// and seed are particles.d_min, d_max, seed), the barrier (`barrier` = "rigid" or "elastic": a
/// plate of hexahedra fixed along the floor and the side walls) and the cut-off of the force's
/// low-pass smoothing.
struct FlumeSettings {
    geometry::FlumeSpec spec;
    bool elastic_barrier = false;
    double barrier_thickness = 0.02;    ///< m, along the channel
    double barrier_young = 3.2e9;       ///< Pa (an acrylic plate: the study gives no value)
    double barrier_density = 1190.0;    ///< kg/m^3
    double barrier_poisson = 0.35;
    double barrier_element_size = 0.02; ///< m
    double low_pass_hz = 50.0;          ///< cut-off of the smoothed barrier force
};
FlumeSettings readFlume(TableReader t);

/// What the recorder needs of the built flume.
struct FlumeLayout {
    geometry::ChannelFrame frame;
    double barrier_s = 0.0;       ///< the barrier's upstream face, m down the channel
    double barrier_height = 0.0;
    double d_max = 0.0;
    bool elastic_barrier = false;
    Index barrier_wall = 0;       ///< the rigid barrier's wall
    double low_pass_hz = 0.0;
    ContactPairParameters barrier_contact;  ///< the particles against the barrier ([contact] with its friction)
};

/// particles.source = "flume": builds the flume (refusals name the key), adds the mass's spheres at
/// rest, the floor and side walls (and the rigid barrier) as walls with their frictions and the
/// [contact] stiffness and damping, or the elastic barrier as a hexahedral part, and sets gravity.
FlumeLayout addFlume(FlumeSettings settings, TableReader& particles, Scene& scene, const ContactPairParameters& particle_contact,
                     double kappa);

/// The barrier's normal force (the particles pushing it down the channel: the rigid wall's force,
/// or the coupling's force on the plate), the flow front (the 99th percentile of the down-slope
/// position of the particles not past the barrier) and its speed (the mean down-slope velocity of the particles beyond it)
/// every frame; at the end the smoothed force (flume.h5) and the deposit lengths.
class FlumeRecorder final : public SceneRecorder {
public:
    explicit FlumeRecorder(FlumeLayout layout) : layout_(std::move(layout)) {}
    std::vector<std::string> seriesNames() const override;
    void describe(io::TimeseriesWriter& timeseries) const override;
    void appendRow(const Scene& scene, const OutputFrame& frame, std::vector<double>& row) override;
    std::string summaryKey() const override { return "flume"; }
    /// Writes flume.h5 (time, barrier_force, barrier_force_smoothed, front_position, front_velocity)
    /// and returns summary.json "flume": barrier, barrier_position, angle_deg, low_pass_cutoff, peak_force,
    /// peak_force_smoothed, time_of_peak_smoothed, front_arrival_time (the front within d_max of
    /// the barrier; -1 if never), final_front_position, deposit_length_perpendicular (from the
    /// barrier up the channel to the deposit's tail, the 1st percentile of the particles' position),
    /// deposit_length_parallel (up the barrier: the highest sphere top within 2 d_max of it),
    /// overflow_mass_share (the mass that went over the barrier, left out of the front and deposit),
    /// final_force_smoothed and held_weight_down_slope (the down-slope weight of the mass the barrier
    /// holds: what a deposit at rest leans on it with, less what the floor and walls carry by friction).
    nlohmann::json finish(const Scene& scene, const std::filesystem::path& run_dir) override;

private:
    FlumeLayout layout_;
    std::vector<double> time_, force_, front_, speed_;
};

}  // namespace rubble::app
