// What the fields snapshots add when a scene asks (output.particle_forces, output.contact_network):
// the force record of the integration (contact force and torque per particle, gravity taken out) and
// the contact network of the present state, against forces known in closed form.
#include "rubble/engine/dem/contact_network.hpp"
#include "rubble/engine/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace rubble;

namespace {

constexpr double kRadius = 0.01, kDensity = 2800.0, kBulk = 3.0e9;

/// Calls `check` on every frame.
struct FrameCheck final : OutputSink {
    std::function<void(const Scene&, const OutputFrame&)> check;
    int frames = 0;
    void frame(const Scene& scene, const OutputFrame& f) override {
        check(scene, f);
        ++frames;
    }
};

Scene sceneWith(const ContactPairParameters& contact, const Vec3& gravity) {
    Scene s;
    s.contact_table = ContactTable(1, contact);
    s.settings.gravity = gravity;
    s.settings.output_interval = 1e9;  // frames at the first and the last step
    return s;
}

/// Runs two steps, `check` called at both frames.
void runTwoSteps(Scene& s, const std::function<void(const Scene&, const OutputFrame&)>& check) {
    Simulation sim(s);
    s.settings.end_time = 1.5 * s.dt;
    FrameCheck sink;
    sink.check = check;
    const RunOutcome out = sim.run(sink);
    ASSERT_TRUE(out.stable) << out.reason;
    EXPECT_EQ(sink.frames, 2);
}

}  // namespace

TEST(ForceRecord, OffUnlessEnabledAndKeptPerParticleThroughAdd) {
    Particles p;
    p.add(Vec3::Zero(), Vec3::Zero(), kRadius, kDensity, kBulk, 0);
    EXPECT_FALSE(p.recordsForces());
    EXPECT_TRUE(p.f_record.empty() && p.t_record.empty());
    p.enableForceRecord();
    p.add(Vec3::Ones(), Vec3::Zero(), kRadius, kDensity, kBulk, 0);
    EXPECT_EQ(p.f_record.size(), 2u);
    EXPECT_EQ(p.t_record.size(), 2u);
}

TEST(ForceRecord, PairAtRestFeelsTheSpringBothWaysAndTheNetworkAgrees) {
    Scene s = sceneWith(ContactPairParameters{}, Vec3::Zero());
    const double overlap = 1.0e-4;
    s.particles.add(Vec3(0, 0, 0), Vec3::Zero(), kRadius, kDensity, kBulk, 0);
    s.particles.add(Vec3(2 * kRadius - overlap, 0, 0), Vec3::Zero(), kRadius, kDensity, kBulk, 0);
    s.particles.add(Vec3(1, 1, 1), Vec3::Zero(), kRadius, kDensity, kBulk, 0);  // alone
    s.particles.enableForceRecord();
    const double kn = ContactPairParameters{}.norm_k * (kBulk * kRadius) / 2.0;  // Eq. 16, equal spheres

    Simulation sim(s);  // builds the contact list
    const dem::ContactNetwork network = dem::contactNetwork(s);
    ASSERT_EQ(network.pairs.size(), 1u);
    EXPECT_NEAR(network.normal_force[0], kn * overlap, 1e-9 * kn * overlap) << "at rest: the spring alone";
    std::array<Index, 2> ends{network.pairs[0][0], network.pairs[0][1]};
    EXPECT_EQ(s.particles.id[ends[0]] + s.particles.id[ends[1]], 1u) << "the pair joins particles 0 and 1";

    s.settings.end_time = 1.5 * s.dt;
    FrameCheck sink;
    sink.check = [&](const Scene& scene, const OutputFrame& f) {
        if (f.step != 0) return;
        const Particles& p = scene.particles;
        for (std::size_t i = 0; i < p.size(); ++i) {
            const Vec3 expected = p.id[i] == 2 ? Vec3::Zero() : Vec3((p.id[i] == 0 ? -1.0 : 1.0) * kn * overlap, 0, 0);
            EXPECT_LT((p.f_record[i] - expected).norm(), 1e-9 * kn * overlap) << "particle " << p.id[i] << ": "
                                                                             << p.f_record[i].transpose();
            EXPECT_EQ(p.t_record[i], Vec3::Zero()) << "no friction, no torque";
        }
    };
    ASSERT_TRUE(sim.run(sink).stable);
    EXPECT_EQ(sink.frames, 2);
}

TEST(ForceRecord, ParticleForcesSumToWhatTheWallsCarry) {
    // A stack of two spheres on the ground and one in free fall: the pair forces cancel, so the
    // particles' contact forces add up to minus the force on the ground; gravity is not in them.
    Scene s = sceneWith(ContactPairParameters{}, Vec3(0, 0, -9.81));
    const Index ground = s.addWall("ground", ContactPairParameters{});
    s.walls.addPlane(ground, Vec3::Zero(), Vec3::UnitZ());
    s.particles.add(Vec3(0, 0, kRadius - 2e-5), Vec3::Zero(), kRadius, kDensity, kBulk, 0);
    s.particles.add(Vec3(0, 0, 3 * kRadius - 5e-5), Vec3::Zero(), kRadius, kDensity, kBulk, 0);
    s.particles.add(Vec3(0.5, 0, 0.5), Vec3::Zero(), kRadius, kDensity, kBulk, 0);
    s.particles.enableForceRecord();
    runTwoSteps(s, [&](const Scene& scene, const OutputFrame& f) {
        if (f.step != 0) return;  // the first frame's wall force is that step's own, not an interval mean
        const Particles& p = scene.particles;
        Vec3 sum = Vec3::Zero();
        for (std::size_t i = 0; i < p.size(); ++i) {
            sum += p.f_record[i];
            // Free fall: no contact force, but for the round-off of (m g + contacts) - m g.
            if (p.id[i] == 2) EXPECT_LT(p.f_record[i].norm(), 1e-15 * p.m[i] * 9.81) << p.f_record[i].transpose();
            else EXPECT_GT(p.f_record[i].z(), 0.0) << "pushed up";
        }
        ASSERT_EQ(f.walls.size(), 1u);
        EXPECT_GT(f.walls[0].resultant.norm(), 0.0);
        EXPECT_LT((sum + f.walls[0].resultant).norm(), 1e-9 * f.walls[0].resultant.norm())
                << sum.transpose() << " vs " << f.walls[0].resultant.transpose();
    });
}

TEST(ForceRecord, FrictionTorqueIsTheTangentialForceAtTheContactPoint) {
    ContactPairParameters contact;
    contact.friction = 0.5;
    Scene s = sceneWith(contact, Vec3(0, 0, -9.81));
    const Index ground = s.addWall("ground", contact);
    s.walls.addPlane(ground, Vec3::Zero(), Vec3::UnitZ());
    s.particles.add(Vec3(0, 0, kRadius - 2e-5), Vec3(1.0, 0, 0), kRadius, kDensity, kBulk, 0);
    s.particles.enableForceRecord();
    runTwoSteps(s, [&](const Scene& scene, const OutputFrame&) {
        const Particles& p = scene.particles;
        ASSERT_TRUE(p.rotating());
        const Vec3 arm = -kRadius * Vec3::UnitZ();  // centre to the contact point
        EXPECT_LT(p.f_record[0].x(), 0.0) << "friction opposes the sliding";
        EXPECT_GT(p.t_record[0].y(), 0.0) << "and spins the sphere forward";
        EXPECT_LT((p.t_record[0] - arm.cross(p.f_record[0])).norm(), 1e-9 * p.t_record[0].norm());
    });
}

TEST(ContactNetwork, OnlyOverlappingPairsWithTheDashpotOfTheirApproach) {
    ContactPairParameters contact;
    contact.damping_normal = 0.3;
    Scene s = sceneWith(contact, Vec3::Zero());
    const double overlap = 1.0e-4, speed = 0.05;
    s.particles.add(Vec3(0, 0, 0), Vec3(speed, 0, 0), kRadius, kDensity, kBulk, 0);
    s.particles.add(Vec3(2 * kRadius - overlap, 0, 0), Vec3::Zero(), kRadius, kDensity, kBulk, 0);
    s.particles.add(Vec3(4 * kRadius - overlap + 1e-4, 0, 0), Vec3::Zero(), kRadius, kDensity, kBulk, 0);  // near, apart
    Simulation sim(s);
    ASSERT_GE(s.pairs.size(), 2u) << "the apart pair is a candidate of the list";
    const dem::ContactNetwork network = dem::contactNetwork(s);
    ASSERT_EQ(network.pairs.size(), 1u) << "only the pair in touch";
    const double kn = contact.norm_k * (kBulk * kRadius) / 2.0;
    const double m = kDensity * 4.0 / 3.0 * M_PI * std::pow(kRadius, 3);
    const double cn = 2.0 * contact.damping_normal * std::sqrt(0.5 * m * kn);  // Eq. 17, m* = m / 2
    EXPECT_NEAR(network.normal_force[0], kn * overlap + cn * speed, 1e-9 * kn * overlap);
}
