// The contact network of the present state: the pair kernel's normal law (contact_kernels.hpp) on
// each overlapping pair of the half list, one pair at a time, on copies of the dashpot memories.
#include "rubble/engine/dem/contact_network.hpp"

#include "rubble/engine/dem/contact_kernels.hpp"

#include <cmath>

namespace rubble::dem {

ContactNetwork contactNetwork(const Scene& scene) {
    const Particles& p = scene.particles;
    const PairContacts& pc = scene.pairs;
    const ContactTable& table = scene.contact_table;
    ContactNetwork out;
    for (std::size_t k = 0; k < pc.size(); ++k) {
        const Index i = pc.owner[k], j = pc.other[k];
        const Vec3 d = p.x[i] - p.x[j];
        const double reach = p.r[i] + p.r[j], dist2 = d.squaredNorm();
        if (!(dist2 < reach * reach)) continue;
        const double dist = std::sqrt(dist2);
        const Vec3 n = dist > 0.0 ? Vec3(d / dist) : Vec3::UnitZ();
        const PairLaw& law = table.law(p.material[i], p.material[j]);
        // Eq. 16-17 as in the pair kernel: k_n from the DES rule (or absolute), m* k_n = k_n / (1/m_i + 1/m_j).
        const double kri = p.constants[i].kr, krj = p.constants[j].kr;
        const double kn = law.kn_absolute > 0.0 ? law.kn_absolute : law.norm_k * kri * krj / (kri + krj);
        const double mk = kn / (p.constants[i].inv_m + p.constants[j].inv_m);
        const double ddot = -(p.v[i] - p.v[j]).dot(n);  // rotation adds only tangential velocity
        double damping = pc.dashpots.normal.empty() ? 0.0 : pc.dashpots.normal[k], dissipated = 0.0;
        const double fn = normalForce(kn, law.cn_factor * std::sqrt(mk), reach - dist, ddot, scene.dt,
                                      law.clip_tension, true, damping, dissipated);
        out.pairs.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)});
        out.normal_force.push_back(std::abs(fn));
    }
    return out;
}

}  // namespace rubble::dem
