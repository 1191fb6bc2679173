// Particle–mesh contact candidates: the pieces of the mesh surface (exterior quad faces of alive
// hexahedra, exposed rebar segments) within reach of each particle, as a CSR by particle slot, with
// the contact history of Eq. 15 (tangential spring, dashpot memories) and the penalty stiffness a
// contact took when it first touched (Eq. 22 with the soft constraint; fixed while it lasts, so its
// elastic energy k (delta - offset)^2 / 2 is exact), the overlap it first touched with (tracked as
// an initial penetration), and the fixed-order gather of the reactions onto the nodes.
#pragma once

#include "rubble/engine/contact_list.hpp"
#include "rubble/engine/search/face_grid.hpp"

#include <array>
#include <vector>

namespace rubble::coupling {

/// A piece of the mesh surface: an exterior face id (6 e + local face, fem::FaceId) below
/// kSegmentBase, or kSegmentBase + beam index for a rebar segment.
inline constexpr PieceId kSegmentBase = 0x80000000u;
constexpr bool isSegment(PieceId p) { return p >= kSegmentBase; }
constexpr Index segmentBeam(PieceId p) { return p - kSegmentBase; }

/// Most nodes a piece hands its reaction to (a quad face; a segment uses two).
inline constexpr int kPieceNodes = 4;

struct MeshContacts {
    std::vector<Index> row;         ///< size particles + 1: candidates of slot i are [row[i], row[i+1])
    std::vector<Index> owners;      ///< slots with at least one candidate, ascending
    std::vector<PieceId> piece;     ///< per candidate, ascending within a row
    std::vector<Index> particle_id; ///< per candidate: the particle's stable id (history survives re-sorts)
    std::vector<double> kn;         ///< penalty stiffness, 0 until the contact first touches
    std::vector<double> mass;       ///< the pair's reduced mass m*, set with kn
    /// Overlap the contact met its piece with (m), set with kn: the spring acts on overlap - offset
    /// and the offset follows the overlap down (LS-DYNA's IGNORE = 1), so a piece that enters the
    /// surface inside a particle (exposed by erosion) pushes only against further penetration.
    std::vector<double> offset;
    Columns3<double> shear;         ///< tangential spring, particle's view (friction only)
    DashpotMemory dashpots;
    /// Reaction of candidate c on its piece's node l, this step: slot kPieceNodes c + l (zero when
    /// the contact does not touch), gathered per node through node_row / node_slot in slot order.
    std::vector<Vec3> slot_force;
    std::vector<Index> nodes;       ///< the nodes that receive any slot, ascending
    std::vector<Index> node_row;    ///< size nodes + 1, into node_slot
    std::vector<Index> node_slot;

    std::size_t size() const { return piece.size(); }
};

}  // namespace rubble::coupling
