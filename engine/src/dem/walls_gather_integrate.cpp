// Pass 2, per particle: its wall contacts (same law as Eq. 14-15 with the wall's infinite mass and
// stiffness limit), the gather of its pair forces (owned pairs, then incoming, in CSR order), gravity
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
                    if (delta <= 0.0 || duplicate) {
                        if (wc.damping_force_prev[k] != 0.0)
                            closeNormalDashpot(-(vi - wall.velocity).dot(n), dt, wc.damping_force_prev[k], diss);
                        if constexpr (Friction) {
                            if (wc.tangential_damping_prev[k] != Vec3::Zero()) {
                                const Vec3 u = vi - wall.velocity - ri * wi.cross(n);
                                closeTangentialDashpot(u - u.dot(n) * n, dt, wc.tangential_damping_prev[k], diss);
                            }
                            wc.shear[k].setZero();
                        }
                        wc.force[k].setZero();
                        continue;
                    }
                    const PairLaw& law = table.law(p.material[i], wall.material);
                    // Wall limit of Eq. 16 (k_n = NormK K_i r_i) and m* = m_i.
                    const double kn = law.kn_absolute > 0.0 ? law.kn_absolute : law.norm_k * p.kr[i];
                    const double root_mk = std::sqrt(mi * kn);
                    Vec3 vrel = vi - wall.velocity;
                    if constexpr (Friction) vrel -= ri * wi.cross(n);
                    const double ddot = -vrel.dot(n);
                    const double fn =
                        normalForce(kn, law.cn_factor * root_mk, delta, ddot, dt, law.clip_tension,
                                    wc.damping_force_prev[k], diss);
                    Vec3 fc = fn * n;
                    double kt = 0.0;
                    if constexpr (Friction) {
                        kt = law.shear_k * kn;
                        const double ct = law.ct_factor * root_mk;
                        const Vec3 ft = tangentialForce(wc.shear[k], wc.tangential_damping_prev[k], n, vrel + ddot * n, kt, ct, law.friction * std::max(fn, 0.0), dt, diss);
                        fc += ft;
                        t -= ri * n.cross(ft);
                        if constexpr (Rolling) t += rollingMoment(wi, n, law.rolling_friction, fn, ri, dt, diss);
                    }
                    wc.force[k] = fc;
                    f += fc;
                    acc.wall_work += fc.dot(wall.velocity) * dt;
                    if (delta > acc.max_wall_overlap_ratio * ri) {
                        acc.max_wall_overlap_ratio = delta / ri;
                        acc.worst_wall_particle = p.id[i];
                    }
                    if (measure_energy)
                        acc.elastic_walls += contactElasticEnergy(kn, delta, kt, Friction ? wc.shear[k] : Vec3::Zero());
                }

                // Gather: owned pairs (+), then pairs where this particle is the other side (-).
                for (Index k = pc.row[i]; k < pc.row[i + 1]; ++k) {
                    f += pc.result[k].force;
                    if constexpr (Friction) t -= ri * pc.result[k].torque_arm;
                    if constexpr (Rolling) t += pc.rolling[k];
                }
                for (Index q = pc.incoming_row[i]; q < pc.incoming_row[i + 1]; ++q) {
                    const Index k = pc.incoming_pair[q];
                    f -= pc.result[k].force;
                    if constexpr (Friction) t -= ri * pc.result[k].torque_arm;
                    if constexpr (Rolling) t -= pc.rolling[k];
                }

                const Vec3 v_new = vi + (f * p.inv_m[i]) * dt;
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
