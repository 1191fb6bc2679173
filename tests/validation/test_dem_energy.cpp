// Energy conservation and balance of the DEM core (DESIGN "Energy is accounted"), and bitwise
// determinism across thread counts.
#include "dem_fixtures.hpp"

#include "rubble/app/run_command.hpp"
#include "rubble/app/scene_loader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <tbb/global_control.h>

#include <filesystem>

using namespace rubble;
using namespace rubble::test;

TEST(EnergyLedger, ElasticFrictionlessGasConservesEnergyOver1e5Steps) {
    Scene s = gasInABox(0.0, 0.0);
    Simulation sim(s);
    s.settings.end_time = 1e5 * s.dt;
    MaxDrift drift;
    const RunOutcome out = sim.run(drift);
    ASSERT_TRUE(out.stable) << out.reason;
    EXPECT_EQ(out.steps, 100000u);
    EXPECT_GT(s.rebuilds, 10u);                      // the gas really moves
    EXPECT_GT(s.energy.current.dissipated(), -1.0);  // nothing to dissipate ...
    EXPECT_EQ(s.energy.current.dissipated(), 0.0);   // ... and nothing is
    EXPECT_LT(drift.max_drift, 1e-3);
}

TEST(EnergyLedger, DampedGasBalancesDissipation) {
    Scene s = gasInABox(0.3, 0.0);
    Simulation sim(s);
    s.settings.end_time = 2e4 * s.dt;
    NullSink sink;
    ASSERT_TRUE(sim.run(sink).stable);
    EXPECT_GT(s.energy.current.dissipated_normal, 0.2 * s.energy.initial.kinetic());  // real dissipation
    EXPECT_LT(s.energy.maxBalanceError(), 1e-3);
}

TEST(EnergyLedger, FrictionalDampedGasBalancesDissipation) {
    Scene s = gasInABox(0.3, 0.5);
    Simulation sim(s);
    s.settings.end_time = 2e4 * s.dt;
    NullSink sink;
    ASSERT_TRUE(sim.run(sink).stable);
    EXPECT_GT(s.energy.current.dissipated_friction, 0.0);
    EXPECT_GT(s.energy.current.dissipated_tangential, 0.0);
    EXPECT_LT(s.energy.maxBalanceError(), 1e-3);
}

// Newton's third law through the force blocks: 5000 free spheres span several blocks of
// kForceBlock slots, so many contacts hand their force across blocks; linear momentum stays put to
// round-off with damping and friction on.
TEST(Momentum, FreeCloudAcrossForceBlocksConservesLinearMomentum) {
    Scene s = gasInABox(0.3, 0.5, 5000, false);
    ASSERT_GT(s.particles.size(), 2 * std::size_t(kForceBlock));
    const auto momentum = [&] {
        Vec3 sum = Vec3::Zero();
        double scale = 0.0;
        for (std::size_t i = 0; i < s.particles.size(); ++i) {
            sum += s.particles.m[i] * s.particles.v[i];
            scale += s.particles.m[i] * s.particles.v[i].norm();
        }
        return std::pair(sum, scale);
    };
    const auto [p0, scale] = momentum();
    Simulation sim(s);
    s.settings.end_time = 2000 * s.dt;
    NullSink sink;
    ASSERT_TRUE(sim.run(sink).stable);
    const std::size_t crossing = s.pairs.external_target.size();
    EXPECT_GT(crossing, 100u);                                       // the block-crossing path is used
    std::vector<Index> slots(s.pairs.external_target);               // and hands each share to its own slot
    std::sort(slots.begin(), slots.end());
    for (std::size_t e = 0; e < slots.size(); ++e) ASSERT_EQ(slots[e], e);
    EXPECT_GT(s.energy.current.dissipated_normal, 0.0);              // and the spheres did collide
    EXPECT_LT((momentum().first - p0).norm(), 1e-12 * scale) << "momentum change " << (momentum().first - p0).transpose();
}

TEST(Determinism, PackingIsBitwiseEqualOnOneAndTwoThreads) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "rubble_determinism";
    std::string digest[2];
    for (int threads : {1, 2}) {
        app::LoadedScene loaded = app::loadScene(std::filesystem::path(RUBBLE_SOURCE_DIR) / "scenes/packing.toml",
                                                 {"particles.count=5000", "output.fields=false",
                                                  "output.final_particles=false"});
        loaded.scene.settings.end_time = 2000 * 0.2 * criticalStep(loaded.scene).dt;
        app::RunOptions options;
        options.threads = threads;
        options.out_dir = dir / std::to_string(threads);
        const auto summary = app::runScene(loaded, options);
        EXPECT_EQ(summary["steps"].get<int>(), 2000);
        EXPECT_GT(summary["rebuilds"].get<int>(), 5);
        digest[threads - 1] = summary["state_digest"].get<std::string>();
    }
    EXPECT_EQ(digest[0], digest[1]);
}
