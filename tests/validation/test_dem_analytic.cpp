// Analytic DEM checks (physics.md §5): restitution of the linear spring–dashpot, static overlap,
// rolling and sliding on an incline (PAPER Eq. 13-17).
#include "dem_fixtures.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace rubble;
using namespace rubble::test;

class Restitution : public ::testing::TestWithParam<double> {};

TEST_P(Restitution, HeadOnCollisionMatchesAnalytic) {
    const double eta = GetParam();
    EXPECT_NEAR(headOnRestitution(eta, false), restitutionCoefficient(eta), 0.01 * restitutionCoefficient(eta));
}

TEST_P(Restitution, DropOnPlaneMatchesAnalytic) {
    const double eta = GetParam();
    EXPECT_NEAR(wallRestitution(eta, false), restitutionCoefficient(eta), 0.01 * restitutionCoefficient(eta));
}

TEST_P(Restitution, NoTensionClipMatchesClosedFormContactEnd) {
    const double eta = GetParam();
    const double expected = clippedRestitution(eta);
    EXPECT_GE(expected, restitutionCoefficient(eta));  // ending early can only keep more energy
    EXPECT_NEAR(headOnRestitution(eta, true), expected, 0.01 * expected);
    EXPECT_NEAR(wallRestitution(eta, true), expected, 0.01 * expected);
}

INSTANTIATE_TEST_SUITE_P(DampingRatios, Restitution, ::testing::Values(0.05, 0.3, 0.6));

TEST(LinearSpringDashpot, RestingOverlapIsWeightOverStiffness) {
    ContactPairParameters c = frictionless(0.3, true);
    Scene s = emptyScene(c, Vec3(0, 0, -9.81));
    addPlaneWall(s, Vec3::Zero(), Vec3::UnitZ(), c);
    s.particles.add(Vec3(0, 0, kRadius), Vec3::Zero(), kRadius, kDensity, bulk(), 0);
    Simulation sim(s);
    runTo(sim, s, 0.1);
    const double kn = c.norm_k * bulk() * kRadius;  // wall limit of Eq. 16
    const double expected = s.particles.m[0] * 9.81 / kn;
    EXPECT_NEAR(kRadius - s.particles.x[0].z(), expected, 0.005 * expected);
}

namespace {
struct InclineMotion {
    double acceleration;          ///< of the centre, down the slope
    double angular_acceleration;  ///< about the axis n x downhill
};

InclineMotion inclineMotion(double theta_deg, double mu) {
    const double theta = theta_deg * M_PI / 180.0, g = 9.81;
    ContactPairParameters c;
    c.damping_normal = 0.3;
    c.damping_tangential = 0.3;
    c.friction = mu;
    Scene s = emptyScene(c, Vec3(0, 0, -g));
    const Vec3 n(std::sin(theta), 0, std::cos(theta));
    const Vec3 downhill(std::cos(theta), 0, -std::sin(theta));
    addPlaneWall(s, Vec3::Zero(), n, c);
    const double m = kDensity * 4.0 / 3.0 * M_PI * std::pow(kRadius, 3);
    const double kn = c.norm_k * bulk() * kRadius;
    s.particles.add((kRadius - m * g * std::cos(theta) / kn) * n, Vec3::Zero(), kRadius, kDensity, bulk(), 0);
    s.settings.skin = 0.05;  // the sphere rolls far; keep the wall candidate
    Simulation sim(s);
    const Vec3 axis = n.cross(downhill);
    runTo(sim, s, 0.05);
    const double v1 = s.particles.v[0].dot(downhill), w1 = s.particles.w[0].dot(axis), t1 = s.time;
    runTo(sim, s, 0.25);
    const double v2 = s.particles.v[0].dot(downhill), w2 = s.particles.w[0].dot(axis), t2 = s.time;
    return {(v2 - v1) / (t2 - t1), (w2 - w1) / (t2 - t1)};
}
}  // namespace

TEST(CoulombFriction, SphereRollsWithoutSlipOnIncline) {
    const double theta = 30.0, mu = 0.5;  // mu >= (2/7) tan(theta) = 0.165
    const InclineMotion m = inclineMotion(theta, mu);
    const double a = 5.0 / 7.0 * 9.81 * std::sin(theta * M_PI / 180.0);
    EXPECT_NEAR(m.acceleration, a, 0.01 * a);
    EXPECT_NEAR(m.angular_acceleration, a / kRadius, 0.01 * a / kRadius);  // no slip: alpha = a / r
}

TEST(CoulombFriction, SphereSlidesOnInclineBelowRollingThreshold) {
    const double theta = 30.0, mu = 0.1, g = 9.81;  // mu < 0.165
    const double th = theta * M_PI / 180.0;
    const InclineMotion m = inclineMotion(theta, mu);
    const double a = g * (std::sin(th) - mu * std::cos(th));
    const double alpha = 5.0 * mu * g * std::cos(th) / (2.0 * kRadius);
    EXPECT_NEAR(m.acceleration, a, 0.01 * a);
    EXPECT_NEAR(m.angular_acceleration, alpha, 0.01 * alpha);
}
