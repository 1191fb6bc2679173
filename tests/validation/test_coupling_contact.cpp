// DEM–FEM coupling against analytic results: a sphere resting on a face and on a vertex shared by
// four faces (one contact carrying the weight), an impact on a free block (momentum, energy,
// restitution), sliding and sticking on an inclined face (Coulomb), no tunnelling at 50 m/s, the
// mean force of a steady jet (momentum flux), and bitwise-equal results on 1 and 2 threads.
#include "coupling_fixtures.hpp"
#include "rubble/app/run_command.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstdio>

using namespace rubble;
using namespace rubble::test;

namespace {

struct Resting {
    double force;            ///< normal force of the sphere on the mesh
    double overlap;          ///< r - height of the centre above the face
    double expected_overlap; ///< weight / k_n of the one touching contact
    std::size_t touching;    ///< contacts that touch
};

/// A 10 mm sphere left to settle on the top face (z = 0.1) of a fixed block of 0.05 m hexahedra.
Resting restingAt(double x, double y) {
    const double g = 9.81;
    Scene s = blockScene(Vec3::Zero(), Vec3(0.2, 0.2, 0.1), {4, 4, 2}, stiffBlockMaterial(), meshContact(0.5), Vec3(0, 0, -g));
    fixAllNodes(s.mesh);
    s.particles.add(Vec3(x, y, 0.1 + kRadius), Vec3::Zero(), kRadius, kDensity, bulk(), 0);
    s.settings.output_interval = 1e-3;
    Simulation sim(s);
    LastFrameSink sink;
    s.settings.end_time = 0.02;
    const RunOutcome out = sim.run(sink);
    EXPECT_TRUE(out.stable) << out.reason;
    const coupling::MeshContacts& mc = meshContacts(sim);
    Resting r{meshForce(sink.last).normal, kRadius - (s.particles.x[0].z() - 0.1), 0.0, 0};
    for (std::size_t k = 0; k < mc.size(); ++k)
        if (mc.kn[k] > 0.0) {
            ++r.touching;
            r.expected_overlap = s.particles.m[0] * g / mc.kn[k];
        }
    std::printf("sphere at rest at (%.6f, %.4f): %zu contact(s), force / weight - 1 = %+.2e, overlap / (weight / k) - 1 = %+.2e\n", x, y,
                r.touching, r.force / (s.particles.m[0] * g) - 1.0, r.overlap / r.expected_overlap - 1.0);
    return r;
}

}  // namespace

TEST(CouplingRest, SphereOnAFaceCarriesItsWeight) {
    const Resting r = restingAt(0.065, 0.085);
    const double weight = kDensity * 4.0 / 3.0 * M_PI * std::pow(kRadius, 3) * 9.81;
    EXPECT_EQ(r.touching, 1u);
    EXPECT_NEAR(r.force, weight, 0.005 * weight);
    EXPECT_NEAR(r.overlap, r.expected_overlap, 0.005 * r.expected_overlap);
}

TEST(CouplingRest, SphereOnAVertexOfFourFacesFeelsOneContact) {
    const Resting r = restingAt(0.1, 0.1);  // the node shared by four top faces
    const double weight = kDensity * 4.0 / 3.0 * M_PI * std::pow(kRadius, 3) * 9.81;
    EXPECT_EQ(r.touching, 1u);
    EXPECT_NEAR(r.force, weight, 0.005 * weight);
    EXPECT_NEAR(r.overlap, r.expected_overlap, 0.005 * r.expected_overlap);  // one spring, not four
}

TEST(CouplingRest, SphereOnAnEdgeOfTwoFacesFeelsOneContact) {
    const Resting r = restingAt(0.1, 0.0625);  // on the edge x = 0.1 between two faces, off their nodes
    const double weight = kDensity * 4.0 / 3.0 * M_PI * std::pow(kRadius, 3) * 9.81;
    EXPECT_EQ(r.touching, 1u);
    EXPECT_NEAR(r.force, weight, 0.005 * weight);
    EXPECT_NEAR(r.overlap, r.expected_overlap, 0.005 * r.expected_overlap);
}

TEST(CouplingRest, SphereJustOffAnEdgeFeelsOneContact) {
    // The centre projects into one face 2 um from the edge: the other face's closest point is on that
    // edge, within reach (its overlap delta - s^2 / 2r is 86 % of the rest overlap), and must not add
    // a second spring.
    const Resting r = restingAt(0.1 + 2e-6, 0.0625);
    const double weight = kDensity * 4.0 / 3.0 * M_PI * std::pow(kRadius, 3) * 9.81;
    EXPECT_EQ(r.touching, 1u);
    EXPECT_NEAR(r.overlap, r.expected_overlap, 0.005 * r.expected_overlap);
    EXPECT_NEAR(r.force, weight, 0.005 * weight);
}

TEST(CouplingImpact, FreeBlockConservesMomentumAndEnergy) {
    const Impact i = sphereOnFreeBlock(0.0);
    ASSERT_TRUE(i.stable);
    std::printf("sphere on a free block, eta 0: e = %.4f, momentum error %.2e, balance error %.2e\n", i.restitution,
                i.momentum_error, i.balance_error);
    EXPECT_LT(i.momentum_error, 1e-12);
    EXPECT_LT(i.balance_error, 0.01);
}

TEST(CouplingImpact, ReboundMatchesTheRestitutionOfTheDamping) {
    for (double eta : {0.1, 0.3}) {
        const Impact i = sphereOnFreeBlock(eta);
        ASSERT_TRUE(i.stable);
        std::printf("sphere on a stiff block, eta %.1f: e = %.4f (clipped law %.4f), momentum error %.2e, balance %.2e\n", eta,
                    i.restitution, i.expected, i.momentum_error, i.balance_error);
        EXPECT_NEAR(i.restitution, i.expected, 0.05 * i.expected) << "eta " << eta;
        EXPECT_LT(i.momentum_error, 1e-12);
        EXPECT_LT(i.balance_error, 0.01);
    }
}

namespace {

struct Slide {
    double acceleration;  ///< of the centre along the face, downhill
    double distance;      ///< travelled along the face
    double max_lift;      ///< largest departure of the centre from r above the face
};

/// A 10 mm sphere on the top face of a fixed block (0.05 m faces) with gravity tilted by theta in x:
/// it slides over several faces. Rotation locked when `locked` (a block: it can only stick or slide).
Slide slideOnIncline(double theta_deg, double mu, bool locked, double end_time = 0.25) {
    const double g = 9.81, th = theta_deg * M_PI / 180.0;
    Scene s = blockScene(Vec3::Zero(), Vec3(0.4, 0.1, 0.05), {8, 2, 1}, stiffBlockMaterial(), meshContact(0.3, mu),
                         Vec3(g * std::sin(th), 0, -g * std::cos(th)));
    fixAllNodes(s.mesh);
    s.particles.add(Vec3(0.045, 0.03, 0.05 + kRadius), Vec3::Zero(), kRadius, kDensity, bulk(), 0);
    s.settings.output_interval = 1e-3;
    Simulation sim(s);
    if (locked) s.particles.inv_inertia[0] = 0.0;  // infinite inertia: no rolling
    double max_lift = 0.0;
    struct Lift final : OutputSink {
        double* lift;
        void frame(const Scene& sc, const OutputFrame&) override {
            *lift = std::max(*lift, std::abs(sc.particles.x[0].z() - 0.05 - kRadius));
        }
    } sink;
    sink.lift = &max_lift;
    s.settings.end_time = 0.05;
    EXPECT_TRUE(sim.run(sink).stable);
    const double v1 = s.particles.v[0].x(), t1 = s.time;
    s.settings.end_time = end_time;
    const RunOutcome out = sim.run(sink);
    EXPECT_TRUE(out.stable) << out.reason;
    return {(s.particles.v[0].x() - v1) / (s.time - t1), s.particles.x[0].x() - 0.045, max_lift};
}

}  // namespace

TEST(CouplingFriction, LockedSphereSticksBelowTheFrictionAngle) {
    const double mu = 0.5;
    const Slide s = slideOnIncline(0.9 * std::atan(mu) * 180.0 / M_PI, mu, true);
    std::printf("locked sphere at 0.9 x the friction angle: moved %.2e m in 0.25 s\n", s.distance);
    EXPECT_LT(std::abs(s.distance), 1e-6) << "tan(theta) < mu: it must stick";
    EXPECT_LT(std::abs(s.acceleration), 1e-3);
}

TEST(CouplingFriction, LockedSphereSlidesAtGTimesSinMinusMuCosAcrossFaces) {
    const double mu = 0.3, theta = 30.0, th = theta * M_PI / 180.0;
    const Slide s = slideOnIncline(theta, mu, true);
    const double a = 9.81 * (std::sin(th) - mu * std::cos(th));
    const int crossed = static_cast<int>(std::floor((0.045 + s.distance) / 0.05)) - static_cast<int>(std::floor(0.045 / 0.05));
    std::printf("locked sphere on a 30 degree face, mu 0.3: a = %.4f m/s^2 (expected %.4f), %.3f m across %d face boundaries, lift %.2e m\n",
                s.acceleration, a, s.distance, crossed, s.max_lift);
    EXPECT_GE(crossed, 2);
    EXPECT_NEAR(s.acceleration, a, 0.01 * a);
    EXPECT_LT(s.max_lift, 1e-6) << "no bump at the face boundaries";
}

TEST(CouplingFriction, FreeSphereSlidesBelowTheRollingThreshold) {
    // mu < (2/7) tan(theta): the sphere slides while it spins up, a = g (sin - mu cos) as for a block.
    const double mu = 0.1, theta = 30.0, th = theta * M_PI / 180.0;
    const Slide s = slideOnIncline(theta, mu, false);
    const double a = 9.81 * (std::sin(th) - mu * std::cos(th));
    std::printf("free sphere on a 30 degree face, mu 0.1: a = %.4f m/s^2 (expected %.4f)\n", s.acceleration, a);
    EXPECT_NEAR(s.acceleration, a, 0.01 * a);
}

TEST(CouplingImpact, StreamAtFiftyMetresPerSecondDoesNotTunnelThroughAThinPlate) {
    // A plate two elements (2 x 0.05 m) thick, held at its edges; 3 x 3 columns of 10 spheres at 50 m/s.
    Scene s = blockScene(Vec3::Zero(), Vec3(0.3, 0.3, 0.1), {6, 6, 2}, stiffBlockMaterial(), meshContact(0.3, 0.3), Vec3::Zero());
    ContactPairParameters stiff = meshContact(0.3, 0.3);
    stiff.norm_k = 1.0;  // the spheres' own contacts must stop each other at 50 m/s too
    s.contact_table.set(0, 0, stiff);
    fix(s.mesh, nodesWhere(s.mesh, [](const Vec3& x) { return x.x() == 0.0 || x.x() == 0.3 || x.y() == 0.0 || x.y() == 0.3; }));
    for (int k = 0; k < 10; ++k)
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                s.particles.add(Vec3(0.1265 + 0.022 * i, 0.1283 + 0.022 * j, 0.1 + kRadius + 1e-3 + 0.022 * k), Vec3(0, 0, -50.0),
                                kRadius, kDensity, bulk(), 0);
    s.settings.output_interval = 5e-5;
    Simulation sim(s);
    struct Deepest final : OutputSink {
        double depth = 0.0;  ///< largest penetration of a centre below the top face, in radii
        void frame(const Scene& sc, const OutputFrame&) override {
            for (const Vec3& x : sc.particles.x) depth = std::max(depth, (0.1 - x.z()) / kRadius + 1.0);
        }
    } sink;
    s.settings.end_time = 8e-3;  // the stream arrives over 4.4 ms
    const RunOutcome out = sim.run(sink);
    ASSERT_TRUE(out.stable) << out.reason;
    std::printf("50 m/s stream on a 0.1 m plate: deepest overlap %.3f radii, max overlap ratio %.3f\n", sink.depth,
                out.max_overlap_ratio);
    EXPECT_LT(sink.depth, 0.5) << "a sphere went more than half a radius into the plate";
    for (const Vec3& x : s.particles.x) EXPECT_GT(x.z(), 0.1) << "a sphere is below the plate's top face";
}

TEST(CouplingImpact, SteadyJetPushesWithTheMomentumFlux) {
    // A prism of frictionless, nearly plastic spheres (eta 0.9: e = 0.0015) at 10 m/s onto a fixed
    // elastic wall: while it arrives, the mean force is the momentum flux (M / L) v^2.
    const materials::ElasticIsotropic soft(2400.0, 1e9, 0.2);
    Scene s = blockScene(Vec3(-0.1, -0.1, 0.0), Vec3(0.1, 0.1, 0.05), {8, 8, 2}, soft, meshContact(0.9), Vec3::Zero());
    fixAllNodes(s.mesh);
    geometry::BoxPackingSpec spec;
    spec.lo = Vec3(-0.03, -0.03, 0.056);
    spec.hi = Vec3(0.03, 0.03, 0.356);
    spec.d_min = 0.008;
    spec.d_max = 0.010;
    spec.solid_fraction = 0.3;
    const auto packing = geometry::packBox(spec);
    const double v = 10.0, length = spec.hi.z() - spec.lo.z();
    double mass = 0.0;
    for (std::size_t i = 0; i < packing.centres.size(); ++i) {
        s.particles.add(packing.centres[i], Vec3(0, 0, -v), packing.radii[i], kDensity, bulk(), 0);
        mass += s.particles.m.back();
    }
    s.settings.output_interval = 1e-4;
    Simulation sim(s);
    LastFrameSink sink;
    sink.keep = true;
    s.settings.end_time = 0.04;
    const RunOutcome out = sim.run(sink);
    ASSERT_TRUE(out.stable) << out.reason;
    const double t0 = (spec.lo.z() - 0.05) / v, duration = length / v;
    double sum = 0.0;
    int n = 0;
    for (const OutputFrame& f : sink.frames)
        if (f.time > t0 + 0.2 * duration && f.time < t0 + 0.8 * duration) {
            sum += -meshForce(f).resultant.z();
            ++n;
        }
    const double mean = sum / n, flux = mass / length * v * v;
    std::printf("jet of %zu spheres at 10 m/s: mean force %.2f N over %d frames, momentum flux %.2f N (ratio %.3f)\n",
                s.particles.size(), mean, n, flux, mean / flux);
    EXPECT_NEAR(mean, flux, 0.10 * flux);
}

TEST(CouplingDeterminism, OneAndTwoThreadsGiveTheSameState) {
    const auto run = [](int threads) {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
        Scene s = blockScene(Vec3::Zero(), Vec3(0.2, 0.2, 0.1), {8, 8, 4}, stiffBlockMaterial(), meshContact(0.3, 0.4),
                             Vec3(0, 0, -9.81));
        fix(s.mesh, nodesWhere(s.mesh, [](const Vec3& x) { return x.z() == 0.0; }));
        geometry::BoxPackingSpec spec;
        spec.lo = Vec3(0.02, 0.02, 0.101);
        spec.hi = Vec3(0.18, 0.18, 0.18);
        spec.count = 1200;
        spec.d_min = 0.008;
        spec.d_max = 0.012;
        const auto packing = geometry::packBox(spec);
        for (std::size_t i = 0; i < packing.centres.size(); ++i)
            s.particles.add(packing.centres[i], Vec3(0.3, -0.2, -2.0), packing.radii[i], kDensity, bulk(), 0);
        Simulation sim(s);
        NullSink sink;
        s.settings.end_time = 0.015;
        const RunOutcome out = sim.run(sink);
        EXPECT_TRUE(out.stable) << out.reason;
        EXPECT_GT(meshContacts(sim).owners.size(), 64u) << "the contact pass must run in more than one block";
        return app::stateDigest(s);
    };
    EXPECT_EQ(run(1), run(2));
}

namespace {

/// A 0.2 m cube of 0.05 m hexahedra, fixed, with the elements at x > 0.05, z > 0.1 taken out: an
/// L whose floor (z = 0.1) meets the wall (x = 0.05) in a concave corner, with a convex edge at
/// the wall's top (x in [0, 0.05], z = 0.2). One sphere, gravity g.
struct LShape {
    Scene scene;
    LShape(const Vec3& centre, const Vec3& gravity)
        : scene(blockScene(Vec3::Zero(), Vec3(0.2, 0.2, 0.2), {4, 4, 4}, stiffBlockMaterial(), meshContact(0.5), gravity)) {
        FeMesh& mesh = scene.mesh;
        for (Index e = 0; e < mesh.hexahedra.size(); ++e) {
            Vec3 c = Vec3::Zero();
            for (Index n : mesh.hexahedra.nodes[e]) c += mesh.nodes.x0[n] / 8.0;
            if (c.x() > 0.05 && c.z() > 0.1) mesh.hexahedra.alive[e] = 0;
        }
        fixAllNodes(mesh);
        scene.particles.add(centre, Vec3::Zero(), kRadius, kDensity, bulk(), 0);
        scene.settings.output_interval = 1e-3;
    }
};

/// Runs to rest; the touching contacts' stiffnesses and the force of the sphere on the mesh.
std::pair<std::vector<double>, WallForce> settle(Scene& s) {
    Simulation sim(s);
    LastFrameSink sink;
    s.settings.end_time = 0.02;
    const RunOutcome out = sim.run(sink);
    EXPECT_TRUE(out.stable) << out.reason;
    std::vector<double> kn;
    for (double k : meshContacts(sim).kn)
        if (k > 0.0) kn.push_back(k);
    return {kn, meshForce(sink.last)};
}

}  // namespace

TEST(CouplingCorners, SphereInAConcaveCornerFeelsBothSides) {
    // Gravity down and towards the wall at 45 degrees: the sphere rests on the floor and the wall.
    const double g = 9.81 / std::sqrt(2.0);
    LShape l(Vec3(0.05 + kRadius, 0.1, 0.1 + kRadius), Vec3(-g, 0, -g));
    auto [kn, force] = settle(l.scene);
    const double share = l.scene.particles.m[0] * g;  // each side carries one component of the weight
    ASSERT_EQ(kn.size(), 2u) << "one contact per side of the corner";
    EXPECT_NEAR(force.resultant.x(), -share, 0.005 * share);
    EXPECT_NEAR(force.resultant.z(), -share, 0.005 * share);
    const Vec3& x = l.scene.particles.x[0];
    EXPECT_NEAR(kRadius - (x.x() - 0.05), share / kn[0], 0.01 * share / kn[0]);
    EXPECT_NEAR(kRadius - (x.z() - 0.1), share / kn[1], 0.01 * share / kn[1]);
}

TEST(CouplingCorners, SphereOnAConvexEdgeFeelsOneContact) {
    // Gravity at 45 degrees into the wall's top outer edge (x = 0, z = 0.2), the sphere beyond it:
    // both faces' closest point is the edge; one contact carries the weight.
    const double g = 9.81 / std::sqrt(2.0), d = kRadius / std::sqrt(2.0);
    LShape l(Vec3(-d, 0.1, 0.2 + d), Vec3(g, 0, -g));
    auto [kn, force] = settle(l.scene);
    const double weight = l.scene.particles.m[0] * 9.81;
    ASSERT_EQ(kn.size(), 1u);
    EXPECT_NEAR(force.normal, weight, 0.005 * weight);
    const Vec3 from_edge = l.scene.particles.x[0] - Vec3(0.0, 0.1, 0.2);
    EXPECT_NEAR(kRadius - from_edge.norm(), weight / kn[0], 0.01 * weight / kn[0]) << "one spring, not two";
}

namespace {

struct FromInside {
    double v_after;  ///< normal velocity of the sphere at the end (+z, away from the face)
    double elastic;  ///< largest spring energy of the contact over the run
    double balance;
};

/// A 10 mm sphere that starts 30 % of its radius inside the top face (z = 0.1) of a fixed block, as
/// when erosion exposes a face inside a particle, moving along z at v0; no gravity.
FromInside startingInside(double v0, double eta) {
    Scene s = blockScene(Vec3::Zero(), Vec3(0.2, 0.2, 0.1), {4, 4, 2}, stiffBlockMaterial(), meshContact(eta), Vec3::Zero());
    fixAllNodes(s.mesh);
    s.particles.add(Vec3(0.07, 0.08, 0.1 + 0.7 * kRadius), Vec3(0, 0, v0), kRadius, kDensity, bulk(), 0);
    s.settings.output_interval = 1e-5;
    s.settings.dt_safety = 0.02;  // as the restitution tests (sphereOnFreeBlock)
    Simulation sim(s);
    struct Spring final : OutputSink {
        double elastic = 0.0;
        void frame(const Scene&, const OutputFrame& f) override { elastic = std::max(elastic, f.energy.coupling_elastic); }
    } sink;
    s.settings.end_time = 2e-3;
    const RunOutcome out = sim.run(sink);
    EXPECT_TRUE(out.stable) << out.reason;
    return {s.particles.v[0].z(), sink.elastic, s.energy.maxBalanceError()};
}

}  // namespace

TEST(CouplingInitialOverlap, SphereFoundInsideAFaceIsNotPushedOut) {
    // LS-DYNA's IGNORE = 1: the overlap a contact meets its piece with is not a compressed spring.
    const FromInside rest = startingInside(0.0, 0.3);
    std::printf("at rest 30 %% inside: v %.3e m/s, spring energy %.3e J, balance %.2e\n", rest.v_after, rest.elastic, rest.balance);
    EXPECT_EQ(rest.v_after, 0.0);
    EXPECT_EQ(rest.elastic, 0.0);
    const FromInside leaving = startingInside(0.1, 0.3);
    EXPECT_DOUBLE_EQ(leaving.v_after, 0.1) << "leaves as it came, no kick";
    EXPECT_EQ(leaving.elastic, 0.0);
}

TEST(CouplingInitialOverlap, SpherePressingFurtherInReboundsWithTheRestitutionOfTheDamping) {
    // From its initial overlap the contact is a fresh one: the clipped law's restitution, and the
    // spring stores only the further penetration (at most m v^2 / 2).
    for (double eta : {0.1, 0.3}) {
        const FromInside in = startingInside(-1.0, eta);
        const double m = kDensity * 4.0 / 3.0 * M_PI * std::pow(kRadius, 3);
        std::printf("pressing in at 1 m/s from 30 %% inside, eta %.1f: e = %.4f (clipped law %.4f), spring %.3e J of %.3e, balance %.2e\n",
                    eta, in.v_after, clippedRestitution(eta), in.elastic, 0.5 * m, in.balance);
        EXPECT_NEAR(in.v_after, clippedRestitution(eta), 0.05 * clippedRestitution(eta)) << "eta " << eta;
        EXPECT_LT(in.elastic, 0.5 * m);
        EXPECT_LT(in.balance, 0.01);
    }
}
