// Particles: structure-of-arrays state of the DEM spheres for Newton–Euler (PAPER Eq. 12).
// Storage order is the cell order of the last broad-phase rebuild; `id` is stable across re-sorts.
#pragma once

#include "rubble/engine/types.hpp"

#include <span>
#include <vector>

namespace rubble {

/// What the contact kernels read of a sphere besides its motion, packed so that a pair loads it at once.
struct SphereConstants {
    double r;      ///< radius (a copy of Particles::r)
    double kr;     ///< bulk modulus * radius, what the DES stiffness rule mixes
    double inv_m;  ///< 1 / mass
};
static_assert(sizeof(SphereConstants) == 3 * sizeof(double));

struct Particles {
    std::vector<Vec3> x;          ///< centre position at step n
    std::vector<Vec3> v;          ///< velocity at n - 1/2 (leapfrog)
    std::vector<Vec3> w;          ///< angular velocity at n - 1/2 (empty when rotation is off)
    std::vector<Vec3> x_build;    ///< position at the last broad-phase rebuild (Verlet trigger)
    std::vector<double> r;        ///< radius
    std::vector<double> m;        ///< mass
    std::vector<double> inv_inertia;  ///< 1 / (2/5 m r^2) (rotation only)
    std::vector<SphereConstants> constants;  ///< (r, K r, 1/m)
    std::vector<std::uint16_t> material;
    std::vector<Index> id;        ///< stable identifier, 0..N-1 at creation
    /// External-force input: engines other than the particle contacts (the DEM–FEM coupling) add
    /// their force and torque on each particle here before the integration, which gathers them after
    /// the contact forces, in that fixed order, and clears them. Empty unless enabled; zero between steps.
    std::vector<Vec3> f_external;
    std::vector<Vec3> t_external;  ///< rotation only
    /// Force record for the fields (output.particle_forces): on each step that measures energy, the
    /// integration stores here what the contacts (pairs, walls, the mesh) exerted on each particle,
    /// gravity left out, and the contact torque (zero without rotation). Empty unless enabled.
    std::vector<Vec3> f_record;
    std::vector<Vec3> t_record;

    std::size_t size() const { return x.size(); }
    bool rotating() const { return !w.empty(); }

    /// Appends one sphere at rest-free state; mass and inertia from density.
    void add(const Vec3& position, const Vec3& velocity, double radius, double density,
             double bulk_modulus, std::uint16_t material_id);
    /// Allocates or drops the angular velocity array (rotation only when some friction is non-zero).
    void enableRotation(bool on);
    /// Allocates the external-force input (and the external torque when rotating).
    void enableExternalForces();
    bool hasExternalForces() const { return !f_external.empty(); }
    /// Allocates the force record (f_record, t_record).
    void enableForceRecord();
    bool recordsForces() const { return !f_record.empty(); }
    /// Reorders every per-particle array so that new slot s holds old slot order[s].
    void permute(std::span<const Index> order);
};

}  // namespace rubble
