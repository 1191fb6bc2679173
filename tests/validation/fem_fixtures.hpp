// Small finite-element scenes built through the engine API for the FE validation tests: a
// structured block of elastic hexahedra, node selections, and a sink that samples node motion.
#pragma once

#include "rubble/engine/fem/fem_passes.hpp"
#include "rubble/engine/simulation.hpp"
#include "rubble/geometry/hex_block.hpp"

#include <functional>
#include <vector>

namespace rubble::test {

/// A scene holding one part of hexahedra meshing the box [lo, hi].
inline Scene hexBlockScene(const Vec3& lo, const Vec3& hi, const std::array<int, 3>& cells,
                           const materials::ElasticIsotropic& material, const HourglassControl& hourglass) {
    Scene s;
    s.settings.gravity = Vec3::Zero();
    s.settings.output_interval = 1e9;
    const geometry::HexBlock block = geometry::hexBlock(lo, hi, cells);
    for (const auto& x : block.nodes) s.mesh.nodes.add(x);
    s.mesh.addSolidPart("block", material, hourglass, block.hexahedra);
    return s;
}

/// The exact stress after one step of the linear velocity field v = grad x from zero stress:
/// (lambda tr D I + 2 mu D) dt (xx yy zz xy yz zx), D the symmetric part of the gradient at the
/// mid-step geometry, grad (I - dt/2 grad)^-1 (v = grad x(n) = grad (I - dt/2 grad)^-1 x(n-1/2)).
inline materials::SymTensor patchStress(const materials::ElasticIsotropic& m, const Eigen::Matrix3d& grad, double dt) {
    const Eigen::Matrix3d mid = grad * (Eigen::Matrix3d::Identity() - 0.5 * dt * grad).inverse();
    const Eigen::Matrix3d d = 0.5 * (mid + mid.transpose());
    const double lambda = m.lame(), mu = m.shear();
    return {(lambda * d.trace() + 2 * mu * d(0, 0)) * dt, (lambda * d.trace() + 2 * mu * d(1, 1)) * dt,
            (lambda * d.trace() + 2 * mu * d(2, 2)) * dt, 2 * mu * d(0, 1) * dt, 2 * mu * d(1, 2) * dt, 2 * mu * d(2, 0) * dt};
}

/// One element pass of part 0 (elastic `m`) under the linear velocity field v = grad x (a fixed
/// mixed gradient of order 1e-3 1/s) over dt = 1e-3 s from zero stress: the slot forces and the
/// exact stress every point must have (patchStress).
struct PatchStep {
    std::vector<Vec3> slot;
    materials::SymTensor expected;
};
inline PatchStep linearFieldStep(Scene& s, const materials::ElasticIsotropic& m) {
    Eigen::Matrix3d grad;
    grad << 1.0, 0.4, -0.2, 0.1, -0.5, 0.3, 0.6, -0.1, 0.8;
    grad *= 1e-3;
    for (Index n = 0; n < s.mesh.nodes.size(); ++n) s.mesh.nodes.v[n] = grad * s.mesh.nodes.x[n];
    const double dt = 1e-3;
    PatchStep out{std::vector<Vec3>(8 * s.mesh.hexahedra.size(), Vec3::Zero()), patchStress(m, grad, dt)};
    const SolidPart& part = s.mesh.solid_parts[0];
    fem::hexahedronForces(s.mesh, part, std::get<materials::ElasticIsotropic>(part.material), dt, out.slot);
    return out;
}

/// Indices of the nodes whose reference position satisfies `where`.
inline std::vector<Index> nodesWhere(const FeMesh& mesh, const std::function<bool(const Vec3&)>& where) {
    std::vector<Index> out;
    for (Index n = 0; n < mesh.nodes.size(); ++n)
        if (where(mesh.nodes.x0[n])) out.push_back(n);
    return out;
}

inline void fix(FeMesh& mesh, const std::vector<Index>& nodes, std::uint8_t components = 7, const Vec3& velocity = Vec3::Zero()) {
    for (Index n : nodes) {
        mesh.nodes.prescribed[n] |= components;
        mesh.nodes.bc_velocity[n] = velocity;
        mesh.nodes.v[n] = velocity;
    }
}

/// Spreads a total force equally over the nodes.
inline void load(FeMesh& mesh, const std::vector<Index>& nodes, const Vec3& total, double ramp_time) {
    for (Index n : nodes) mesh.loads.push_back({n, total / static_cast<double>(nodes.size()), ramp_time});
}

/// Output sink calling `sample` at every frame (energy steps) and keeping the frames.
struct SamplingSink final : OutputSink {
    std::function<void(const Scene&, const OutputFrame&)> sample;
    std::vector<OutputFrame> frames;
    void frame(const Scene& scene, const OutputFrame& f) override {
        frames.push_back(f);
        if (sample) sample(scene, f);
    }
};

/// Mean of a node-set quantity.
inline double meanOver(const std::vector<Index>& nodes, const std::function<double(Index)>& value) {
    double s = 0.0;
    for (Index n : nodes) s += value(n);
    return s / static_cast<double>(nodes.size());
}

}  // namespace rubble::test
