// Persistent contact candidates from the broad phase, in CSR form by owner slot, with the
// tangential-spring history (Eq. 15), the per-particle force sums of the fixed force blocks and the
// hand-over slots of block-crossing pairs. History is carried across rebuilds by stable ids.
#pragma once

#include "rubble/engine/types.hpp"

#include <vector>

namespace rubble {

/// Particles are split into fixed blocks of this many slots. A contact whose two particles share a
/// block adds its force straight into both particles' sums; one that crosses blocks hands the other
/// side's share over through `external`. Fixed (not per thread), so sums are thread-count independent.
inline constexpr Index kForceBlock = 2048;

/// What a block-crossing contact hands to the other particle's gather, side by side in one cache line.
struct PairForce {
    Vec3 force = Vec3::Zero();       ///< contact force on the owner this step (the other gets -force)
    Vec3 torque_arm = Vec3::Zero();  ///< n x F_t: torque on i is -r_i * this, on j is -r_j * this
};

/// Particle–particle half list: pair k joins owner i (row i) and other[k]; each pair once.
struct PairContacts {
    std::vector<Index> row;      ///< size N+1: pairs of owner i are [row[i], row[i+1])
    std::vector<Index> owner;    ///< owner slot of each pair (the flat force loop reads it)
    std::vector<Index> other;    ///< other particle's slot
    std::vector<Vec3> shear;     ///< tangential spring, owner's view (friction only)
    std::vector<double> damping_force_prev;  ///< normal dashpot force of the last step (energy)
    std::vector<Vec3> tangential_damping_prev;  ///< tangential dashpot force of the last step (friction only)

    std::vector<Vec3> force_sum;   ///< per particle: this step's pair force
    std::vector<Vec3> torque_sum;  ///< per particle: this step's pair torque (friction only)
    std::vector<Index> external_begin;     ///< per force block: its first `external` slot (size blocks+1)
    std::vector<PairForce> external;       ///< block-crossing pairs, in pair order
    std::vector<Vec3> external_rolling;    ///< their rolling moment on the owner (rolling only)
    std::vector<Index> incoming_row;       ///< size N+1: block-crossing pairs where particle j is `other`
    std::vector<Index> incoming_external;  ///< their `external` slots, ascending

    std::size_t size() const { return other.size(); }
};

/// Particle–wall candidates, CSR by particle slot.
struct WallContacts {
    std::vector<Index> row;        ///< size N+1
    std::vector<Index> primitive;  ///< wall primitive index
    std::vector<Vec3> shear;       ///< tangential spring (friction only)
    std::vector<double> damping_force_prev;
    std::vector<Vec3> tangential_damping_prev;  ///< friction only
    std::vector<Vec3> force;       ///< force on the particle this step

    std::size_t size() const { return primitive.size(); }
};

}  // namespace rubble
