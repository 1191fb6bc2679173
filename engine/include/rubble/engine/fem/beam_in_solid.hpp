// Rebar tied into concrete (LS-DYNA *CONSTRAINED_BEAM_IN_SOLID, physics.md §4.4, CDIR = 0, NCOUP = 0):
// every beam node of the tied parts is bound to the natural coordinates xi of its host hexahedron
// (found once by Newton inversion of x(xi) = sum N_I(xi) x_I); its mass and force go to the host
// nodes with the weights N_I(xi), and it follows them, x = sum N_I x_I, v = sum N_I v_I. The same
// weights carry force and motion, so momentum is conserved to round-off. A tie is released when its
// host erodes: the node takes its own mass back (with the momentum it had) and moves freely.
#pragma once

#include "rubble/engine/types.hpp"

#include <array>
#include <optional>
#include <span>
#include <vector>

namespace rubble {

struct FeMesh;

/// The ties, one per tied beam node (state: the masses they moved live in FeNodes::mass).
struct BeamInSolidTies {
    std::vector<Index> node;                   ///< the tied beam node
    std::vector<Index> host;                   ///< its host hexahedron
    std::vector<Vec3> xi;                      ///< natural coordinates in the host, each in [-1, 1]
    std::vector<std::array<double, 8>> weight; ///< N_I(xi), I in the host's node order
    std::vector<double> mass;                  ///< the node's own mass, carried by the hosts while tied
    std::vector<std::uint8_t> active;          ///< 0 once released (host eroded)

    std::size_t size() const { return node.size(); }
};

namespace fem {

/// Trilinear shape functions N_I(xi) = (1 + xi_I xi)(1 + eta_I eta)(1 + zeta_I zeta) / 8 in the
/// LS-DYNA node order of the hexahedron.
std::array<double, 8> hexShapeFunctions(const Vec3& xi);

/// Natural coordinates of `point` in the hexahedron with corners `x` by Newton's method on
/// sum N_I(xi) x_I = point, or nothing when the point lies outside it (|xi_k| > 1 + tolerance) or
/// the iteration does not converge (a degenerate element). A point within the tolerance of a face
/// is clamped onto it.
std::optional<Vec3> hexNaturalCoordinates(const std::array<Vec3, 8>& x, const Vec3& point, double tolerance = 1e-8);

/// *CONSTRAINED_BEAM_IN_SOLID: ties every node of the beams of `beam_parts` to the first (lowest
/// index) alive hexahedron of `solid_parts` that contains it; moves the node onto sum N_I x_I, its
/// mass to the host nodes (N_I m) and its momentum with it (the host velocities become the
/// mass-weighted mean). Returns the number of new ties. Throws std::invalid_argument, naming the
/// node and its position, when a node lies in no hexahedron of those parts, is used by a
/// hexahedron itself, is already tied or has prescribed motion, or when a part index is out of range.
std::size_t tieBeamsInSolids(FeMesh& mesh, std::span<const Index> beam_parts, std::span<const Index> solid_parts);

/// Releases tie `t` (if active): the hosts give back N_I m, the node gets its mass back and the
/// velocity sum N_I v_I (momentum conserved). Returns the kinetic energy this takes out, J (>= 0:
/// the node and its hosts stop sharing one velocity field).
double releaseTie(FeMesh& mesh, Index t);

/// Releases the ties whose host hexahedron is no longer alive (in tie order); returns the kinetic
/// energy taken out, J. The erosion pass should call this right after it clears Hexahedra::alive.
double releaseTiesOfErodedHosts(FeMesh& mesh);

/// The distinct host hexahedra of the ties (released ones included), increasing. Host group g
/// owns the transfer slots 8 H + 2 B + 8 g + k, k the host's node: the ties of one host share them.
std::vector<Index> tieHostGroups(const BeamInSolidTies& ties);

/// Fixed-order gather plan of the force transfer (rebuilt when the mesh changes shape): the ties
/// grouped by host hexahedron (tieHostGroups), in tie order within a group, laid out in that order
/// (so that one pass over the groups reads them in sequence): each tie's weights and beam slots.
struct TieTransferPlan {
    std::size_t tie_slot_offset = 0;            ///< slot of host group g, host node k: tie_slot_offset + 8 g + k
    std::vector<Index> group_begin;             ///< size groups + 1, into the entries below
    std::vector<Index> tie;                     ///< entry -> its tie
    std::vector<std::array<double, 8>> weight;  ///< entry -> N_k(xi) of its tie
    std::vector<Index> slot_begin;              ///< size entries + 1, into `slot`
    std::vector<Index> slot;                    ///< beam slots 8 H + 2 b + k of the entry's tied node, increasing

    std::size_t groups() const { return group_begin.size() - 1; }
};
TieTransferPlan buildTieTransferPlan(const FeMesh& mesh);

/// Writes, for every host group, sum over its active ties of N_k(xi) times the sum of the tied
/// node's beam slot forces into the group's slot 8 H + 2 B + 8 g + k (zero once all are released),
/// which the node CSR gathers onto host node k. The hexahedron slots keep the element's own forces
/// (its work account reads them). Runs after the element passes and before the node pass.
void transferTiedForces(const FeMesh& mesh, const TieTransferPlan& plan, std::span<Vec3> slot_force);

/// x = sum N_I x_I and v = sum N_I v_I for every active tie (after the node pass), host by host.
void followHosts(FeMesh& mesh, const TieTransferPlan& plan);

}  // namespace fem
}  // namespace rubble
