// Closest points of a sphere centre on a quad face (as two triangles) and on a rebar capsule.
#include "rubble/engine/coupling/piece_geometry.hpp"

#include "rubble/engine/contact/closest_point.hpp"

#include <algorithm>

namespace rubble::coupling {

namespace {

/// Quad-local nodes of each triangle's corners a, b, c.
constexpr int kTriangle[2][3] = {{0, 1, 2}, {0, 2, 3}};

/// Weights below this (relative) put the closest point off that node's side.
constexpr double kOnOutline = 1e-12;

/// The outline feature of a point of the quad from its node weights: one node carrying it is a
/// vertex, two adjacent nodes an edge, anything else (the diagonal 0-2 included) the interior.
int outlineFeature(const std::array<double, 4>& weight, std::array<int, 2>& local) {
    int support = 0;
    for (int l = 0; l < 4; ++l)
        if (weight[l] > kOnOutline) {
            if (support < 2) local[support] = l;
            ++support;
        }
    if (support == 1) return 1;
    if (support == 2 && !(local[0] == 0 && local[1] == 2)) return 2;
    return 0;
}

}  // namespace

PieceProximity faceProximity(const std::array<Index, 4>& q, std::span<const Vec3> x, const Vec3& centre) {
    TrianglePoint best{};
    int tri = 0;
    double best_d2 = 0.0;
    for (int t = 0; t < 2; ++t) {
        const int* c = kTriangle[t];
        const TrianglePoint p = closestPointOnTriangle(centre, x[q[c[0]]], x[q[c[1]]], x[q[c[2]]]);
        const double d2 = (centre - p.point).squaredNorm();
        if (t == 0 || d2 < best_d2) {
            best = p;
            best_d2 = d2;
            tri = t;
        }
    }
    const int* c = kTriangle[tri];
    const Vec3 a = x[q[c[0]]], b = x[q[c[1]]], cc = x[q[c[2]]];
    const Vec3 area = (b - a).cross(cc - a);
    const double area_norm = area.norm();
    const Vec3 outward = area_norm > 0.0 ? Vec3(area / area_norm) : Vec3::UnitZ();
    PieceProximity out;
    out.node_count = 4;
    out.nodes = q;
    out.weight = {0.0, 0.0, 0.0, 0.0};
    for (int k = 0; k < 3; ++k) out.weight[c[k]] = best.weights[k];
    std::array<int, 2> local{};
    out.feature_count = outlineFeature(out.weight, local);
    for (int k = 0; k < out.feature_count; ++k) out.feature[k] = q[local[k]];
    out.on_boundary = out.feature_count > 0;
    const Vec3 u = centre - best.point;
    const double along = u.dot(outward), dist = u.norm();
    const double size = std::sqrt(area_norm);
    out.distance = dist;
    if (!out.on_boundary && best.feature == Feature::Interior) {
        out.normal = outward;
        out.gap = along;
    } else if (!out.on_boundary) {
        // On the diagonal, inside the quad (a crease when the face is warped): signed like the interior.
        out.normal = dist > 1e-12 * size && along > 0.0 ? Vec3(u / dist) : outward;
        out.gap = along > 0.0 ? dist : -dist;
    } else {
        // On the outline: the normal follows the centre (a rounded edge); a centre behind the face's
        // plane there belongs to the face on the other side of the edge.
        out.admissible = along > 0.0;
        out.normal = dist > 1e-12 * size ? Vec3(u / dist) : outward;
        out.gap = dist;
    }
    return out;
}

PieceProximity segmentProximity(Index a, Index b, double bar_radius, std::span<const Vec3> x, const Vec3& centre) {
    const SegmentPoint s = closestPointOnSegment(centre, x[a], x[b]);
    PieceProximity out;
    out.node_count = 2;
    out.nodes = {a, b, 0, 0};
    out.weight = {1.0 - s.t, s.t, 0.0, 0.0};
    const Vec3 u = centre - s.point;
    const double dist = u.norm();
    const Vec3 axis = x[b] - x[a];
    out.normal = dist > 0.0 ? Vec3(u / dist) : axis.unitOrthogonal();
    out.gap = dist - bar_radius;
    out.distance = std::max(0.0, out.gap);
    out.on_boundary = s.feature != Feature::Interior;
    out.feature_count = out.on_boundary ? 1 : 0;
    out.feature[0] = s.feature == Feature::VertexA ? a : b;
    return out;
}

bool sharesPoint(const PieceProximity& a, bool a_segment, const PieceProximity& b, bool b_segment) {
    if (a_segment != b_segment) return false;
    for (int k = 0; k < a.feature_count; ++k) {
        const auto end = b.nodes.begin() + b.node_count;
        if (std::find(b.nodes.begin(), end, a.feature[k]) == end) return false;
    }
    return a.feature_count > 0;
}

bool smoothlyJoined(const PieceProximity& a, bool a_segment, const PieceProximity& b, bool b_segment) {
    if (a_segment || b_segment || a.normal.dot(b.normal) < kSmoothCreaseCos) return false;
    const auto end = b.nodes.begin() + b.node_count;
    for (int k = 0; k < a.node_count; ++k)
        if (std::find(b.nodes.begin(), end, a.nodes[k]) != end) return true;
    return false;
}

}  // namespace rubble::coupling
