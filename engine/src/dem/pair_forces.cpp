// Pass 1: particle–particle contact forces (Eq. 13-17), per fixed block of particles, over the
// block's contacts kLanes at a time (one per SIMD lane). Each force goes, in contact order, into the
// owner's sum and, when the other particle is in the block too, into its sum; otherwise into the
// contact's `external` slot for the other's gather. Dissipation goes into the block's sums.
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <array>

#include "rubble/engine/dem/contact_kernels.hpp"
#include "rubble/engine/dem/dem_passes.hpp"

namespace rubble::dem {

namespace {

using Slots = std::array<Index, kLanes>;
constexpr std::size_t kAhead = 8 * kLanes;  // prefetch distance, contacts (2, 4 and 8 tiles measured the same)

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

// Particle state of each lane's owner or other side (triples: Vec3 arrays and SphereConstants).
struct Side {
    Slots slot;
    LaneOffsets vector;
    explicit Side(const Slots& s) : slot(s) {
        for (int l = 0; l < kLanes; ++l) vector.v[l] = static_cast<std::int32_t>(3 * s[l]);
    }
    V3<Lane> of(const std::vector<Vec3>& a) const { return gatherTriples(a.data()->data(), vector); }
    V3<Lane> of(const std::vector<SphereConstants>& a) const { return gatherTriples(&a.data()->r, vector); }
};

// Per-contact arrays of the tile [k0, k0 + count), one SIMD vector per component: lanes past count
// read zero and are not stored. Single-precision arrays (DashpotMemory) are widened to double.
struct Tile {
    std::size_t k0, count;
    LaneMask valid;
    Tile(std::size_t first, std::size_t n) : k0(first), count(n) {
        valid = Lane([](auto l) { return static_cast<double>(l); }) < Lane(static_cast<double>(n));
    }
    template <class Scalar>
    Lane load(const std::vector<Scalar>& a) const {
        if (count == kLanes)
            return stdx::static_simd_cast<Lane>(stdx::fixed_size_simd<Scalar, kLanes>(a.data() + k0, stdx::element_aligned));
        return Lane([&](auto l) { return static_cast<std::size_t>(l) < count ? static_cast<double>(a[k0 + l]) : 0.0; });
    }
    template <class Scalar>
    V3<Lane> load(const Columns3<Scalar>& a) const {
        return {load(a.x), load(a.y), load(a.z)};
    }
    template <class Scalar>
    void store(std::vector<Scalar>& a, const Lane& v) const {
        if (count == kLanes) {
            stdx::static_simd_cast<stdx::fixed_size_simd<Scalar, kLanes>>(v).copy_to(a.data() + k0, stdx::element_aligned);
            return;
        }
        for (std::size_t l = 0; l < count; ++l) a[k0 + l] = static_cast<Scalar>(v[static_cast<int>(l)]);
    }
    template <class Scalar>
    void store(Columns3<Scalar>& a, const V3<Lane>& v) const {
        store(a.x, v.x);
        store(a.y, v.y);
        store(a.z, v.z);
    }
};

// Lanes to memory, then per contact: the AoS per-contact arrays take whole records.
struct Spilled {
    alignas(64) double x[kLanes], y[kLanes], z[kLanes];
    explicit Spilled(const V3<Lane>& v) {
        v.x.copy_to(x, stdx::vector_aligned);
        v.y.copy_to(y, stdx::vector_aligned);
        v.z.copy_to(z, stdx::vector_aligned);
    }
    Vec3 operator[](std::size_t l) const { return {x[l], y[l], z[l]}; }
};

/// The law of each lane's material pair: one broadcast when the tile has a single pair (the usual case).
LawOf<Lane> tileLaw(const ContactTable& table, const Particles& p, const Side& a, const Side& b) {
    std::array<const PairLaw*, kLanes> laws;
    bool uniform = true;
    for (int l = 0; l < kLanes; ++l) {
        laws[l] = &table.law(p.material[a.slot[l]], p.material[b.slot[l]]);
        uniform &= laws[l] == laws[0];
    }
    if (uniform) {
        const PairLaw& l = *laws[0];
        return {Lane(l.kn_absolute), Lane(l.norm_k), Lane(l.shear_k),         Lane(l.cn_factor),
                Lane(l.ct_factor),   Lane(l.friction), Lane(l.rolling_friction), LaneMask(l.clip_tension)};
    }
    LawOf<Lane> law{Lane([&](auto l) { return laws[l]->kn_absolute; }),
                    Lane([&](auto l) { return laws[l]->norm_k; }),
                    Lane([&](auto l) { return laws[l]->shear_k; }),
                    Lane([&](auto l) { return laws[l]->cn_factor; }),
                    Lane([&](auto l) { return laws[l]->ct_factor; }),
                    Lane([&](auto l) { return laws[l]->friction; }),
                    Lane([&](auto l) { return laws[l]->rolling_friction; }),
                    LaneMask(false)};
    for (int l = 0; l < kLanes; ++l) law.clip_tension[l] = laws[l]->clip_tension;
    return law;
}

/// Contacts [k0, k0 + count) of the half list, count <= kLanes, owned by the particle block
/// [first, last); `external` is the next external slot of the block.
template <bool Friction, bool Rolling>
[[gnu::flatten]] void pairTile(Particles& p, PairContacts& pc, const ContactTable& table, double dt, std::size_t k0,
                               std::size_t count, Index first, Index last, Index& external, bool measure_energy,
                               DissipationOf<Lane>& diss, Lane& elastic, PairPassResult& acc) {
    // The other sides of a tile kAhead contacts on are random slots: fetch them while this tile runs.
    const std::size_t ahead_end = std::min(pc.size(), k0 + kAhead + kLanes);
    for (std::size_t k = k0 + kAhead; k < ahead_end; ++k) {
        const Index j = pc.other[k];
        __builtin_prefetch(&p.x[j]);
        __builtin_prefetch(&p.v[j]);
        if constexpr (Friction) __builtin_prefetch(&p.w[j]);
        __builtin_prefetch(&p.constants[j]);
        __builtin_prefetch(&p.material[j]);
        __builtin_prefetch(&pc.force_sum[j], 1);
    }
    Slots owner, other;  // padding lanes repeat the tile's first contact
    for (int l = 0; l < kLanes; ++l) {
        const std::size_t k = k0 + (static_cast<std::size_t>(l) < count ? l : 0);
        owner[l] = pc.owner[k];
        other[l] = pc.other[k];
    }
    const Side a(owner), b(other);
    const Tile tile(k0, count);
    const V3<Lane> d = a.of(p.x) - b.of(p.x);
    const V3<Lane> ca = a.of(p.constants), cb = b.of(p.constants);  // (r, K r, 1/m)
    const Lane &ri = ca.x, &rj = cb.x;
    const Lane reach = ri + rj;
    const Lane dist2 = dot(d, d);
    const LaneMask touching = tile.valid && dist2 < reach * reach;
    const LaneMask apart = dist2 > Lane(0.0);
    const Lane dist = sqrtOf(dist2);
    const V3<Lane> n = select(apart, (Lane(1.0) / select(apart, dist, Lane(1.0))) * d,
                              V3<Lane>{Lane(0.0), Lane(0.0), Lane(1.0)});
    const Lane delta = reach - dist;

    // Eq. 16-17 inline: k_n = NormK (K r)_i (K r)_j / ((K r)_i + (K r)_j), m* k_n = k_n / (1/m_i + 1/m_j).
    const LawOf<Lane> law = tileLaw(table, p, a, b);
    const Lane &kri = ca.y, &krj = cb.y;
    const Lane kn = select(law.kn_absolute > Lane(0.0), law.kn_absolute, law.norm_k * kri * krj / (kri + krj));
    const Lane mk = kn / (ca.z + cb.z);

    V3<Lane> vrel = a.of(p.v) - b.of(p.v);
    V3<Lane> wi{}, wj{}, shear{}, tangential_damping{};
    if constexpr (Friction) {
        wi = a.of(p.w);
        wj = b.of(p.w);
        vrel = vrel - cross(ri * wi + rj * wj, n);
        shear = tile.load(pc.shear);
        tangential_damping = tile.load(pc.dashpots.tangential);
    }
    Lane normal_damping = tile.load(pc.dashpots.normal);
    const ContactForce<Lane> c = contactForce<Friction>(law, kn, mk, delta, touching, n, vrel, dt, normal_damping,
                                                        shear, tangential_damping, diss);
    V3<Lane> torque_arm{}, rolling{};
    if constexpr (Friction) torque_arm = cross(n, c.tangential);
    if constexpr (Rolling)
        rolling = rollingMoment(wi - wj, n, law.rolling_friction, c.fn, ri * rj / reach, dt, diss.rolling);
    if (measure_energy) elastic += select(touching, contactElasticEnergy(kn, delta, c.kt, shear), Lane(0.0));

    const Lane r_small = minOf(ri, rj);
    const LaneMask deep = touching && delta > Lane(acc.max_overlap_ratio) * r_small;
    if (stdx::any_of(deep))
        for (int l = 0; l < kLanes; ++l)
            if (deep[l] && delta[l] > acc.max_overlap_ratio * r_small[l]) {
                acc.max_overlap_ratio = delta[l] / r_small[l];
                acc.worst_a = p.id[owner[l]];
                acc.worst_b = p.id[other[l]];
            }

    tile.store(pc.dashpots.normal, normal_damping);
    if constexpr (Friction) {
        tile.store(pc.dashpots.tangential, tangential_damping);
        tile.store(pc.shear, shear);
    }
    const Spilled force(c.force), arm(torque_arm), moment(rolling);
    for (std::size_t l = 0; l < count; ++l) {
        const Index i = owner[l], j = other[l];
        const Vec3 f = force[l];
        pc.force_sum[i] += f;
        if constexpr (Friction) pc.torque_sum[i] -= p.r[i] * arm[l];
        if constexpr (Rolling) pc.torque_sum[i] += moment[l];
        if (j >= first && j < last) {
            pc.force_sum[j] -= f;
            if constexpr (Friction) pc.torque_sum[j] -= p.r[j] * arm[l];
            if constexpr (Rolling) pc.torque_sum[j] -= moment[l];
        } else {
            const Index slot = pc.external_target[external];
            pc.external[slot] = {f, arm[l]};
            if constexpr (Rolling) pc.external_rolling[slot] = moment[l];
            ++external;
        }
    }
}
}  // namespace

template <bool Friction, bool Rolling>
PairPassResult pairForces(Scene& scene, bool measure_energy) {
    Particles& p = scene.particles;
    PairContacts& pc = scene.pairs;
    const ContactTable& table = scene.contact_table;
    const double dt = scene.dt;
    const std::size_t n = p.size();
    return tbb::parallel_deterministic_reduce(
        tbb::blocked_range<std::size_t>(0, (n + kForceBlock - 1) / kForceBlock, 1), PairPassResult{},
        [&](const tbb::blocked_range<std::size_t>& blocks, PairPassResult acc) {
            for (std::size_t block = blocks.begin(); block != blocks.end(); ++block) {
                const Index first = static_cast<Index>(block * kForceBlock);
                const Index last = static_cast<Index>(std::min<std::size_t>(n, first + kForceBlock));
                std::fill(pc.force_sum.begin() + first, pc.force_sum.begin() + last, Vec3::Zero());
                if constexpr (Friction)
                    std::fill(pc.torque_sum.begin() + first, pc.torque_sum.begin() + last, Vec3::Zero());
                DissipationOf<Lane> diss;
                Lane elastic(0.0);
                Index external = pc.external_begin[block];
                const std::size_t end = pc.row[last];
                for (std::size_t k0 = pc.row[first]; k0 < end; k0 += kLanes)
                    pairTile<Friction, Rolling>(p, pc, table, dt, k0, std::min<std::size_t>(kLanes, end - k0), first,
                                                last, external, measure_energy, diss, elastic, acc);
                acc.dissipated += laneSum(diss);
                acc.elastic += laneSum(elastic);
            }
            return acc;
        },
        join);
}

template PairPassResult pairForces<false, false>(Scene&, bool);
template PairPassResult pairForces<true, false>(Scene&, bool);
template PairPassResult pairForces<true, true>(Scene&, bool);

}  // namespace rubble::dem
