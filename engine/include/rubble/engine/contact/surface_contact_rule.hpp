// One contact per smooth piece of surface: the rule that decides which of a sphere's contacts with
// the triangles of a wall, the faces of the mesh or the segments of a bar it feels. A surface made
// of several pieces (a floor of two triangles, the faces around a mesh vertex, the segments of a
// bar) must push a sphere once where it is flat or convex, and once per side in a concave corner.
//
// The rule: the touching candidates are taken nearest first (ties by candidate order). A candidate
// whose closest point lies on the boundary of its piece (an edge or a vertex) is dropped when that
// point also lies on a nearer (or equally near, earlier) touching piece of the same surface: the
// nearer piece already carries that part of the surface. A candidate whose closest point is inside
// its piece is always kept. So:
// - on a flat surface, the piece holding the foot of the perpendicular is kept and every other
//   piece, whose closest point is on an edge or vertex shared along the way, is dropped;
// - on a convex edge or vertex the pieces share one closest point: the first is kept;
// - in a concave corner each side's closest point is inside its piece: both are kept, unless the
//   two pieces lie on one smooth stretch of surface (`smooth(k, j)`: adjacent, their normals within
//   a crease angle; a shallow dimple of a deforming mesh), where only the nearer is kept, so that a
//   sphere in a dimple is pushed once and the push passes from face to face with its spring.
// A dropped candidate names the kept one it leans on (following the chain), so that its history
// (tangential spring, dashpot memories) can move there when a sphere slides across the boundary.
#pragma once

#include <cstddef>
#include <span>

namespace rubble {

/// What the rule reads of one candidate.
struct SurfaceTouch {
    double distance = 0.0;    ///< centre to the piece (signed for one-sided pieces)
    bool touching = false;    ///< overlapping before the rule
    bool on_boundary = false; ///< the closest point is on an edge or vertex of the piece
};

inline constexpr int kKept = -1;

/// For every candidate k, kept_by[k] = kKept when the sphere feels it (or it does not touch), or
/// the index of the kept candidate that carries its part of the surface. `shares(k, j)`: the
/// closest point of candidate k lies on the piece of candidate j (same surface). `smooth(k, j)`,
/// asked of two candidates whose closest points are both inside their pieces: the pieces belong to
/// one smooth stretch of surface. Quadratic in the candidates of one sphere, which are few.
template <class SharesPoint, class Smooth>
void applySurfaceContactRule(std::span<const SurfaceTouch> touch, std::span<int> kept_by, SharesPoint&& shares, Smooth&& smooth) {
    const std::size_t n = touch.size();
    const auto before = [&](std::size_t j, std::size_t k) {
        return touch[j].distance < touch[k].distance || (touch[j].distance == touch[k].distance && j < k);
    };
    for (std::size_t k = 0; k < n; ++k) {
        kept_by[k] = kKept;
        if (!touch[k].touching) continue;
        // The nearest touching piece before k that holds k's closest point (k on its outline), or
        // that continues k's piece smoothly (k's closest point inside, and that piece's too).
        const bool inside = !touch[k].on_boundary;
        int best = kKept;
        for (std::size_t j = 0; j < n; ++j)
            if (j != k && touch[j].touching && before(j, k) &&
                (inside ? !touch[j].on_boundary && smooth(k, j) : shares(k, j)) &&
                (best == kKept || before(j, static_cast<std::size_t>(best))))
                best = static_cast<int>(j);
        kept_by[k] = best;
    }
    // Resolve chains to the kept piece at their end (the links point to nearer pieces: no cycles).
    for (std::size_t k = 0; k < n; ++k)
        while (kept_by[k] != kKept && kept_by[static_cast<std::size_t>(kept_by[k])] != kKept)
            kept_by[k] = kept_by[static_cast<std::size_t>(kept_by[k])];
}

/// The rule for surfaces whose pieces never deform out of their planes (walls): every concave
/// corner keeps both sides.
template <class SharesPoint>
void applySurfaceContactRule(std::span<const SurfaceTouch> touch, std::span<int> kept_by, SharesPoint&& shares) {
    applySurfaceContactRule(touch, kept_by, shares, [](std::size_t, std::size_t) { return false; });
}

}  // namespace rubble
