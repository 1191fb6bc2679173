// Small DEM scenes built through the engine API for the analytic validation tests.
#pragma once

#include "rubble/engine/dem/dem_passes.hpp"
#include "rubble/engine/search/broad_phase.hpp"
#include "rubble/engine/simulation.hpp"
#include "rubble/geometry/box_packing.hpp"

#include <cmath>
#include <random>

namespace rubble::test {

/// Output sink that ignores frames.
struct NullSink final : OutputSink {
    void frame(const Scene&, const OutputFrame&) override {}
};

/// Granite-like spheres of the flume study: density 2800, E = 5 GPa, nu = 0.25.
constexpr double kDensity = 2800.0;
constexpr double kYoung = 5.0e9;
constexpr double kPoisson = 0.25;

inline double bulk() { return bulkModulus(kYoung, kPoisson); }

/// A scene with one particle material and the given particle–particle contact parameters.
inline Scene emptyScene(const ContactPairParameters& contact, const Vec3& gravity) {
    Scene s;
    s.contact_table = ContactTable(1, contact);
    s.settings.gravity = gravity;
    s.settings.output_interval = 1e9;  // frames only at start and end
    return s;
}

/// Adds a plane wall with its own contact parameters; returns the wall index.
inline Index addPlaneWall(Scene& s, const Vec3& point, const Vec3& normal, const ContactPairParameters& contact) {
    const Index id = s.addWall("plane" + std::to_string(s.walls.size()), contact);
    s.walls.addPlane(id, point, normal);
    return id;
}

/// Advances the simulation to time t.
inline RunOutcome runTo(Simulation& sim, Scene& s, double t) {
    NullSink sink;
    s.settings.end_time = t;
    return sim.run(sink);
}

constexpr double kRadius = 0.01;

inline ContactPairParameters frictionless(double eta, bool clip) {
    ContactPairParameters p;
    p.damping_normal = eta;
    p.clip_tension = clip;
    return p;
}

/// Restitution of the clipped law (F_n >= 0) from the closed-form damped oscillation: the contact
/// ends when k delta + c ddot = 0 during restitution (Schwager & Poeschel 2007), with the velocity
/// there as the rebound velocity.
inline double clippedRestitution(double eta) {
    const double w0 = 1.0, wd = std::sqrt(1.0 - eta * eta);
    // delta(t) = (v0/wd) e^{-eta t} sin(wd t), v0 = 1; ddot(t) = e^{-eta t}(cos(wd t) - eta/wd sin(wd t)).
    const auto force = [&](double t) {
        const double e = std::exp(-eta * w0 * t);
        const double delta = e * std::sin(wd * t) / wd;
        const double ddot = e * (std::cos(wd * t) - eta / wd * std::sin(wd * t));
        return delta + 2.0 * eta * ddot;
    };
    double lo = M_PI / (2.0 * wd), hi = M_PI / wd;  // force changes sign in here
    for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        (force(mid) > 0.0 ? lo : hi) = mid;
    }
    const double t = 0.5 * (lo + hi);
    return -std::exp(-eta * t) * (std::cos(wd * t) - eta / wd * std::sin(wd * t));
}

/// Two 10 mm spheres meeting head-on at 1 m/s; returns the measured restitution.
inline double headOnRestitution(double eta, bool clip, double dt_safety = 0.02, double gap = 1e-4) {
    Scene s = emptyScene(frictionless(eta, clip), Vec3::Zero());
    const double v0 = 0.5;
    s.particles.add(Vec3(-kRadius - gap, 0, 0), Vec3(v0, 0, 0), kRadius, kDensity, bulk(), 0);
    s.particles.add(Vec3(kRadius + gap, 0, 0), Vec3(-v0, 0, 0), kRadius, kDensity, bulk(), 0);
    s.settings.dt_safety = dt_safety;  // 0.02: ~150 steps per contact; docs/accuracy.md has e against dt_safety
    Simulation sim(s);
    runTo(sim, s, 0.02);  // approach (0.4 ms) + contact (~1 ms) + separation
    const auto& p = s.particles;
    const Index a = p.id[0] == 0 ? 0 : 1, b = 1 - a;
    return -(p.v[a].x() - p.v[b].x()) / (2.0 * v0);
}

/// A 10 mm sphere hitting a plane at 0.5 m/s; returns the measured restitution.
inline double wallRestitution(double eta, bool clip, double dt_safety = 0.02) {
    Scene s = emptyScene(frictionless(eta, clip), Vec3::Zero());
    addPlaneWall(s, Vec3::Zero(), Vec3::UnitZ(), frictionless(eta, clip));
    const double v0 = 0.5;
    s.particles.add(Vec3(0, 0, kRadius + 1e-4), Vec3(0, 0, -v0), kRadius, kDensity, bulk(), 0);
    s.settings.dt_safety = dt_safety;  // 0.02: ~150 steps per contact; docs/accuracy.md has e against dt_safety
    Simulation sim(s);
    runTo(sim, s, 0.02);
    return s.particles.v[0].z() / v0;
}

/// `count` spheres (10-20 mm) with random velocities of about 1 m/s in a closed box (or free, without
/// the box), no gravity.
inline Scene gasInABox(double damping, double friction, std::size_t count = 1000, bool box = true) {
    ContactPairParameters c;
    c.damping_normal = damping;
    c.damping_tangential = damping;
    c.friction = friction;
    Scene s = emptyScene(c, Vec3::Zero());
    geometry::BoxPackingSpec spec;
    spec.lo = Vec3::Zero();
    spec.count = count;
    spec.d_min = 0.010;
    spec.d_max = 0.020;
    spec.hi = geometry::autoRegionSize(spec.count, spec.d_min, spec.d_max, 0.25, 1.0);
    const auto packing = geometry::packBox(spec);
    std::mt19937_64 rng(7);
    std::normal_distribution<double> normal(0.0, 0.6);
    for (std::size_t i = 0; i < packing.centres.size(); ++i)
        s.particles.add(packing.centres[i], Vec3(normal(rng), normal(rng), normal(rng)), packing.radii[i], kDensity, bulk(), 0);
    if (box) s.walls.addBoxContainer(s.addWall("box", c), spec.lo, spec.hi, false);
    s.settings.output_interval = 1e-3;
    // 0.05 x the single-contact critical step: the energy error per collision falls steeply with dt
    // (docs/accuracy.md, "DEM: the time step", has the drift at other steps).
    s.settings.dt_safety = 0.05;
    return s;
}

/// Largest relative departure of the ledger total from its first frame.
struct MaxDrift final : OutputSink {
    double e0 = 0.0, max_drift = 0.0;
    bool first = true;
    void frame(const Scene&, const OutputFrame& f) override {
        const double e = f.energy.total();
        if (first) {
            e0 = e;
            first = false;
        }
        max_drift = std::max(max_drift, std::abs(e - e0) / e0);
    }
};

/// A frictional DEM scene stepped without the pipeline: the broad phase `bp` (built on `s`) and the
/// two kernels, `steps` times; the reference the pipeline's cost is measured against.
inline void stepDemKernels(Scene& s, BroadPhase& bp, std::uint64_t steps) {
    double max_disp2 = 0.0;
    for (std::uint64_t n = 0; n < steps; ++n) {
        if (bp.needsRebuild(max_disp2)) bp.rebuild(s);
        dem::pairForces<true, false>(s, false);
        max_disp2 = dem::wallsGatherIntegrate<true, false>(s, false).max_displacement_squared;
    }
}

}  // namespace rubble::test
