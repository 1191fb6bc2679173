// Rigid walls: infinite planes, boxes (inward planes, open top or closed; or solid obstacles) and
// triangle surfaces, each wall with its own contact parameters, a prescribed translation velocity
// and a force record (what the particles push on it).
#pragma once

#include "rubble/engine/types.hpp"

#include <array>
#include <string>
#include <vector>

namespace rubble {

/// One geometric piece of a wall. Plane: a = point, b = unit normal pointing to the particle side.
/// Triangle: a, b, c (two-sided). SolidBox: a = min corner, b = max corner (particles outside).
struct WallPrimitive {
    enum class Kind : std::uint8_t { Plane, Triangle, SolidBox };
    Kind kind = Kind::Plane;
    Index wall = 0;
    Vec3 a = Vec3::Zero(), b = Vec3::Zero(), c = Vec3::Zero();
};

/// Closest-point query result: unit normal from the wall to the sphere centre and distance.
struct WallProximity {
    Vec3 normal;
    double distance;
};

/// Where on a triangle its closest point lies: what the one-contact-per-surface rule reads.
struct WallPoint {
    Vec3 point = Vec3::Zero();
    bool on_boundary = false;  ///< on an edge or vertex of the triangle
};

/// Distance from point p to a primitive (signed for planes: negative behind the plane); for a
/// triangle, also its closest point into `where` when given.
WallProximity wallProximity(const WallPrimitive& prim, const Vec3& p, WallPoint* where = nullptr);

/// Whether `point` lies on the triangle `prim` (within round-off of its size): the test of the
/// one-contact-per-surface rule (surface_contact_rule.hpp) for a wall's triangles.
bool triangleHolds(const WallPrimitive& prim, const Vec3& point);

struct Wall {
    std::string name;
    std::uint16_t material = 0;     ///< index into the contact table (after the particle materials)
    Vec3 velocity = Vec3::Zero();   ///< prescribed translation
    Vec3 box_min = Vec3::Zero(), box_max = Vec3::Zero();  ///< boxes only, for the summary
    bool is_box = false;
};

/// Force the particles exert on one wall, summed over its contacts at one step.
struct WallForce {
    Vec3 resultant = Vec3::Zero();  ///< vector sum
    double normal = 0.0;            ///< sum of normal contact-force magnitudes
    double tangential = 0.0;        ///< sum of tangential contact-force magnitudes
};

struct Walls {
    std::vector<Wall> walls;
    std::vector<WallPrimitive> primitives;

    std::size_t size() const { return walls.size(); }
    bool empty() const { return walls.empty(); }
    Index addWall(Wall wall);
    void addPlane(Index wall, const Vec3& point, const Vec3& normal);
    void addTriangle(Index wall, const Vec3& a, const Vec3& b, const Vec3& c);
    /// Inward planes of an axis-aligned box container; open_top leaves the +z face out.
    void addBoxContainer(Index wall, const Vec3& lo, const Vec3& hi, bool open_top);
    void addSolidBox(Index wall, const Vec3& lo, const Vec3& hi);
    /// Moves every primitive of every moving wall by velocity * dt.
    void advance(double dt);
    bool anyMoving() const;
};

/// One wall as a triangle surface, for display: the triangles of a mesh wall, the six faces of a
/// solid box (normals outward), and for each plane a rectangle whose normal points to the particle
/// side: the face of its box for a box container, else the plane's cover of the box [lo, hi] (its
/// projection onto the plane).
struct WallSurfaceMesh {
    std::vector<Vec3> vertices;
    std::vector<std::array<std::uint32_t, 3>> triangles;  ///< counter-clockwise seen from the normal
};

/// The surfaces of every wall, in wall order; [lo, hi] bounds what infinite planes cover.
std::vector<WallSurfaceMesh> wallSurfaceMeshes(const Walls& walls, const Vec3& lo, const Vec3& hi);

}  // namespace rubble
