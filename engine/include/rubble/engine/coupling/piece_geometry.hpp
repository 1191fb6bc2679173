// A sphere centre against one piece of the mesh surface at given node positions: an exterior quad
// face, treated as its two triangles (nodes 0-1-2 and 0-2-3 of the face, whose right-hand normal
// points out of the element), or a rebar segment, treated as a capsule of the bar's radius. Gives
// the contact normal, the gap to the surface, the node weights of the closest point (its barycentric
// coordinates on the triangle, which reproduce the point exactly, so the reaction's moment is right)
// and the feature it lies on (for the one-contact-per-surface rule).
#pragma once

#include "rubble/engine/coupling/mesh_contacts.hpp"

#include <array>
#include <span>

namespace rubble::coupling {

struct PieceProximity {
    Vec3 normal = Vec3::UnitZ();  ///< unit, from the surface to the sphere centre
    /// Centre to the surface: for a face, along its outward normal where the closest point is inside
    /// the face (negative behind it), else the Euclidean distance; for a segment, to the bar's surface.
    double gap = 0.0;
    /// Euclidean distance from the centre to the surface (to the bar's surface for a segment): what
    /// the search compares with the reach.
    double distance = 0.0;
    /// A face whose closest point is on an edge or vertex while the centre lies behind the face's
    /// plane is the neighbouring face's business, not this one's.
    bool admissible = true;
    bool on_boundary = false;      ///< the closest point is on an edge or vertex of the piece's outline
    int node_count = 0;
    std::array<Index, kPieceNodes> nodes{};
    std::array<double, kPieceNodes> weight{};  ///< sum to 1; closest point = sum weight_l x(nodes_l)
    int feature_count = 0;                     ///< nodes of the edge (2) or vertex (1) it lies on
    std::array<Index, 2> feature{};

    /// Overlap of a sphere of radius r (positive: touching), and whether it counts at all.
    double overlap(double r) const { return r - gap; }
    bool touches(double r) const { return admissible && r - gap > 0.0 && gap > -r; }
};

/// Face with nodes q (in kHexFaces order) at positions x.
PieceProximity faceProximity(const std::array<Index, 4>& q, std::span<const Vec3> x, const Vec3& centre);
/// Segment a-b of a bar of radius bar_radius.
PieceProximity segmentProximity(Index a, Index b, double bar_radius, std::span<const Vec3> x, const Vec3& centre);

/// The one-contact rule's test: the closest point of `a` lies on piece `b` (faces: its edge or vertex
/// nodes are nodes of b; segments: its end node is an end of b; a face and a segment never share).
bool sharesPoint(const PieceProximity& a, bool a_segment, const PieceProximity& b, bool b_segment);

/// Faces closer in direction than this (cos 20 degrees) make one smooth stretch of surface.
inline constexpr double kSmoothCreaseCos = 0.9396926207859084;

/// The one-contact rule's other test, for two faces whose closest points are inside them: they
/// share a node and their normals differ by less than the crease angle (a dimple, not a corner).
bool smoothlyJoined(const PieceProximity& a, bool a_segment, const PieceProximity& b, bool b_segment);

}  // namespace rubble::coupling
