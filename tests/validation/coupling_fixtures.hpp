// Small DEM–FEM scenes for the coupling tests: spheres on and against blocks of hexahedra.
#pragma once

#include "dem_fixtures.hpp"
#include "fem_fixtures.hpp"
#include "rubble/engine/coupling/coupling_engines.hpp"

namespace rubble::test {

/// Contact parameters with damping ratio eta (normal and tangential) and friction mu.
inline ContactPairParameters meshContact(double eta, double mu = 0.0) {
    ContactPairParameters c;
    c.damping_normal = eta;
    c.damping_tangential = eta;
    c.friction = mu;
    return c;
}

/// Concrete-like elastic hexahedra.
inline materials::ElasticIsotropic stiffBlockMaterial() { return materials::ElasticIsotropic(2400.0, 30e9, 0.2); }

/// A block of hexahedra meshing [lo, hi] and the particles' contact with it (friction, damping).
inline Scene blockScene(const Vec3& lo, const Vec3& hi, const std::array<int, 3>& cells, const materials::ElasticIsotropic& material,
                        const ContactPairParameters& mesh_contact, const Vec3& gravity) {
    Scene s = hexBlockScene(lo, hi, cells, material, {HourglassForm::Viscous, 0.1});
    s.settings.gravity = gravity;
    s.contact_table = ContactTable(1, mesh_contact);
    s.setMeshContact(mesh_contact);
    return s;
}

inline void fixAllNodes(FeMesh& mesh) { fix(mesh, nodesWhere(mesh, [](const Vec3&) { return true; })); }

/// Sum of the force records of the particles on the mesh (all groups).
inline WallForce meshForce(const OutputFrame& f) {
    WallForce sum;
    for (const WallForce& w : f.mesh_contact) {
        sum.resultant += w.resultant;
        sum.normal += w.normal;
        sum.tangential += w.tangential;
    }
    return sum;
}

struct LastFrameSink final : OutputSink {
    OutputFrame last;
    std::vector<OutputFrame> frames;
    bool keep = false;
    void frame(const Scene&, const OutputFrame& f) override {
        last = f;
        if (keep) frames.push_back(f);
    }
};

/// The coupling's contact list of a running simulation.
inline const coupling::MeshContacts& meshContacts(const Simulation& sim) { return sim.pipeline().coupling->contacts; }

/// Linear momentum of the particles and the FE nodes.
inline Vec3 totalMomentum(const Scene& s) {
    Vec3 p = Vec3::Zero();
    for (std::size_t i = 0; i < s.particles.size(); ++i) p += s.particles.m[i] * s.particles.v[i];
    for (std::size_t n = 0; n < s.mesh.nodes.size(); ++n) p += s.mesh.nodes.mass[n] * s.mesh.nodes.v[n];
    return p;
}

struct Impact {
    double restitution;     ///< -(relative normal velocity after) / (before)
    double momentum_error;  ///< |P(end) - P(0)| / |P(0)|
    double balance_error;   ///< largest over the run
    double expected;        ///< restitution of the clipped law at the contact's damping ratio
    bool stable;
    std::uint64_t steps;
};

/// A 5 mm sphere at 1 m/s onto the top face of a free steel block (no gravity, no friction), first
/// touch after a gap (which sets where in a step it falls); dt_safety 0.02 as the DEM restitution
/// tests (docs/accuracy.md "DEM–FEM coupling" has other steps).
inline Impact sphereOnFreeBlock(double eta, double dt_safety = 0.02, double gap = 1e-5) {
    const materials::ElasticIsotropic steel(7850.0, 200e9, 0.3);
    Scene s = blockScene(Vec3::Zero(), Vec3(0.1, 0.1, 0.05), {2, 2, 1}, steel, meshContact(eta), Vec3::Zero());
    const double r = 0.005, v0 = 1.0;
    s.particles.add(Vec3(0.03, 0.02, 0.05 + r + gap), Vec3(0, 0, -v0), r, kDensity, bulk(), 0);
    s.settings.output_interval = 2e-6;
    s.settings.dt_safety = dt_safety;
    Simulation sim(s);
    const Vec3 p0 = totalMomentum(s);
    LastFrameSink sink;
    s.settings.end_time = 2e-4;  // approach 10 us, contact ~5 us, then apart
    const RunOutcome out = sim.run(sink);
    double v_block = 0.0, m_block = 0.0;
    for (std::size_t n = 0; n < s.mesh.nodes.size(); ++n) {
        v_block += s.mesh.nodes.mass[n] * s.mesh.nodes.v[n].z();
        m_block += s.mesh.nodes.mass[n];
    }
    v_block /= m_block;
    const double rel_after = s.particles.v[0].z() - v_block;
    return {rel_after / v0, (totalMomentum(s) - p0).norm() / p0.norm(), s.energy.maxBalanceError(), clippedRestitution(eta),
            out.stable, out.steps};
}

}  // namespace rubble::test
