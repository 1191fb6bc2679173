// Pass 1: particle–particle contact forces (Eq. 13-17), one flat loop over the contacts in fixed
// blocks; each contact's force goes into its own slot, dissipation into the block's sums.
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>

#include "rubble/engine/dem/contact_kernels.hpp"
#include "rubble/engine/dem/dem_passes.hpp"

namespace rubble::dem {

namespace {
constexpr std::size_t kGrain = 4096;  // contacts per block: fixed, so sums are thread-count independent

PairPassResult join(PairPassResult a, const PairPassResult& b) {
    if (b.max_overlap_ratio > a.max_overlap_ratio) {
        a.max_overlap_ratio = b.max_overlap_ratio;
        a.worst_a = b.worst_a;
        a.worst_b = b.worst_b;
    }
    a.elastic += b.elastic;
    a.dissipated += b.dissipated;
    return a;
}
}  // namespace

template <bool Friction, bool Rolling>
PairPassResult pairForces(Scene& scene, bool measure_energy) {
    Particles& p = scene.particles;
    PairContacts& pc = scene.pairs;
    const ContactTable& table = scene.contact_table;
    const double dt = scene.dt;
    return tbb::parallel_deterministic_reduce(
        tbb::blocked_range<std::size_t>(0, pc.size(), kGrain), PairPassResult{},
        [&](const tbb::blocked_range<std::size_t>& range, PairPassResult acc) {
            Dissipation& diss = acc.dissipated;
            for (std::size_t k = range.begin(); k != range.end(); ++k) {
                const Index i = pc.owner[k];
                const Vec3 xi = p.x[i], vi = p.v[i];
                const double ri = p.r[i];
                Vec3 wi = Vec3::Zero();
                if constexpr (Friction) wi = p.w[i];
                const Index j = pc.other[k];
                const Vec3 d = xi - p.x[j];
                const double dist2 = d.squaredNorm();
                const double reach = ri + p.r[j];
                if (dist2 >= reach * reach) {  // a candidate, not a contact
                    if (pc.damping_force_prev[k] != 0.0) {
                        const Vec3 n = d / std::sqrt(dist2);
                        closeNormalDashpot(-(vi - p.v[j]).dot(n), dt, pc.damping_force_prev[k], diss);
                    }
                    pc.result[k] = PairForce{};
                    if constexpr (Friction) {
                        if (pc.tangential_damping_prev[k] != Vec3::Zero()) {
                            const Vec3 n = d / std::sqrt(dist2);
                            const Vec3 u = vi - p.v[j] - (ri * wi + p.r[j] * p.w[j]).cross(n);
                            closeTangentialDashpot(u - u.dot(n) * n, dt, pc.tangential_damping_prev[k], diss);
                        }
                        pc.shear[k].setZero();
                    }
                    if constexpr (Rolling) pc.rolling[k].setZero();
                    continue;
                }
                const double inv_dist = dist2 > 0.0 ? 1.0 / std::sqrt(dist2) : 0.0;
                const Vec3 n = dist2 > 0.0 ? Vec3(d * inv_dist) : Vec3::UnitZ();
                const double rj = p.r[j];
                const double delta = reach - dist2 * inv_dist;
                // Eq. 16-17 inline (cheaper in memory than storing them per contact, ~3 % slower):
                // k_n and m* k_n share one division, m* k_n = k_n / (1/m_i + 1/m_j).
                const PairLaw& law = table.law(p.material[i], p.material[j]);
                const double inv_m_sum = p.inv_m[i] + p.inv_m[j];
                const double mk = law.kn_absolute > 0.0
                                      ? law.kn_absolute / inv_m_sum
                                      : law.norm_k * p.kr[i] * p.kr[j] / ((p.kr[i] + p.kr[j]) * inv_m_sum);
                const double kn = mk * inv_m_sum;
                const double root_mk = std::sqrt(mk);
                Vec3 vrel = vi - p.v[j];
                if constexpr (Friction) vrel -= (ri * wi + rj * p.w[j]).cross(n);
                const double ddot = -vrel.dot(n);
                const double fn =
                    normalForce(kn, law.cn_factor * root_mk, delta, ddot, dt, law.clip_tension, pc.damping_force_prev[k], diss);
                Vec3 f = fn * n;
                double kt = 0.0;
                if constexpr (Friction) {
                    kt = law.shear_k * kn;
                    const double ct = law.ct_factor * root_mk;
                    const Vec3 vt = vrel + ddot * n;
                    const Vec3 ft = tangentialForce(pc.shear[k], pc.tangential_damping_prev[k], n, vt, kt, ct,
                                                    law.friction * std::max(fn, 0.0), dt, diss);
                    f += ft;
                    pc.result[k].torque_arm = n.cross(ft);
                    if constexpr (Rolling)
                        pc.rolling[k] =
                            rollingMoment(wi - p.w[j], n, law.rolling_friction, fn, ri * rj / (ri + rj), dt, diss);
                }
                pc.result[k].force = f;
                const double r_small = std::min(ri, rj);
                if (delta > acc.max_overlap_ratio * r_small) {
                    acc.max_overlap_ratio = delta / r_small;
                    acc.worst_a = p.id[i];
                    acc.worst_b = p.id[j];
                }
                if (measure_energy)
                    acc.elastic += contactElasticEnergy(kn, delta, kt, Friction ? pc.shear[k] : Vec3::Zero());
            }
            return acc;
        },
        join);
}

template PairPassResult pairForces<false, false>(Scene&, bool);
template PairPassResult pairForces<true, false>(Scene&, bool);
template PairPassResult pairForces<true, true>(Scene&, bool);

}  // namespace rubble::dem
