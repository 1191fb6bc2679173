// Wall closest-point queries (plane signed distance, triangle Voronoi regions against a dense
// barycentric brute force, solid box outside/inside), wall construction (box containers,
// refusal of degenerate triangles and zero normals) and the walls' display surfaces.
#include "rubble/engine/walls.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace {

using rubble::Index;
using rubble::Vec3;
using rubble::WallPrimitive;
using rubble::WallProximity;
using rubble::Walls;

constexpr double kExact = 1e-12;

WallPrimitive plane(const Vec3& point, const Vec3& unit_normal) {
    WallPrimitive p;
    p.kind = WallPrimitive::Kind::Plane;
    p.a = point;
    p.b = unit_normal;
    return p;
}

WallPrimitive triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
    WallPrimitive p;
    p.kind = WallPrimitive::Kind::Triangle;
    p.a = a;
    p.b = b;
    p.c = c;
    return p;
}

WallPrimitive solidBox(const Vec3& lo, const Vec3& hi) {
    WallPrimitive p;
    p.kind = WallPrimitive::Kind::SolidBox;
    p.a = lo;
    p.b = hi;
    return p;
}

Walls wallsWithOne(const std::string& name) {
    Walls w;
    rubble::Wall wall;
    wall.name = name;
    w.addWall(wall);
    return w;
}

// ---------------------------------------------------------------------------------- planes

TEST(WallProximity, PlaneSignedDistanceOnBothSides) {
    const Vec3 n = Vec3(1.0, 2.0, -2.0) / 3.0;
    const WallPrimitive p = plane(Vec3(0.5, -1.0, 2.0), n);
    const Vec3 in_plane = Vec3(0.5, -1.0, 2.0) + Vec3(2.0, -1.0, 0.0);  // (2,-1,0) . n = 0
    const WallProximity front = wallProximity(p, in_plane + 0.7 * n);
    EXPECT_NEAR(front.distance, 0.7, kExact);
    EXPECT_NEAR((front.normal - n).norm(), 0.0, kExact);
    const WallProximity behind = wallProximity(p, in_plane - 0.3 * n);
    EXPECT_NEAR(behind.distance, -0.3, kExact);
    EXPECT_NEAR((behind.normal - n).norm(), 0.0, kExact) << "the plane normal does not flip behind the plane";
    EXPECT_NEAR(wallProximity(p, in_plane).distance, 0.0, kExact);
}

TEST(Walls, AddPlaneNormalisesTheNormal) {
    Walls w = wallsWithOne("floor");
    w.addPlane(0, Vec3(0.0, 0.0, 1.0), Vec3(0.0, 0.0, 5.0));
    ASSERT_EQ(w.primitives.size(), 1u);
    EXPECT_EQ(w.primitives[0].kind, WallPrimitive::Kind::Plane);
    EXPECT_NEAR((w.primitives[0].b - Vec3::UnitZ()).norm(), 0.0, kExact);
    EXPECT_NEAR(wallProximity(w.primitives[0], Vec3(3.0, 4.0, 3.5)).distance, 2.5, kExact);
}

// ------------------------------------------------------------------------------- triangles

/// Closest point of the triangle by dense barycentric sampling (vertices and edges included).
Vec3 sampledClosestPoint(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    constexpr int n = 600;
    Vec3 best = a;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= n; ++i)
        for (int j = 0; i + j <= n; ++j) {
            const double u = static_cast<double>(i) / n, v = static_cast<double>(j) / n;
            const Vec3 q = a + u * (b - a) + v * (c - a);
            const double d2 = (p - q).squaredNorm();
            if (d2 < best_d2) {
                best_d2 = d2;
                best = q;
            }
        }
    return best;
}

/// A general (not axis-aligned, scalene, acute) triangle and points in each Voronoi region.
struct TriangleCase {
    Vec3 a = Vec3(0.2, -0.1, 0.3), b = Vec3(1.4, 0.25, -0.1), c = Vec3(0.5, 1.2, 0.45);
    Vec3 unitNormal() const { return (b - a).cross(c - a).normalized(); }
    Vec3 centroid() const { return (a + b + c) / 3.0; }
    /// In-plane unit vector perpendicular to edge (p, q), pointing away from vertex `opposite`.
    Vec3 outward(const Vec3& p, const Vec3& q, const Vec3& opposite) const {
        Vec3 out = unitNormal().cross(q - p).normalized();
        if (out.dot(opposite - p) > 0.0) out = -out;
        return out;
    }
};

/// wallProximity agrees with the sampled closest point: distance within 1e-3 relative, normal
/// from the closest point to p, and p - distance * normal is that closest point.
void expectTriangleProximity(const TriangleCase& t, const Vec3& p, const Vec3& expected_closest, const std::string& where) {
    const WallProximity w = wallProximity(triangle(t.a, t.b, t.c), p);
    const Vec3 sampled = sampledClosestPoint(p, t.a, t.b, t.c);
    const double brute = (p - sampled).norm();
    EXPECT_NEAR(w.distance, brute, 1e-3 * brute) << where;
    EXPECT_NEAR(w.distance, (p - expected_closest).norm(), kExact) << where;
    EXPECT_NEAR(w.normal.norm(), 1.0, kExact) << where;
    EXPECT_NEAR((w.normal - (p - expected_closest).normalized()).norm(), 0.0, 1e-9) << where;
    EXPECT_NEAR((p - w.distance * w.normal - expected_closest).norm(), 0.0, 1e-9) << where;
    EXPECT_LT((sampled - expected_closest).norm(), 1e-2 * (t.b - t.a).norm()) << where << ": brute force disagrees on the closest point";
}

TEST(WallProximity, TriangleFaceInteriorOnBothSides) {
    const TriangleCase t;
    const Vec3 n = t.unitNormal();
    const Vec3 foot = t.a + 0.25 * (t.b - t.a) + 0.35 * (t.c - t.a);
    expectTriangleProximity(t, foot + 0.4 * n, foot, "face, front side");
    expectTriangleProximity(t, foot - 0.6 * n, foot, "face, back side");
    const WallProximity back = wallProximity(triangle(t.a, t.b, t.c), foot - 0.6 * n);
    EXPECT_NEAR(back.normal.dot(-n), 1.0, kExact) << "the triangle is two-sided: the normal points to the centre";
    EXPECT_GT(back.distance, 0.0);
}

TEST(WallProximity, TriangleEachEdgeRegion) {
    const TriangleCase t;
    const Vec3 n = t.unitNormal();
    struct Edge { Vec3 p, q, opposite; const char* name; };
    const Edge edges[] = {{t.a, t.b, t.c, "edge ab"}, {t.b, t.c, t.a, "edge bc"}, {t.c, t.a, t.b, "edge ca"}};
    for (const Edge& e : edges) {
        const Vec3 foot = e.p + 0.4 * (e.q - e.p);
        const Vec3 out = t.outward(e.p, e.q, e.opposite);
        expectTriangleProximity(t, foot + 0.3 * out + 0.2 * n, foot, std::string(e.name) + ", front");
        expectTriangleProximity(t, foot + 0.5 * out - 0.1 * n, foot, std::string(e.name) + ", back");
        expectTriangleProximity(t, foot + 0.25 * out, foot, std::string(e.name) + ", in plane");
    }
}

TEST(WallProximity, TriangleEachVertexRegion) {
    const TriangleCase t;
    const Vec3 n = t.unitNormal();
    for (const Vec3* v : {&t.a, &t.b, &t.c}) {
        const Vec3 away = (*v - t.centroid()).normalized();
        const Vec3 p = *v + 0.3 * away + 0.15 * n;
        // In the vertex's Voronoi region: both edges from the vertex point away from p.
        for (const Vec3* w : {&t.a, &t.b, &t.c}) {
            if (w != v) {
                ASSERT_LE((p - *v).dot(*w - *v), 0.0);
            }
        }
        expectTriangleProximity(t, p, *v, "vertex region");
        expectTriangleProximity(t, *v + 0.5 * away - 0.4 * n, *v, "vertex region, back");
    }
}

TEST(WallProximity, PointOnTriangleHasZeroDistanceAndTheFaceNormal) {
    const TriangleCase t;
    const Vec3 on = t.centroid();
    const WallProximity w = wallProximity(triangle(t.a, t.b, t.c), on);
    EXPECT_NEAR(w.distance, 0.0, kExact);
    EXPECT_NEAR(std::abs(w.normal.dot(t.unitNormal())), 1.0, kExact);
    EXPECT_TRUE(w.normal.allFinite());
}

// ------------------------------------------------------------------------------ solid boxes

/// Outside: distance to the clamped point; p - distance * normal lies on the surface.
void expectBoxProximity(const WallPrimitive& box, const Vec3& p, double distance, const Vec3& normal, const std::string& where) {
    const WallProximity w = wallProximity(box, p);
    EXPECT_NEAR(w.distance, distance, kExact) << where;
    EXPECT_NEAR((w.normal - normal).norm(), 0.0, kExact) << where;
    EXPECT_NEAR(w.normal.norm(), 1.0, kExact) << where;
}

TEST(WallProximity, SolidBoxOutsideFaceEdgeAndCorner) {
    const Vec3 lo(-1.0, 0.0, 0.5), hi(1.0, 3.0, 4.5);
    const WallPrimitive box = solidBox(lo, hi);
    expectBoxProximity(box, Vec3(0.2, 1.5, 0.0), 0.5, -Vec3::UnitZ(), "below the -z face");
    expectBoxProximity(box, Vec3(1.25, 2.0, 3.0), 0.25, Vec3::UnitX(), "beyond the +x face");
    expectBoxProximity(box, Vec3(0.0, -0.7, 2.0), 0.7, -Vec3::UnitY(), "beyond the -y face");
    expectBoxProximity(box, Vec3(-1.3, -0.4, 2.0), 0.5, Vec3(-0.6, -0.8, 0.0), "off the (-x, -y) edge");
    expectBoxProximity(box, Vec3(0.3, 3.6, 5.3), 1.0, Vec3(0.0, 0.6, 0.8), "off the (+y, +z) edge");
    expectBoxProximity(box, hi + Vec3(0.1, 0.2, 0.2), 0.3, Vec3(1.0, 2.0, 2.0) / 3.0, "off the max corner");
    expectBoxProximity(box, lo - Vec3(0.2, 0.1, 0.2), 0.3, -Vec3(2.0, 1.0, 2.0) / 3.0, "off the min corner");
}

TEST(WallProximity, SolidBoxInsidePushesOutThroughTheNearestFace) {
    const Vec3 lo(-1.0, 0.0, 0.5), hi(1.0, 3.0, 4.5);
    const WallPrimitive box = solidBox(lo, hi);
    expectBoxProximity(box, Vec3(0.1, 1.5, 0.8), -0.3, -Vec3::UnitZ(), "near the -z face");
    expectBoxProximity(box, Vec3(0.1, 1.5, 4.4), -0.1, Vec3::UnitZ(), "near the +z face");
    expectBoxProximity(box, Vec3(-0.8, 1.5, 2.5), -0.2, -Vec3::UnitX(), "near the -x face");
    expectBoxProximity(box, Vec3(0.9, 1.5, 2.5), -0.1, Vec3::UnitX(), "near the +x face");
    expectBoxProximity(box, Vec3(0.0, 0.05, 2.5), -0.05, -Vec3::UnitY(), "near the -y face");
    expectBoxProximity(box, Vec3(0.0, 2.6, 2.5), -0.4, Vec3::UnitY(), "near the +y face");
    // The centre moved by -distance along the normal reaches the nearest face.
    const Vec3 p(0.1, 1.5, 0.8);
    const WallProximity w = wallProximity(box, p);
    EXPECT_NEAR((p - w.distance * w.normal).z(), lo.z(), kExact);
}

// ------------------------------------------------------------------------- box containers

void expectContainer(bool open_top) {
    Walls w = wallsWithOne("container");
    const Vec3 lo(-0.5, 0.0, 1.0), hi(0.5, 2.0, 4.0);
    w.addBoxContainer(0, lo, hi, open_top);
    ASSERT_EQ(w.primitives.size(), open_top ? 5u : 6u);
    EXPECT_TRUE(w.walls[0].is_box);
    EXPECT_EQ(w.walls[0].box_min, lo);
    EXPECT_EQ(w.walls[0].box_max, hi);
    const Vec3 centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    int seen[3][2] = {{0, 0}, {0, 0}, {0, 0}};  // per axis: planes with normal +e_k (at lo), -e_k (at hi)
    for (const WallPrimitive& p : w.primitives) {
        EXPECT_EQ(p.kind, WallPrimitive::Kind::Plane);
        EXPECT_EQ(p.wall, Index{0});
        EXPECT_NEAR(p.b.norm(), 1.0, kExact);
        int axis = 0;
        p.b.cwiseAbs().maxCoeff(&axis);
        EXPECT_NEAR(std::abs(p.b[axis]), 1.0, kExact) << "container planes are axis-aligned";
        const bool at_lo = p.b[axis] > 0.0;
        ++seen[axis][at_lo ? 0 : 1];
        // Inward: the centre is in front of every plane by the half size along its axis.
        const WallProximity c = wallProximity(p, centre);
        EXPECT_NEAR(c.distance, half[axis], kExact) << "plane on axis " << axis;
        // The plane holds its face: a point on that face is at zero distance.
        Vec3 on_face = centre;
        on_face[axis] = at_lo ? lo[axis] : hi[axis];
        EXPECT_NEAR(wallProximity(p, on_face).distance, 0.0, kExact);
    }
    for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(seen[k][0], 1) << "axis " << k << ": one plane at the min face";
        EXPECT_EQ(seen[k][1], (k == 2 && open_top) ? 0 : 1) << "axis " << k << ": plane at the max face";
    }
}

TEST(Walls, OpenBoxContainerHasFiveInwardPlanes) { expectContainer(true); }
TEST(Walls, ClosedBoxContainerHasSixInwardPlanes) { expectContainer(false); }

TEST(Walls, DegenerateTriangleIsRefused) {
    Walls w = wallsWithOne("chute");
    EXPECT_THROW(w.addTriangle(0, Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(2, 2, 2)), std::invalid_argument);
    EXPECT_THROW(w.addTriangle(0, Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(1, 0, 0)), std::invalid_argument);
    EXPECT_TRUE(w.primitives.empty());
    try {
        w.addTriangle(0, Vec3(1, 0, 0), Vec3(1, 0, 0), Vec3(1, 0, 0));
        ADD_FAILURE() << "a point triangle was accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("chute"), std::string::npos) << e.what();
    }
}

TEST(Walls, ZeroPlaneNormalIsRefused) {
    Walls w = wallsWithOne("floor");
    EXPECT_THROW(w.addPlane(0, Vec3(0, 0, 0), Vec3(0, 0, 0)), std::invalid_argument);
    EXPECT_THROW(w.addPlane(0, Vec3(0, 0, 0), Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 1)), std::invalid_argument);
    EXPECT_TRUE(w.primitives.empty());
}

// ------------------------------------------------------------------------- display surfaces

/// Area and area-weighted unit normal sum of a surface, and its vertices' bounding box.
struct SurfaceSummary {
    double area = 0.0;
    Vec3 normal_sum = Vec3::Zero();
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
};

SurfaceSummary summarise(const rubble::WallSurfaceMesh& m) {
    SurfaceSummary s;
    for (const auto& t : m.triangles) {
        const Vec3 twice = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]);
        s.area += 0.5 * twice.norm();
        s.normal_sum += 0.5 * twice;
    }
    for (const Vec3& v : m.vertices) {
        s.lo = s.lo.cwiseMin(v);
        s.hi = s.hi.cwiseMax(v);
    }
    return s;
}

TEST(WallSurfaces, BoxContainerIsItsFacesFacingInwardOnSharedCorners) {
    Walls w = wallsWithOne("container");
    const Vec3 lo(0, 0, 0), hi(1, 2, 3);
    w.addBoxContainer(0, lo, hi, /*open_top=*/true);
    const auto meshes = rubble::wallSurfaceMeshes(w, Vec3::Constant(-10), Vec3::Constant(10));
    ASSERT_EQ(meshes.size(), 1u);
    const rubble::WallSurfaceMesh& m = meshes[0];
    EXPECT_EQ(m.triangles.size(), 10u) << "five faces, two triangles each";
    EXPECT_EQ(m.vertices.size(), 8u) << "the faces share the box's corners";
    const SurfaceSummary s = summarise(m);
    EXPECT_NEAR(s.area, 1 * 2 + 2 * (1 * 3) + 2 * (2 * 3), 1e-12) << "floor and four sides; the box, not the bounds";
    EXPECT_TRUE(s.lo.isApprox(lo) && s.hi.isApprox(hi)) << s.lo.transpose() << " / " << s.hi.transpose();
    // Each face's triangles face the particles: their normals are the planes' (inward) normals.
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
        const auto& tri = m.triangles[t];
        const Vec3 n = (m.vertices[tri[1]] - m.vertices[tri[0]]).cross(m.vertices[tri[2]] - m.vertices[tri[0]]).normalized();
        const Vec3 centre = (m.vertices[tri[0]] + m.vertices[tri[1]] + m.vertices[tri[2]]) / 3.0;
        EXPECT_GT(n.dot(0.5 * (lo + hi) - centre), 0.0) << "triangle " << t << " faces away from the inside";
    }
}

TEST(WallSurfaces, SolidBoxIsSixOutwardFaces) {
    Walls w = wallsWithOne("block");
    const Vec3 lo(-1, 0, 0.5), hi(1, 0.5, 1.5);
    w.addSolidBox(0, lo, hi);
    const rubble::WallSurfaceMesh m = rubble::wallSurfaceMeshes(w, Vec3::Zero(), Vec3::Ones())[0];
    EXPECT_EQ(m.triangles.size(), 12u);
    EXPECT_EQ(m.vertices.size(), 8u);
    const SurfaceSummary s = summarise(m);
    EXPECT_NEAR(s.area, 2 * (2 * 0.5 + 2 * 1 + 0.5 * 1), 1e-12);
    EXPECT_LT(s.normal_sum.norm(), 1e-12) << "a closed surface";
    for (const auto& tri : m.triangles) {
        const Vec3 n = (m.vertices[tri[1]] - m.vertices[tri[0]]).cross(m.vertices[tri[2]] - m.vertices[tri[0]]);
        const Vec3 centre = (m.vertices[tri[0]] + m.vertices[tri[1]] + m.vertices[tri[2]]) / 3.0;
        EXPECT_GT(n.dot(centre - 0.5 * (lo + hi)), 0.0) << "normals point out, where the particles are";
    }
}

TEST(WallSurfaces, PlaneCoversTheBoundsSeenAlongItsNormal) {
    Walls w = wallsWithOne("ground");
    w.addPlane(0, Vec3(0.3, 0.4, 0.0), Vec3(0, 0, 2));
    const Vec3 lo(-1, 0, 5), hi(2, 3, 6);
    rubble::WallSurfaceMesh m = rubble::wallSurfaceMeshes(w, lo, hi)[0];
    EXPECT_EQ(m.triangles.size(), 2u);
    SurfaceSummary s = summarise(m);
    EXPECT_NEAR(s.area, 3.0 * 3.0, 1e-12);
    EXPECT_TRUE(s.normal_sum.normalized().isApprox(Vec3::UnitZ())) << "facing the particle side";
    EXPECT_TRUE(s.lo.isApprox(Vec3(-1, 0, 0)) && s.hi.isApprox(Vec3(2, 3, 0))) << s.lo.transpose() << " / " << s.hi.transpose();

    // A tilted plane: a rectangle in the plane that holds every corner's projection.
    Walls tilted = wallsWithOne("slope");
    const Vec3 n = Vec3(1, 0, 1).normalized(), point(0.5, 0.5, 0.5);
    tilted.addPlane(0, point, n);
    m = rubble::wallSurfaceMeshes(tilted, Vec3::Zero(), Vec3::Ones())[0];
    ASSERT_EQ(m.triangles.size(), 2u);
    s = summarise(m);
    EXPECT_TRUE(s.normal_sum.normalized().isApprox(n));
    for (const Vec3& v : m.vertices) EXPECT_NEAR((v - point).dot(n), 0.0, 1e-12) << "vertices lie in the plane";
    EXPECT_NEAR(s.area, std::sqrt(2.0) * 1.0, 1e-12) << "the unit cube seen along (1, 0, 1) is sqrt(2) x 1";
}

TEST(WallSurfaces, MeshWallKeepsItsTrianglesAndEachWallItsOwnSurface) {
    Walls w = wallsWithOne("chute");
    rubble::Wall second;
    second.name = "lid";
    w.addWall(second);
    w.addTriangle(0, Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0));
    w.addTriangle(0, Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0));
    w.addSolidBox(1, Vec3(0, 0, 1), Vec3(1, 1, 2));
    const auto meshes = rubble::wallSurfaceMeshes(w, Vec3::Zero(), Vec3::Ones());
    ASSERT_EQ(meshes.size(), 2u);
    EXPECT_EQ(meshes[0].triangles.size(), 2u);
    EXPECT_EQ(meshes[0].vertices.size(), 4u) << "the shared edge's vertices are one each";
    EXPECT_EQ(meshes[0].vertices[meshes[0].triangles[1][2]], Vec3(0, 1, 0));
    EXPECT_EQ(meshes[1].triangles.size(), 12u);
}

}  // namespace
