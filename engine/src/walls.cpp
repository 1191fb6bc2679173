// Rigid walls: primitive construction, closest-point queries (triangles: contact/closest_point.hpp),
// prescribed translation and the triangle surfaces that draw them.
#include "rubble/engine/walls.hpp"

#include "rubble/engine/contact/closest_point.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace rubble {

namespace {
/// Normal from the closest point q; within round-off of the surface (relative to its size) the
/// direction of p - q is noise, so the fallback normal is used.
WallProximity fromClosestPoint(const Vec3& p, const Vec3& q, const Vec3& fallback_normal, double size) {
    const Vec3 d = p - q;
    const double dist = d.norm();
    if (dist > 1e-12 * size) return {d / dist, dist};
    return {fallback_normal, dist};
}
}  // namespace

WallProximity wallProximity(const WallPrimitive& prim, const Vec3& p, WallPoint* where) {
    switch (prim.kind) {
    case WallPrimitive::Kind::Plane:
        return {prim.b, (p - prim.a).dot(prim.b)};
    case WallPrimitive::Kind::Triangle: {
        const TrianglePoint q = closestPointOnTriangle(p, prim.a, prim.b, prim.c);
        const Vec3 ab = prim.b - prim.a, ac = prim.c - prim.a;
        if (where) *where = {q.point, onBoundary(q.feature)};
        return fromClosestPoint(p, q.point, ab.cross(ac).normalized(), ab.norm() + ac.norm());
    }
    case WallPrimitive::Kind::SolidBox: {
        const Vec3 q = p.cwiseMax(prim.a).cwiseMin(prim.b);
        if (q != p) return fromClosestPoint(p, q, Vec3::UnitZ(), (prim.b - prim.a).norm());
        // Centre inside the box: push out through the nearest face (negative distance).
        double best = std::numeric_limits<double>::infinity();
        Vec3 normal = Vec3::UnitZ();
        for (int k = 0; k < 3; ++k) {
            if (p[k] - prim.a[k] < best) { best = p[k] - prim.a[k]; normal = -Vec3::Unit(k); }
            if (prim.b[k] - p[k] < best) { best = prim.b[k] - p[k]; normal = Vec3::Unit(k); }
        }
        return {normal, -best};
    }
    }
    return {Vec3::UnitZ(), std::numeric_limits<double>::infinity()};
}

bool triangleHolds(const WallPrimitive& prim, const Vec3& point) {
    const double size = (prim.b - prim.a).norm() + (prim.c - prim.a).norm();
    return (closestPointOnTriangle(point, prim.a, prim.b, prim.c).point - point).norm() <= 1e-9 * size;
}

Index Walls::addWall(Wall wall) {
    walls.push_back(std::move(wall));
    return static_cast<Index>(walls.size() - 1);
}

void Walls::addPlane(Index wall, const Vec3& point, const Vec3& normal) {
    const double len = normal.norm();
    if (!(len > 0.0)) throw std::invalid_argument("wall '" + walls[wall].name + "': plane normal is zero");
    primitives.push_back({WallPrimitive::Kind::Plane, wall, point, normal / len, Vec3::Zero()});
}

void Walls::addTriangle(Index wall, const Vec3& a, const Vec3& b, const Vec3& c) {
    if (!((b - a).cross(c - a).norm() > 0.0))
        throw std::invalid_argument("wall '" + walls[wall].name + "': degenerate triangle");
    primitives.push_back({WallPrimitive::Kind::Triangle, wall, a, b, c});
}

void Walls::addBoxContainer(Index wall, const Vec3& lo, const Vec3& hi, bool open_top) {
    for (int k = 0; k < 3; ++k) {
        addPlane(wall, lo, Vec3::Unit(k));
        if (k < 2 || !open_top) addPlane(wall, hi, -Vec3::Unit(k));
    }
    walls[wall].is_box = true;
    walls[wall].box_min = lo;
    walls[wall].box_max = hi;
}

void Walls::addSolidBox(Index wall, const Vec3& lo, const Vec3& hi) {
    primitives.push_back({WallPrimitive::Kind::SolidBox, wall, lo, hi, Vec3::Zero()});
    walls[wall].is_box = true;
    walls[wall].box_min = lo;
    walls[wall].box_max = hi;
}

bool Walls::anyMoving() const {
    return std::any_of(walls.begin(), walls.end(), [](const Wall& w) { return w.velocity != Vec3::Zero(); });
}

void Walls::advance(double dt) {
    for (auto& prim : primitives) {
        const Vec3 shift = walls[prim.wall].velocity * dt;
        if (shift == Vec3::Zero()) continue;
        prim.a += shift;
        if (prim.kind != WallPrimitive::Kind::Plane) prim.b += shift;
        if (prim.kind == WallPrimitive::Kind::Triangle) prim.c += shift;
    }
    for (auto& w : walls) {
        w.box_min += w.velocity * dt;
        w.box_max += w.velocity * dt;
    }
}

namespace {

/// Builds one wall's surface, sharing vertices that are bit-for-bit equal.
class SurfaceBuilder {
public:
    explicit SurfaceBuilder(WallSurfaceMesh& mesh) : mesh_(mesh) {}

    void triangle(const Vec3& a, const Vec3& b, const Vec3& c) { mesh_.triangles.push_back({vertex(a), vertex(b), vertex(c)}); }

    /// The rectangle of the plane through `point` with unit `normal` that covers the box [lo, hi]
    /// seen along the normal: its edges along in-plane axes u, v (axis-aligned for an axis-aligned
    /// normal), u x v = normal.
    void rectangle(const Vec3& point, const Vec3& normal, const Vec3& lo, const Vec3& hi) {
        int least = 0;
        for (int k = 1; k < 3; ++k)
            if (std::abs(normal[k]) < std::abs(normal[least])) least = k;
        const Vec3 u = normal.cross(Vec3::Unit(least)).normalized();
        const Vec3 v = normal.cross(u);
        double s0 = std::numeric_limits<double>::infinity(), s1 = -s0, t0 = s0, t1 = -s0;
        for (int corner = 0; corner < 8; ++corner) {
            const Vec3 c((corner & 1) ? hi.x() : lo.x(), (corner & 2) ? hi.y() : lo.y(), (corner & 4) ? hi.z() : lo.z());
            const double s = (c - point).dot(u), t = (c - point).dot(v);
            s0 = std::min(s0, s);
            s1 = std::max(s1, s);
            t0 = std::min(t0, t);
            t1 = std::max(t1, t);
        }
        const Vec3 p00 = point + s0 * u + t0 * v, p10 = point + s1 * u + t0 * v;
        const Vec3 p11 = point + s1 * u + t1 * v, p01 = point + s0 * u + t1 * v;
        triangle(p00, p10, p11);
        triangle(p00, p11, p01);
    }

private:
    std::uint32_t vertex(const Vec3& p) {
        const auto [it, added] = index_.try_emplace({p.x(), p.y(), p.z()}, static_cast<std::uint32_t>(mesh_.vertices.size()));
        if (added) mesh_.vertices.push_back(p);
        return it->second;
    }

    WallSurfaceMesh& mesh_;
    std::map<std::array<double, 3>, std::uint32_t> index_;
};

}  // namespace

std::vector<WallSurfaceMesh> wallSurfaceMeshes(const Walls& walls, const Vec3& lo, const Vec3& hi) {
    std::vector<WallSurfaceMesh> out(walls.size());
    std::vector<SurfaceBuilder> builders;
    builders.reserve(out.size());
    for (WallSurfaceMesh& mesh : out) builders.emplace_back(mesh);
    for (const WallPrimitive& prim : walls.primitives) {
        const Wall& wall = walls.walls[prim.wall];
        SurfaceBuilder& surface = builders[prim.wall];
        switch (prim.kind) {
        case WallPrimitive::Kind::Plane:
            if (wall.is_box) surface.rectangle(prim.a, prim.b, wall.box_min, wall.box_max);
            else surface.rectangle(prim.a, prim.b, lo, hi);
            break;
        case WallPrimitive::Kind::Triangle: surface.triangle(prim.a, prim.b, prim.c); break;
        case WallPrimitive::Kind::SolidBox:
            for (int k = 0; k < 3; ++k) {
                surface.rectangle(prim.a, -Vec3::Unit(k), prim.a, prim.b);
                surface.rectangle(prim.b, Vec3::Unit(k), prim.a, prim.b);
            }
            break;
        }
    }
    return out;
}

}  // namespace rubble
