// Pass 2, per particle: its wall contacts (same law as Eq. 14-15 with the wall's infinite mass and
// stiffness limit), its pair-force sum and block-crossing pairs (in CSR order), gravity
// and the leapfrog update v(n+1/2) = v(n-1/2) + a dt, x(n+1) = x(n) + v(n+1/2) dt (Eq. 12).
#include "rubble/engine/dem/contact_kernels.hpp"
#include "rubble/engine/dem/dem_passes.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rubble::dem {

namespace {
constexpr std::size_t kGrain = 1024;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr int kMaxSurfaceNormals = 8;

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
    const Vec3 g = scene.settings.gravity;
    const double dt = scene.dt;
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

                // Wall contacts; on a triangle surface a contact that repeats the normal of an
                // earlier one of the same wall (shared edge or vertex, coplanar split) is skipped.
                Dissipation& diss = acc.dissipated;
                Vec3 seen_normal[kMaxSurfaceNormals];
                Index seen_wall[kMaxSurfaceNormals];
                int seen = 0;
                for (Index k = wc.row[i]; k < wc.row[i + 1]; ++k) {
                    const WallPrimitive& prim = prims[wc.primitive[k]];
                    const Wall& wall = walls[prim.wall];
                    const WallProximity prox = wallProximity(prim, xi);
                    const double delta = ri - prox.distance;
                    const Vec3& n = prox.normal;
                    bool duplicate = false;
                    if (prim.kind == WallPrimitive::Kind::Triangle && delta > 0.0) {
                        for (int s = 0; s < seen; ++s)
                            duplicate |= seen_wall[s] == prim.wall && seen_normal[s].dot(n) > 1.0 - 1e-9;
                        if (!duplicate && seen < kMaxSurfaceNormals) {
                            seen_normal[seen] = n;
                            seen_wall[seen++] = prim.wall;
                        }
                    }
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
                    acc.wall_work += fc.dot(wall.velocity) * dt;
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

                const Vec3 v_new = vi + (f * p.constants[i].inv_m) * dt;
                const Vec3 x_new = xi + v_new * dt;
                if (measure_energy) {
                    acc.kinetic_translation += 0.5 * mi * vi.dot(v_new);
                    acc.potential -= mi * g.dot(xi);
                }
                p.v[i] = v_new;
                p.x[i] = x_new;
                if constexpr (Friction) {
                    const Vec3 w_new = wi + (t * p.inv_inertia[i]) * dt;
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

std::vector<WallForce> wallForces(const Scene& scene) {
    std::vector<WallForce> out(scene.walls.size());
    const auto& p = scene.particles;
    const auto& wc = scene.wall_contacts;
    for (std::size_t i = 0; i < p.size(); ++i)
        for (Index k = wc.row[i]; k < wc.row[i + 1]; ++k) {
            const Vec3& fc = wc.force[k];
            if (fc == Vec3::Zero()) continue;
            const WallPrimitive& prim = scene.walls.primitives[wc.primitive[k]];
            const Vec3 n = wallProximity(prim, p.x[i]).normal;
            WallForce& wf = out[prim.wall];
            const double fn = fc.dot(n);
            wf.resultant -= fc;
            wf.normal += std::abs(fn);
            wf.tangential += (fc - fn * n).norm();
        }
    return out;
}

}  // namespace rubble::dem
