// BroadPhase::rebuild: cell sort + permutation, pair and wall candidate lists, history remap by
// the bodies' new slots (slot_i, slot_j) and (slot, primitive), hand-over slots and incoming CSR of block-crossing pairs.
#include "rubble/engine/search/broad_phase.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>

namespace rubble {

namespace {

/// Resizes a per-contact array, reserving a quarter more when it must grow: contact counts
/// fluctuate from rebuild to rebuild, and each reallocation faults in fresh pages.
template <class T>
void resizeWithHeadroom(std::vector<T>& v, std::size_t n) {
    if (n > v.capacity()) v.reserve(n + n / 4);
    v.resize(n);
}

double largestDiameter(const Particles& p) {
    return p.size() ? 2.0 * *std::max_element(p.r.begin(), p.r.end()) : 1.0;
}

/// Per-contact history arrays of one contact list (shear and tangential dashpots empty when friction is off).
struct HistoryArrays {
    Columns3<double>& shear;
    DashpotMemory& dashpots;

    bool carries(std::size_t k) const { return dashpots.holdsForce(k) || (!shear.empty() && !shear.isZero(k)); }
    SavedHistory save(Index b, std::size_t k, bool flip) const {
        SavedHistory h{Vec3::Zero(), b, dashpots.normal[k], Eigen::Vector3f::Zero()};
        if (shear.empty()) return h;
        const double sign = flip ? -1.0 : 1.0;
        h.shear = sign * shear[k];
        h.tangential_damping = (sign * dashpots.tangential[k]).cast<float>();
        return h;
    }
    void resize(std::size_t n, bool friction) {
        resizeWithHeadroom(dashpots.normal, n);
        for (auto* v : {&shear.x, &shear.y, &shear.z}) resizeWithHeadroom(*v, friction ? n : 0);
        auto& t = dashpots.tangential;
        for (auto* v : {&t.x, &t.y, &t.z}) resizeWithHeadroom(*v, friction ? n : 0);
    }
    /// Fills contact k from a saved history (or clears it), flipping vectors to the other view.
    void load(std::size_t k, const SavedHistory* h, bool flip) {
        dashpots.normal[k] = h ? h->normal_damping : 0.0f;
        if (shear.empty()) return;
        const double sign = flip ? -1.0 : 1.0;
        shear.set(k, h ? Vec3(sign * h->shear) : Vec3::Zero());
        dashpots.tangential.set(k, h ? Vec3(sign * h->tangential_damping.cast<double>()) : Vec3::Zero());
    }
};

/// Saved histories as a CSR by the first body's (new) slot, placed by counting (no sort) into
/// buffers that live as long as the broad phase, so rebuilds do not fault in fresh pages.
class HistoryStore {
public:
    HistoryStore(std::vector<Index>& row, std::vector<SavedHistory>& entries, std::vector<Index>& fill)
        : row_(row), entries_(entries), fill_(fill) {}
    /// Two parallel passes over the owners: `each(i, visit)` calls visit(a, b, k, flip) for every
    /// contact k of owner slot i that carries history (held in `arrays`), a being the smaller slot.
    /// Entries land in their row in any order; find() matches the unique (a, b), so the result
    /// does not depend on it.
    template <class Each>
    void build(std::size_t slots, std::size_t owners, const HistoryArrays& arrays, Each&& each) {
        row_.assign(slots + 1, 0);
        const auto owner_range = tbb::blocked_range<std::size_t>(0, owners, 4096);
        tbb::parallel_for(owner_range, [&](const tbb::blocked_range<std::size_t>& r) {
            for (std::size_t i = r.begin(); i != r.end(); ++i)
                each(i, [&](Index a, Index, std::size_t, bool) {
                    std::atomic_ref<Index>(row_[a + 1]).fetch_add(1, std::memory_order_relaxed);
                });
        });
        for (std::size_t a = 0; a < slots; ++a) row_[a + 1] += row_[a];
        entries_.resize(row_[slots]);
        fill_.assign(row_.begin(), row_.end() - 1);
        tbb::parallel_for(owner_range, [&](const tbb::blocked_range<std::size_t>& r) {
            for (std::size_t i = r.begin(); i != r.end(); ++i)
                each(i, [&](Index a, Index b, std::size_t k, bool flip) {
                    entries_[std::atomic_ref<Index>(fill_[a]).fetch_add(1, std::memory_order_relaxed)] = arrays.save(b, k, flip);
                });
        });
    }
    const SavedHistory* find(Index a, Index b) const {
        for (Index k = row_[a]; k < row_[a + 1]; ++k)
            if (entries_[k].b == b) return &entries_[k];
        return nullptr;
    }

private:
    std::vector<Index>& row_;
    std::vector<SavedHistory>& entries_;
    std::vector<Index>& fill_;
};

}  // namespace

BroadPhase::BroadPhase(const Scene& scene)
    : skin_(scene.skin()), grid_(largestDiameter(scene.particles) + scene.skin()) {}

void BroadPhase::rebuild(Scene& scene) {
    Particles& p = scene.particles;
    PairContacts& pc = scene.pairs;
    WallContacts& wc = scene.wall_contacts;
    const bool friction = p.rotating();
    const std::size_t n = p.size();

    // 1. The new storage order (by cell, for locality); order[new] = old slot.
    const std::vector<Index> order = grid_.cellOrder(p.x, p.id);
    new_slot_.resize(n);
    tbb::parallel_for(std::size_t(0), n, [&](std::size_t s) { new_slot_[order[s]] = static_cast<Index>(s); });

    // 2. Save the history of contacts that carry some, filed by the new slots of their bodies:
    //    between rebuilds particles barely move, so the store is written and read almost in order.
    HistoryArrays pair_arrays{pc.shear, pc.dashpots};
    HistoryArrays wall_arrays{wc.shear, wc.dashpots};
    HistoryStore pair_hist(history_row_[0], history_[0], history_fill_), wall_hist(history_row_[1], history_[1], history_fill_);
    pair_hist.build(n, pc.row.empty() ? 0 : n, pair_arrays, [&](std::size_t i, auto&& visit) {
        for (Index k = pc.row[i]; k < pc.row[i + 1]; ++k) {
            if (!pair_arrays.carries(k)) continue;
            const Index a = new_slot_[i], b = new_slot_[pc.other[k]];
            visit(std::min(a, b), std::max(a, b), k, a > b);
        }
    });
    wall_hist.build(n, wc.row.empty() ? 0 : n, wall_arrays, [&](std::size_t i, auto&& visit) {
        for (Index k = wc.row[i]; k < wc.row[i + 1]; ++k)
            if (wall_arrays.carries(k)) visit(new_slot_[i], wc.primitive[k], k, false);
    });

    // 3. Re-sort, bin, sweep for pairs.
    p.permute(order);
    grid_.build(p.x);
    grid_.findPairs(p.x, p.r, skin_, pc.row, pc.other);
    const std::size_t np = pc.size();
    pair_arrays.resize(np, friction);

    resizeWithHeadroom(pc.owner, np);
    tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
        const Index a = static_cast<Index>(i);
        for (Index k = pc.row[i]; k < pc.row[i + 1]; ++k) {
            const Index b = pc.other[k];
            pc.owner[k] = a;
            pair_arrays.load(k, pair_hist.find(std::min(a, b), std::max(a, b)), a > b);
        }
    });

    // 4. Force blocks: the e-th pair (in pair order) whose other side lies outside the owner's block
    //    hands its share to slot external_target[e]; slots are grouped by receiving particle j
    //    (incoming_row), ascending in e within each group.
    const std::size_t blocks = (n + kForceBlock - 1) / kForceBlock;
    const auto crosses = [&](std::size_t k) { return pc.other[k] / kForceBlock != pc.owner[k] / kForceBlock; };
    const auto contactsOf = [&](std::size_t b) {
        return std::pair<std::size_t, std::size_t>(pc.row[b * kForceBlock], pc.row[std::min(n, (b + 1) * kForceBlock)]);
    };
    pc.external_begin.assign(blocks + 1, 0);
    pc.incoming_row.assign(n + 1, 0);
    tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
        const auto [k0, k1] = contactsOf(b);
        Index crossing = 0;
        for (std::size_t k = k0; k < k1; ++k)
            if (crosses(k)) {
                ++crossing;
                std::atomic_ref<Index>(pc.incoming_row[pc.other[k] + 1]).fetch_add(1, std::memory_order_relaxed);
            }
        pc.external_begin[b + 1] = crossing;
    });
    for (std::size_t b = 0; b < blocks; ++b) pc.external_begin[b + 1] += pc.external_begin[b];
    for (std::size_t j = 0; j < n; ++j) pc.incoming_row[j + 1] += pc.incoming_row[j];
    const std::size_t ne = pc.incoming_row[n];
    resizeWithHeadroom(pc.external, ne);  // every slot is written by the next force pass
    resizeWithHeadroom(pc.external_rolling, scene.contact_table.anyRollingFriction() && friction ? ne : 0);
    resizeWithHeadroom(pc.external_target, ne);
    std::vector<Index>& pair_of_slot = incoming_scratch_;  // slot -> e, then inverted
    pair_of_slot.resize(ne);
    history_fill_.assign(pc.incoming_row.begin(), pc.incoming_row.end() - 1);
    tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
        const auto [k0, k1] = contactsOf(b);
        Index e = pc.external_begin[b];
        for (std::size_t k = k0; k < k1; ++k)
            if (crosses(k))
                pair_of_slot[std::atomic_ref<Index>(history_fill_[pc.other[k]]).fetch_add(1, std::memory_order_relaxed)] = e++;
    });
    // Each particle's slots take its pairs in ascending e, whatever order they were filed in, so its
    // gather sums them in pair order.
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t j = r.begin(); j != r.end(); ++j) {
            const auto first = pair_of_slot.begin() + pc.incoming_row[j], last = pair_of_slot.begin() + pc.incoming_row[j + 1];
            std::sort(first, last);
            for (auto it = first; it != last; ++it) pc.external_target[*it] = static_cast<Index>(it - pair_of_slot.begin());
        }
    });
    pc.force_sum.resize(n);
    pc.torque_sum.resize(friction ? n : 0);

    // 5. Particle–wall candidates within r + skin of each primitive.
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
    tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) {
        for (Index k = wc.row[i]; k < wc.row[i + 1]; ++k) wall_arrays.load(k, wall_hist.find(static_cast<Index>(i), wc.primitive[k]), false);
    });

    p.x_build = p.x;
    ++scene.rebuilds;
}

}  // namespace rubble
