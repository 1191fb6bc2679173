// The flume scene: [flume] keys, the channel and the mass into the scene, and the barrier force,
// flow front and deposit measured over the run (flume_scene.hpp).
#include "rubble/app/flume_scene.hpp"

#include "rubble/analysis/low_pass.hpp"
#include "rubble/app/scene_error.hpp"
#include "rubble/geometry/hex_block.hpp"
#include "rubble/materials/elastic_isotropic.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rubble::app {

FlumeSettings readFlume(TableReader t) {
    FlumeSettings f;
    geometry::FlumeSpec& s = f.spec;
    s.length = t.number("length", s.length, Range::positive());
    s.width = t.number("width", s.width, Range::positive());
    s.wall_height = t.number("wall_height", s.wall_height, Range::positive());
    s.angle_deg = t.number("angle_deg", s.angle_deg, Range::open(0.0, 90.0));
    s.barrier_height = t.number("barrier_height", s.barrier_height, Range::positive());
    s.barrier_distance = t.number("barrier_distance", s.barrier_distance, Range::positive());
    s.mass_length = t.number("mass_length", s.mass_length, Range::positive());
    s.mass_width = t.number("mass_width", s.mass_width, Range::positive());
    s.mass_height = t.number("mass_height", s.mass_height, Range::positive());
    s.mass_offset = t.number("mass_offset", s.mass_offset, Range::nonNegative());
    s.bulk_density = t.number("bulk_density", s.bulk_density, Range::positive());
    s.particle_density = t.number("particle_density", s.particle_density, Range::positive());
    s.friction_floor = t.number("friction_floor", s.friction_floor, Range::nonNegative());
    s.friction_sidewall = t.number("friction_sidewall", s.friction_sidewall, Range::nonNegative());
    s.friction_barrier = t.number("friction_barrier", s.friction_barrier, Range::nonNegative());
    s.gravity = t.number("gravity", s.gravity, Range::nonNegative());
    f.elastic_barrier = t.string("barrier", "rigid", {"rigid", "elastic"}) == "elastic";
    const char* elastic_keys[] = {"barrier_thickness", "barrier_young", "barrier_density", "barrier_poisson", "barrier_element_size"};
    if (!f.elastic_barrier)
        for (const char* key : elastic_keys)
            if (t.has(key)) t.fail(key, "", "belongs to the elastic barrier (flume.barrier = \"elastic\")");
    f.barrier_thickness = t.number("barrier_thickness", f.barrier_thickness, Range::positive());
    f.barrier_young = t.number("barrier_young", f.barrier_young, Range::positive());
    f.barrier_density = t.number("barrier_density", f.barrier_density, Range::positive());
    f.barrier_poisson = t.number("barrier_poisson", f.barrier_poisson, Range::open(-1.0, 0.5));
    f.barrier_element_size = t.number("barrier_element_size", f.barrier_element_size, Range::positive());
    f.low_pass_hz = t.number("low_pass_hz", f.low_pass_hz, Range::positive());
    t.finish();
    return f;
}

namespace {

void addSurface(Scene& scene, const geometry::TriangleSurface& surface, ContactPairParameters contact) {
    contact.friction = surface.friction;
    const Index id = scene.addWall(surface.name, contact);
    for (const auto& [a, b, c] : surface.triangles)
        scene.walls.addTriangle(id, surface.vertices[a], surface.vertices[b], surface.vertices[c]);
}

/// The plate s in [barrier_s, barrier_s + thickness] across the channel, up to the barrier's
/// height, in hexahedra of about the element size; fixed where it meets the floor and the walls.
void addElasticBarrier(const FlumeSettings& f, const geometry::Flume& flume, Scene& scene) {
    const geometry::FlumeSpec& s = f.spec;
    const auto cells = [&](double length) { return std::max(1, static_cast<int>(std::ceil(length / f.barrier_element_size - 1e-9))); };
    const Eigen::Vector3d lo(flume.barrier_s, -0.5 * s.width, 0.0), hi(flume.barrier_s + f.barrier_thickness, 0.5 * s.width, s.barrier_height);
    const geometry::HexBlock block = geometry::hexBlock(lo, hi, {cells(f.barrier_thickness), cells(s.width), cells(s.barrier_height)});
    FeMesh& mesh = scene.mesh;
    const Index first = static_cast<Index>(mesh.nodes.size());
    for (const Eigen::Vector3d& c : block.nodes) {
        const Index n = mesh.nodes.add(flume.frame.toWorld(c.x(), c.y(), c.z()));
        const double tol = 1e-9 * s.width;
        if (c.z() < tol || std::abs(std::abs(c.y()) - 0.5 * s.width) < tol) mesh.nodes.prescribed[n] = 7;
    }
    std::vector<std::array<Index, 8>> hexes = block.hexahedra;
    for (auto& h : hexes)
        for (Index& n : h) n += first;
    const materials::ElasticIsotropic plate(f.barrier_density, f.barrier_young, f.barrier_poisson);
    mesh.addSolidPart("barrier", plate, {HourglassForm::Physical, 1.0}, hexes);
}

/// The value below which `share` of `values` lie (nearest rank); values is reordered.
double quantile(std::vector<double>& values, double share) {
    if (values.empty()) return 0.0;
    const auto k = static_cast<std::size_t>(std::floor(share * static_cast<double>(values.size() - 1)));
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
    return values[k];
}

}  // namespace

FlumeLayout addFlume(FlumeSettings settings, TableReader& particles, Scene& scene, const ContactPairParameters& particle_contact,
                     double kappa) {
    for (const char* key : {"density", "velocity", "count", "solid_fraction", "bulk_density", "region"})
        if (particles.has(key))
            particles.fail(key, "", "the flume's mass takes its grains from [flume] (particle_density, bulk_density, the mass box)");
    geometry::FlumeSpec& spec = settings.spec;
    spec.d_min = particles.number("d_min", spec.d_min, Range::positive());
    spec.d_max = particles.number("d_max", std::max(spec.d_max, spec.d_min), Range::positive());
    spec.seed = static_cast<std::uint64_t>(particles.integer("seed", 1, 0, std::numeric_limits<long long>::max()));
    geometry::Flume flume;
    try {
        flume = geometry::buildFlume(spec);
    } catch (const std::invalid_argument& e) {
        const std::string what = e.what();
        throw sceneError(particles.file(), what.substr(0, what.find(' ')), "", what);
    }
    Particles& p = scene.particles;
    const auto& packing = flume.mass.packing;
    for (std::size_t i = 0; i < packing.centres.size(); ++i)
        p.add(packing.centres[i], Vec3::Zero(), packing.radii[i], flume.mass.particle_density, kappa, 0);
    addSurface(scene, flume.floor, particle_contact);
    addSurface(scene, flume.left_wall, particle_contact);
    addSurface(scene, flume.right_wall, particle_contact);
    FlumeLayout layout;
    layout.frame = flume.frame;
    layout.barrier_s = flume.barrier_s;
    layout.barrier_height = spec.barrier_height;
    layout.d_max = spec.d_max;
    layout.elastic_barrier = settings.elastic_barrier;
    layout.low_pass_hz = settings.low_pass_hz;
    layout.barrier_contact = particle_contact;
    layout.barrier_contact.friction = spec.friction_barrier;
    if (settings.elastic_barrier) {
        addElasticBarrier(settings, flume, scene);
    } else {
        layout.barrier_wall = static_cast<Index>(scene.walls.size());
        addSurface(scene, flume.barrier, particle_contact);
    }
    scene.settings.gravity = flume.gravity;
    return layout;
}

std::vector<std::string> FlumeRecorder::seriesNames() const {
    return {"flume/barrier_force", "flume/front_position", "flume/front_velocity"};
}

void FlumeRecorder::describe(io::TimeseriesWriter& ts) const {
    ts.describe("flume/barrier_force", "meaning",
                "normal force of the particles on the barrier (down the channel), mean over the output interval, N");
    ts.describe("flume/front_position", "meaning", "flow front: 99th percentile of the particles' down-slope position, m");
    ts.describe("flume/front_velocity", "meaning", "mean down-slope velocity of the particles beyond the front position, m/s");
}

void FlumeRecorder::appendRow(const Scene& scene, const OutputFrame& frame, std::vector<double>& row) {
    const Vec3 down = layout_.frame.down_slope;
    double force = 0.0;
    if (layout_.elastic_barrier) {
        for (const WallForce& w : frame.mesh_contact) force += w.resultant.dot(down);
    } else {
        force = frame.walls[layout_.barrier_wall].resultant.dot(down);
    }
    // The front of the flow the barrier holds: particles that went over it are left out.
    const Particles& p = scene.particles;
    std::vector<double> s;
    s.reserve(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
        if (const double si = p.x[i].dot(down); si <= layout_.barrier_s) s.push_back(si);
    const double front = quantile(s, 0.99);
    double speed = 0.0;
    std::size_t beyond = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (const double si = p.x[i].dot(down); si >= front && si <= layout_.barrier_s) {
            speed += p.v[i].dot(down);
            ++beyond;
        }
    speed = beyond > 0 ? speed / static_cast<double>(beyond) : 0.0;
    row.insert(row.end(), {force, front, speed});
    time_.push_back(frame.time);
    force_.push_back(force);
    front_.push_back(front);
    speed_.push_back(speed);
}

nlohmann::json FlumeRecorder::finish(const Scene& scene, const std::filesystem::path& run_dir) {
    // Frames fall at the output interval (an adaptive step passes each output time by less than a
    // step): the mean spacing is the record's sample interval.
    std::vector<double> smooth = force_;
    if (time_.size() > 2) smooth = analysis::lowPass(force_, (time_.back() - time_.front()) / static_cast<double>(time_.size() - 1),
                                                     layout_.low_pass_hz);
    io::TimeseriesWriter out(run_dir / "flume.h5", {"time", "barrier_force", "barrier_force_smoothed", "front_position", "front_velocity"},
                             io::kFlumeFormat);
    out.describe("barrier_force", "meaning", "normal force of the particles on the barrier, mean over the output interval, N");
    out.describe("barrier_force_smoothed", "meaning", "barrier_force through the FFT low-pass (low_pass_cutoff Hz), N");
    out.describe("front_position", "meaning", "flow front, m down the channel from its top end");
    out.describe("front_velocity", "meaning", "flow front's down-slope speed, m/s");
    for (std::size_t k = 0; k < time_.size(); ++k) out.append(std::vector<double>{time_[k], force_[k], smooth[k], front_[k], speed_[k]});
    out.close();

    const auto peak = [](const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); };
    const auto at_peak = std::max_element(smooth.begin(), smooth.end());
    double arrival = -1.0;
    for (std::size_t k = 0; k < time_.size(); ++k)
        if (front_[k] >= layout_.barrier_s - layout_.d_max) {
            arrival = time_[k];
            break;
        }
    const Particles& p = scene.particles;
    const Vec3 down = layout_.frame.down_slope, up = layout_.frame.floor_normal;
    std::vector<double> s;
    double height = 0.0, held = 0.0, over = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double si = p.x[i].dot(down);
        if (si > layout_.barrier_s) {
            over += p.m[i];
            continue;
        }
        held += p.m[i];
        s.push_back(si);
        if (si >= layout_.barrier_s - 2.0 * layout_.d_max) height = std::max(height, p.x[i].dot(up) + p.r[i]);
    }
    const double tail = quantile(s, 0.01);
    return {{"barrier", layout_.elastic_barrier ? "elastic" : "rigid"},
            {"barrier_position", layout_.barrier_s},
            {"angle_deg", std::asin(-layout_.frame.down_slope.z()) * 180.0 / M_PI},
            {"low_pass_cutoff", layout_.low_pass_hz},
            {"peak_force", peak(force_)},
            {"peak_force_smoothed", peak(smooth)},
            {"time_of_peak_smoothed", at_peak == smooth.end() ? 0.0 : time_[static_cast<std::size_t>(at_peak - smooth.begin())]},
            {"front_arrival_time", arrival},
            {"final_front_position", front_.empty() ? 0.0 : front_.back()},
            {"deposit_length_perpendicular", layout_.barrier_s - tail},
            {"deposit_length_parallel", height},
            {"overflow_mass_share", held + over > 0.0 ? over / (held + over) : 0.0},
            {"final_force_smoothed", smooth.empty() ? 0.0 : smooth.back()},
            {"held_weight_down_slope", held * scene.settings.gravity.dot(down)}};
}

}  // namespace rubble::app
