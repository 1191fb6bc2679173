// BroadPhase::rebuild: cell sort + permutation, pair and wall candidate lists, history remap by
// (id_i, id_j) and (id, primitive), incoming CSR for the gather.
#include "rubble/engine/search/broad_phase.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>

namespace rubble {

namespace {

double largestDiameter(const Particles& p) {
    return p.size() ? 2.0 * *std::max_element(p.r.begin(), p.r.end()) : 1.0;
}

/// History of one contact, keyed so that it survives re-sorting: key = (id_a << 32 | id_b);
/// vectors are in the view of the body with id_a.
struct History {
    std::uint64_t key;
    Vec3 shear;
    Vec3 tangential_damping;
    double damping_force_prev;
};

std::uint64_t pairKey(Index a, Index b) { return static_cast<std::uint64_t>(a) << 32 | b; }

/// Per-contact history arrays of one contact list (vectors empty when friction is off).
struct HistoryArrays {
    std::vector<Vec3>& shear;
    std::vector<Vec3>& tangential_damping;
    std::vector<double>& damping_force_prev;

    bool carries(std::size_t k) const {
        return damping_force_prev[k] != 0.0 || (!shear.empty() && (shear[k] != Vec3::Zero() || tangential_damping[k] != Vec3::Zero()));
    }
    History save(std::uint64_t key, std::size_t k, bool flip) const {
        const double sign = flip ? -1.0 : 1.0;
        const bool f = !shear.empty();
        return {key, f ? Vec3(sign * shear[k]) : Vec3::Zero(), f ? Vec3(sign * tangential_damping[k]) : Vec3::Zero(),
                damping_force_prev[k]};
    }
    void resize(std::size_t n, bool friction) {
        damping_force_prev.resize(n);
        shear.resize(friction ? n : 0);
        tangential_damping.resize(friction ? n : 0);
    }
};

template <class KeyOf>
void restore(std::vector<History>& saved, std::size_t count, KeyOf&& keyOf, HistoryArrays h) {
    std::sort(saved.begin(), saved.end(), [](const History& a, const History& b) { return a.key < b.key; });
    const bool friction = !h.shear.empty();
    tbb::parallel_for(std::size_t(0), count, [&](std::size_t k) {
        bool flip = false;
        const std::uint64_t key = keyOf(k, flip);
        auto it = std::lower_bound(saved.begin(), saved.end(), key,
                                   [](const History& hist, std::uint64_t v) { return hist.key < v; });
        const bool found = it != saved.end() && it->key == key;
        const double sign = flip ? -1.0 : 1.0;
        h.damping_force_prev[k] = found ? it->damping_force_prev : 0.0;
        if (friction) {
            h.shear[k] = found ? Vec3(sign * it->shear) : Vec3::Zero();
            h.tangential_damping[k] = found ? Vec3(sign * it->tangential_damping) : Vec3::Zero();
        }
    });
}

}  // namespace

BroadPhase::BroadPhase(const Scene& scene)
    : skin_(scene.skin()), grid_(largestDiameter(scene.particles) + scene.skin()) {}

void BroadPhase::rebuild(Scene& scene) {
    Particles& p = scene.particles;
    PairContacts& pc = scene.pairs;
    WallContacts& wc = scene.wall_contacts;
    const bool friction = p.rotating();
    const std::size_t n = p.size();

    // 1. Save the history of contacts that carry some.
    HistoryArrays pair_arrays{pc.shear, pc.tangential_damping_prev, pc.damping_force_prev};
    HistoryArrays wall_arrays{wc.shear, wc.tangential_damping_prev, wc.damping_force_prev};
    std::vector<History> pair_hist, wall_hist;
    for (std::size_t i = 0; i + 1 < pc.row.size(); ++i)
        for (Index k = pc.row[i]; k < pc.row[i + 1]; ++k) {
            if (!pair_arrays.carries(k)) continue;
            const Index a = p.id[i], b = p.id[pc.other[k]];
            pair_hist.push_back(pair_arrays.save(a < b ? pairKey(a, b) : pairKey(b, a), k, a > b));
        }
    for (std::size_t i = 0; i + 1 < wc.row.size(); ++i)
        for (Index k = wc.row[i]; k < wc.row[i + 1]; ++k)
            if (wall_arrays.carries(k)) wall_hist.push_back(wall_arrays.save(pairKey(p.id[i], wc.primitive[k]), k, false));

    // 2. Re-sort particles by cell for locality, bin them, sweep for pairs.
    const std::vector<Index> order = grid_.cellOrder(p.x, p.id);
    p.permute(order);
    grid_.build(p.x);
    grid_.findPairs(p.x, p.r, skin_, pc.row, pc.other);
    const std::size_t np = pc.size();
    pc.force.assign(np, Vec3::Zero());
    pair_arrays.resize(np, friction);
    pc.torque_arm.assign(friction ? np : 0, Vec3::Zero());
    if (scene.contact_table.anyRollingFriction() && friction) pc.rolling.assign(np, Vec3::Zero());
    else pc.rolling.clear();

    // Owner of each pair, needed for the incoming CSR and the history keys.
    std::vector<Index> owner(np);
    tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
        for (Index k = pc.row[i]; k < pc.row[i + 1]; ++k) owner[k] = static_cast<Index>(i);
    });
    restore(pair_hist, np,
            [&](std::size_t k, bool& flip) {
                const Index a = p.id[owner[k]], b = p.id[pc.other[k]];
                flip = a > b;
                return a < b ? pairKey(a, b) : pairKey(b, a);
            },
            pair_arrays);

    // 3. Incoming CSR: for particle j, the pairs where it is `other`, ascending pair index.
    pc.incoming_row.assign(n + 1, 0);
    for (std::size_t k = 0; k < np; ++k) ++pc.incoming_row[pc.other[k] + 1];
    for (std::size_t j = 0; j < n; ++j) pc.incoming_row[j + 1] += pc.incoming_row[j];
    pc.incoming_pair.resize(np);
    {
        std::vector<Index> fill(pc.incoming_row.begin(), pc.incoming_row.end() - 1);
        for (std::size_t k = 0; k < np; ++k) pc.incoming_pair[fill[pc.other[k]]++] = static_cast<Index>(k);
    }

    // 4. Particle–wall candidates within r + skin of each primitive.
    const auto& prims = scene.walls.primitives;
    wc.row.assign(n + 1, 0);
    if (!prims.empty()) {
        std::vector<Index> count(n, 0);
        tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
            Index c = 0;
            for (const auto& prim : prims)
                if (wallProximity(prim, p.x[i]).distance < p.r[i] + skin_) ++c;
            count[i] = c;
        });
        for (std::size_t i = 0; i < n; ++i) wc.row[i + 1] = wc.row[i] + count[i];
        wc.primitive.resize(wc.row[n]);
        tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
            Index k = wc.row[i];
            for (std::size_t q = 0; q < prims.size(); ++q)
                if (wallProximity(prims[q], p.x[i]).distance < p.r[i] + skin_) wc.primitive[k++] = static_cast<Index>(q);
        });
    } else {
        wc.primitive.clear();
    }
    const std::size_t nw = wc.size();
    wc.force.assign(nw, Vec3::Zero());
    wall_arrays.resize(nw, friction);
    std::vector<Index> wall_owner(nw);
    for (std::size_t i = 0; i < n; ++i)
        for (Index k = wc.row[i]; k < wc.row[i + 1]; ++k) wall_owner[k] = static_cast<Index>(i);
    restore(wall_hist, nw,
            [&](std::size_t k, bool& flip) {
                flip = false;
                return pairKey(p.id[wall_owner[k]], wc.primitive[k]);
            },
            wall_arrays);

    p.x_build = p.x;
    ++scene.rebuilds;
}

}  // namespace rubble
