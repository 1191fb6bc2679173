// Pass 2, per particle: its wall contacts (same law as Eq. 14-15 with the wall's infinite mass and
// stiffness limit; one contact per smooth piece of surface, surface_contact_rule.hpp), its pair-force
// sum and block-crossing pairs (in CSR order), the external-force input (coupling), gravity and the
// leapfrog update v(n+1/2) = v(n-1/2) + a (dt_prev + dt) / 2, x(n+1) = x(n) + v(n+1/2) dt (Eq. 12);
// on the steps that measure energy, the contact force and torque into the force record when enabled.
#include "rubble/engine/contact/surface_contact_rule.hpp"
#include "rubble/engine/dem/contact_kernels.hpp"
#include "rubble/engine/dem/dem_passes.hpp"
#include "rubble/engine/force_recorder.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace rubble::dem {

namespace {
constexpr std::size_t kGrain = 1024;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct RuleScratch {
    std::vector<std::uint8_t> dropped;
    std::vector<WallPoint> where;
    std::vector<SurfaceTouch> touch;
    std::vector<int> kept_by;
};

/// The one-contact-per-surface rule among particle i's wall candidates (surface_contact_rule.hpp):
/// returns dropped, with dropped[c] = 1 for a triangle contact whose part of the surface a nearer one
/// of the same wall carries (its history moves there); valid until the thread's next call. Out of
/// line: only scenes with triangle walls call it.
[[gnu::noinline]] const std::uint8_t* dropWallDuplicates(const std::vector<WallPrimitive>& prims, WallContacts& wc, Index i,
                                                         const Vec3& xi, double ri) {
    thread_local RuleScratch s;
    const Index k0 = wc.row[i], count = wc.row[i + 1] - k0;
    std::vector<std::uint8_t>& dropped = s.dropped;
    dropped.assign(count, 0);
    s.where.assign(count, WallPoint{});
    s.touch.resize(count);
    s.kept_by.resize(count);
    bool boundary_touch = false;
    for (Index c = 0; c < count; ++c) {
        const WallProximity prox = wallProximity(prims[wc.primitive[k0 + c]], xi, &s.where[c]);
        s.touch[c] = {prox.distance, ri - prox.distance > 0.0, s.where[c].on_boundary};
        boundary_touch |= s.touch[c].touching && s.touch[c].on_boundary;
    }
    if (!boundary_touch) return dropped.data();
    applySurfaceContactRule(std::span<const SurfaceTouch>(s.touch), std::span<int>(s.kept_by), [&](std::size_t a, std::size_t b) {
        const WallPrimitive& pa = prims[wc.primitive[k0 + a]];
        const WallPrimitive& pb = prims[wc.primitive[k0 + b]];
        return pa.wall == pb.wall && pb.kind == WallPrimitive::Kind::Triangle && triangleHolds(pb, s.where[a].point);
    });
    for (Index c = 0; c < count; ++c) {
        if (s.kept_by[c] == kKept) continue;
        dropped[c] = 1;
        const Index to = k0 + static_cast<Index>(s.kept_by[c]);
        if (carriesHistory(wc.shear, wc.dashpots, k0 + c) && !carriesHistory(wc.shear, wc.dashpots, to))
            handHistoryOver(wc.shear, wc.dashpots, k0 + c, to);
    }
    return dropped.data();
}

ParticlePassResult join(ParticlePassResult a, const ParticlePassResult& b) {
    a.max_displacement_squared = std::max(a.max_displacement_squared, b.max_displacement_squared);
    if (a.finite && !b.finite) {
        a.finite = false;
        a.nonfinite_id = b.nonfinite_id;
    }
    if (b.max_wall_overlap_ratio > a.max_wall_overlap_ratio) {
        a.max_wall_overlap_ratio = b.max_wall_overlap_ratio;
        a.worst_wall_particle = b.worst_wall_particle;
    }
    a.wall_work += b.wall_work;
    a.kinetic_translation += b.kinetic_translation;
    a.kinetic_rotation += b.kinetic_rotation;
    a.potential += b.potential;
    a.elastic_walls += b.elastic_walls;
    a.dissipated += b.dissipated;
    if (!b.wall_force.empty()) {
        if (a.wall_force.empty()) a.wall_force.resize(b.wall_force.size());
        for (std::size_t w = 0; w < b.wall_force.size(); ++w) {
            a.wall_force[w].resultant += b.wall_force[w].resultant;
            a.wall_force[w].normal += b.wall_force[w].normal;
            a.wall_force[w].tangential += b.wall_force[w].tangential;
        }
    }
    return a;
}
}  // namespace

template <bool Friction, bool Rolling>
ParticlePassResult wallsGatherIntegrate(Scene& scene, bool measure_energy) {
    Particles& p = scene.particles;
    const PairContacts& pc = scene.pairs;
    WallContacts& wc = scene.wall_contacts;
    const ContactTable& table = scene.contact_table;
    const auto& prims = scene.walls.primitives;
    const auto& walls = scene.walls.walls;
    const bool triangle_walls = std::any_of(prims.begin(), prims.end(), [](const WallPrimitive& q) { return q.kind == WallPrimitive::Kind::Triangle; });
    const Vec3 g = scene.settings.gravity;
    const double dt = scene.dt;
    // Central difference with a variable step (the FE mesh's): the velocity advances by a over the
    // mean of the two steps around t(n); with a fixed step that is dt itself, bit for bit.
    const double dt_mid = midStep(scene.dt_previous, dt);
    const bool external = p.hasExternalForces();
    const bool record = p.recordsForces();  // on the steps that measure energy only
    return tbb::parallel_deterministic_reduce(
        tbb::blocked_range<std::size_t>(0, p.size(), kGrain), ParticlePassResult{},
        [&](const tbb::blocked_range<std::size_t>& range, ParticlePassResult acc) {
            for (std::size_t i = range.begin(); i != range.end(); ++i) {
                const Vec3 xi = p.x[i], vi = p.v[i];
                const double ri = p.r[i], mi = p.m[i];
                Vec3 wi = Vec3::Zero();
                if constexpr (Friction) wi = p.w[i];
                Vec3 f = mi * g;
                Vec3 t = Vec3::Zero();

                // Wall contacts: the closest point of every candidate first, then the one-contact-
                // per-surface rule among the triangles of each wall (a sphere on the shared edge of
                // two coplanar triangles, or near it, feels one contact; its history follows it).
                Dissipation& diss = acc.dissipated;
                const Index k0 = wc.row[i];
                // Only triangle walls have pieces to choose between; planes and boxes skip the rule.
                const std::uint8_t* dropped = triangle_walls ? dropWallDuplicates(prims, wc, static_cast<Index>(i), xi, ri) : nullptr;
                for (Index k = k0; k < wc.row[i + 1]; ++k) {
                    const WallPrimitive& prim = prims[wc.primitive[k]];
                    const Wall& wall = walls[prim.wall];
                    const WallProximity near = wallProximity(prim, xi);
                    const double delta = ri - near.distance;
                    const Vec3& n = near.normal;
                    const bool duplicate = dropped && dropped[k - k0];
                    const bool touching = delta > 0.0 && !duplicate;
                    if (!touching && !wc.dashpots.holdsForce(k)) {  // open, nothing to settle
                        if constexpr (Friction) wc.shear.set(k, Vec3::Zero());
                        wc.force[k].setZero();
                        continue;
                    }
                    const LawOf<double> law = lawOf(table.law(p.material[i], wall.material));
                    // Wall limit of Eq. 16 (k_n = NormK K_i r_i) and m* = m_i.
                    const double kn = law.kn_absolute > 0.0 ? law.kn_absolute : law.norm_k * p.constants[i].kr;
                    const V3<double> nv = v3(n);
                    V3<double> vrel = v3(vi - wall.velocity);
                    V3<double> shear{}, tangential_damping{};
                    if constexpr (Friction) {
                        vrel = vrel - ri * cross(v3(wi), nv);
                        shear = v3(wc.shear[k]);
                        tangential_damping = v3(wc.dashpots.tangential[k]);
                    }
                    double normal_damping = wc.dashpots.normal[k];
                    const ContactForce<double> c = contactForce<Friction>(
                        law, kn, mi * kn, delta, touching, nv, vrel, dt, normal_damping, shear, tangential_damping, diss);
                    wc.dashpots.normal[k] = static_cast<float>(normal_damping);
                    const Vec3 fc = toVec3(c.force);
                    if constexpr (Friction) {
                        wc.shear.set(k, toVec3(shear));
                        wc.dashpots.tangential.set(k, toVec3(tangential_damping));
                        t -= ri * n.cross(toVec3(c.tangential));
                        if constexpr (Rolling)
                            t += toVec3(rollingMoment(v3(wi), nv, law.rolling_friction, c.fn, ri, dt, diss.rolling));
                    }
                    wc.force[k] = fc;
                    if (!touching) continue;
                    f += fc;
                    acc.wall_work += fc.dot(wall.velocity) * dt_mid;
                    if (acc.wall_force.empty()) acc.wall_force.resize(walls.size());
                    WallForce& on_wall = acc.wall_force[prim.wall];
                    const double fn = fc.dot(n);
                    on_wall.resultant -= fc;
                    on_wall.normal += std::abs(fn);
                    on_wall.tangential += (fc - fn * n).norm();
                    if (delta > acc.max_wall_overlap_ratio * ri) {
                        acc.max_wall_overlap_ratio = delta / ri;
                        acc.worst_wall_particle = p.id[i];
                    }
                    if (measure_energy) acc.elastic_walls += contactElasticEnergy(kn, delta, c.kt, shear);
                }

                // Pair forces: the block's sums, then block-crossing pairs where this particle is `other`.
                f += pc.force_sum[i];
                if constexpr (Friction) t += pc.torque_sum[i];
                for (Index q = pc.incoming_row[i]; q < pc.incoming_row[i + 1]; ++q) {  // in pair order
                    f -= pc.external[q].force;
                    if constexpr (Friction) t -= ri * pc.external[q].torque_arm;
                    if constexpr (Rolling) t -= pc.external_rolling[q];
                }
                if (external) {  // then what other engines put in (the coupling), consumed here
                    f += p.f_external[i];
                    p.f_external[i].setZero();
                    if constexpr (Friction) {
                        t += p.t_external[i];
                        p.t_external[i].setZero();
                    }
                }

                const Vec3 v_new = vi + (f * p.constants[i].inv_m) * dt_mid;
                const Vec3 x_new = xi + v_new * dt;
                if (measure_energy) {
                    acc.kinetic_translation += 0.5 * mi * vi.dot(v_new);
                    acc.potential -= mi * g.dot(xi);
                    if (record) {
                        p.f_record[i] = f - mi * g;
                        p.t_record[i] = t;
                    }
                }
                p.v[i] = v_new;
                p.x[i] = x_new;
                if constexpr (Friction) {
                    const Vec3 w_new = wi + (t * p.inv_inertia[i]) * dt_mid;
                    if (measure_energy) acc.kinetic_rotation += 0.5 / p.inv_inertia[i] * wi.dot(w_new);
                    p.w[i] = w_new;
                }

                const double disp2 = (x_new - p.x_build[i]).squaredNorm();
                if (!(disp2 < kInfinity)) {  // NaN or infinity
                    if (acc.finite) acc.nonfinite_id = p.id[i];
                    acc.finite = false;
                } else {
                    acc.max_displacement_squared = std::max(acc.max_displacement_squared, disp2);
                }
            }
            return acc;
        },
        join);
}

template ParticlePassResult wallsGatherIntegrate<false, false>(Scene&, bool);
template ParticlePassResult wallsGatherIntegrate<true, false>(Scene&, bool);
template ParticlePassResult wallsGatherIntegrate<true, true>(Scene&, bool);

}  // namespace rubble::dem
