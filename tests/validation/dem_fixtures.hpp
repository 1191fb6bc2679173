// Small DEM scenes built through the engine API for the analytic validation tests.
#pragma once

#include "rubble/engine/simulation.hpp"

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
    Wall w;
    w.name = "plane" + std::to_string(s.walls.size());
    w.material = static_cast<std::uint16_t>(s.contact_table.materials());
    s.contact_table.resize(s.contact_table.materials() + 1, contact);
    s.contact_table.set(0, w.material, contact);
    const Index id = s.walls.addWall(w);
    s.walls.addPlane(id, point, normal);
    return id;
}

/// Advances the simulation to time t.
inline RunOutcome runTo(Simulation& sim, Scene& s, double t) {
    NullSink sink;
    s.settings.end_time = t;
    return sim.run(sink);
}

}  // namespace rubble::test
