// Two integration points through the thickness of thin hexahedra (physics.md §4.3) against exact
// and analytic results: which axis is thin, the patch test (a linear field gives the exact uniform
// stress at both points), a one-element-deep cantilever strip (Timoshenko tip deflection, the
// bending energy at the points rather than in hourglass modes, energy balance), and 1 vs 2 threads.
#include "fem_fixtures.hpp"

#include "rubble/engine/fem/fem_passes.hpp"
#include "rubble/engine/fem/hex8_kinematics.hpp"
#include "rubble/engine/fem/thickness_axes.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>

using namespace rubble;
using namespace rubble::test;

namespace {

const materials::ElasticIsotropic kConcrete(2400.0, 30e9, 0.2);
const materials::ElasticIsotropic kNoPoisson(2400.0, 30e9, 0.0);  // beam theory holds for any width

std::vector<std::uint8_t> axesOf(const Vec3& hi, const std::array<int, 3>& cells) {
    const Scene s = hexBlockScene(Vec3::Zero(), hi, cells, kConcrete, {HourglassForm::Physical, 1.0});
    return fem::thicknessAxes(s.mesh, 0);
}

}  // namespace

TEST(ThicknessAxes, PlatesAndWallsAreThinAlongTheirThicknessAndCubesNowhere) {
    for (std::uint8_t a : axesOf(Vec3(0.6, 0.6, 0.1), {6, 6, 1})) EXPECT_EQ(a, 2);  // a slab: zeta
    for (std::uint8_t a : axesOf(Vec3(3.0, 0.2, 2.0), {15, 2, 10})) EXPECT_EQ(a, 1);  // a wall two elements thick: eta
    for (std::uint8_t a : axesOf(Vec3(0.3, 0.3, 0.3), {3, 3, 3})) EXPECT_EQ(a, fem::kNoThicknessAxis);
    for (std::uint8_t a : axesOf(Vec3(2.0, 0.2, 0.4), {20, 1, 2})) EXPECT_EQ(a, fem::kNoThicknessAxis);  // a beam 1:2
}

TEST(ThicknessAxes, AreChosenBeforeTheFirstStepOnly) {
    Scene s = hexBlockScene(Vec3::Zero(), Vec3(0.6, 0.6, 0.1), {6, 6, 1}, kConcrete, {HourglassForm::Physical, 1.0});
    EXPECT_EQ(s.mesh.useThicknessPoints(0), 36u);
    EXPECT_EQ(s.mesh.hexahedra.point_stress.size(), 72u);
    s.mesh.hexahedra.stress[3][0] = 1.0;
    EXPECT_THROW(s.mesh.useThicknessPoints(0), std::invalid_argument);
    EXPECT_THROW(s.mesh.useThicknessPoints(7), std::out_of_range);
}

TEST(TwoPointHexahedron, LinearFieldGivesTheExactUniformStressAtBothPoints) {
    Scene s = hexBlockScene(Vec3::Zero(), Vec3(0.6, 0.6, 0.1), {3, 3, 1}, kConcrete, {HourglassForm::Physical, 1.0});
    // Distort the interior nodes in plane (the elements stay one deep).
    for (Index n = 0; n < s.mesh.nodes.size(); ++n) {
        Vec3& x = s.mesh.nodes.x0[n];
        if (x.x() > 0.0 && x.x() < 0.6 && x.y() > 0.0 && x.y() < 0.6) x += Vec3(0.03 * std::sin(7.0 * n), 0.02 * std::cos(5.0 * n), 0.0);
    }
    s.mesh.nodes.x = s.mesh.nodes.x0;
    ASSERT_EQ(s.mesh.useThicknessPoints(0), 9u);
    const auto [slot, expected] = linearFieldStep(s, kConcrete);
    const double scale = std::abs(expected[0]);
    for (const auto& p : s.mesh.hexahedra.point_stress)
        for (int k = 0; k < 6; ++k) EXPECT_NEAR(p[k], expected[k], 1e-12 * scale);
    // Uniform stress: the forces of an element are -sigma b, as for one point (no hourglass force).
    const fem::NodeValues x = [&] {
        fem::NodeValues v;
        for (int n = 0; n < 8; ++n)
            for (int i = 0; i < 3; ++i) v[i][n] = s.mesh.nodes.x[s.mesh.hexahedra.nodes[4][n]][i];
        return v;
    }();
    const fem::HexGradients g = fem::hexGradients(x);
    const auto& sg = s.mesh.hexahedra.point_stress[8];
    for (int n = 0; n < 8; ++n) {
        const Vec3 f(-(sg[0] * g.b[0][n] + sg[3] * g.b[1][n] + sg[5] * g.b[2][n]),
                     -(sg[3] * g.b[0][n] + sg[1] * g.b[1][n] + sg[4] * g.b[2][n]),
                     -(sg[5] * g.b[0][n] + sg[4] * g.b[1][n] + sg[2] * g.b[2][n]));
        EXPECT_LT((slot[8 * 4 + n] - f).norm(), 1e-9 * f.norm() + 1e-12) << "node " << n;
    }
}

namespace {

/// A strip 2 m x 0.4 m x 0.1 m along x, one element deep, clamped at x = 0, loaded at x = L, run
/// to rest by mass damping near the first mode's critical value.
struct StripResult {
    double deflection = 0.0, expected = 0.0, hourglass_ratio = 0.0, balance = 0.0;
};

StripResult strip(bool two_points, int threads = 0) {
    const double length = 2.0, width = 0.4, depth = 0.1, load_z = -2.0e3;
    std::unique_ptr<tbb::global_control> limit;
    if (threads > 0) limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, threads);
    Scene s = hexBlockScene(Vec3::Zero(), Vec3(length, width, depth), {40, 4, 1}, kNoPoisson, {HourglassForm::Physical, 1.0});
    if (two_points) {
        EXPECT_EQ(s.mesh.useThicknessPoints(0), 160u);
    }
    fix(s.mesh, nodesWhere(s.mesh, [](const Vec3& x) { return x.x() == 0.0; }));
    const std::vector<Index> tip = nodesWhere(s.mesh, [&](const Vec3& x) { return x.x() == length; });
    const double inertia = width * depth * depth * depth / 12.0, area = width * depth;
    const double f1 = 1.875104 * 1.875104 * std::sqrt(kNoPoisson.young() * inertia / (kNoPoisson.density() * area * std::pow(length, 4))) /
                      (2.0 * std::numbers::pi);
    load(s.mesh, tip, Vec3(0, 0, load_z), 0.5 / f1);
    s.mesh.settings.mass_damping = 2.0 * (2.0 * std::numbers::pi * f1);
    s.settings.output_interval = 0.05 / f1;
    s.settings.end_time = 5.0 / f1;
    SamplingSink sink;
    Simulation sim(s);
    const RunOutcome out = sim.run(sink);
    EXPECT_TRUE(out.stable) << out.reason;
    StripResult r;
    r.deflection = meanOver(tip, [&](Index n) { return s.mesh.nodes.x[n].z() - s.mesh.nodes.x0[n].z(); });
    r.expected = load_z * std::pow(length, 3) / (3.0 * kNoPoisson.young() * inertia) + load_z * length / (5.0 / 6.0 * kNoPoisson.shear() * area);
    const EnergySnapshot& e = sink.frames.back().energy;
    r.hourglass_ratio = e.hourglass / e.internal;
    r.balance = s.energy.maxBalanceError();
    return r;
}

}  // namespace

TEST(TwoPointHexahedron, OneElementDeepStripBendsAsTimoshenkoWithItsEnergyAtThePoints) {
    const StripResult one = strip(false), two = strip(true);
    std::printf("strip one element deep: tip %.4e m (one point, physical QH 1: %+.2f %%, hourglass / internal %.3f), "
                "two points %+.2f %%, hourglass / internal %.4f, balance %.2e; Timoshenko %.4e m\n",
                one.deflection, 100.0 * (one.deflection / one.expected - 1.0), one.hourglass_ratio,
                100.0 * (two.deflection / two.expected - 1.0), two.hourglass_ratio, two.balance, two.expected);
    EXPECT_NEAR(two.deflection / two.expected, 1.0, 0.03);
    EXPECT_LT(two.hourglass_ratio, 0.01);  // the physical form keeps only the in-plane and twist modes
    EXPECT_GT(one.hourglass_ratio, 1.0);   // one point: the bending is all in the hourglass modes
    EXPECT_LT(two.balance, 0.01);
}

TEST(TwoPointHexahedron, ResultsAreBitwiseIdenticalOnOneAndTwoThreads) {
    const StripResult a = strip(true, 1), b = strip(true, 2);
    EXPECT_EQ(a.deflection, b.deflection);
    EXPECT_EQ(a.hourglass_ratio, b.hourglass_ratio);
}
