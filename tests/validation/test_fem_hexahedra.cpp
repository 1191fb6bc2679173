// Constant-stress hexahedra against exact and analytic results: the patch test, the 1-D wave speed
// sqrt(E / rho), the end-loaded cantilever (Timoshenko deflection, first bending frequency), energy
// balance, and the refusals of the time-step guards.
#include "fem_fixtures.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

using namespace rubble;
using namespace rubble::test;

namespace {

const materials::ElasticIsotropic kSteel(7850.0, 200e9, 0.3);
const materials::ElasticIsotropic kConcrete(2400.0, 30e9, 0.2);

/// 2x2x2 patch of the unit cube with every non-corner node moved at random (distorted elements).
Scene distortedPatch(const HourglassControl& hg) {
    Scene s = hexBlockScene(Vec3::Zero(), Vec3::Ones(), {2, 2, 2}, kSteel, hg);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-0.12, 0.12);
    FeNodes& nodes = s.mesh.nodes;
    for (Index n = 0; n < nodes.size(); ++n) {
        const Vec3& x = nodes.x0[n];
        int on_corner = 0;
        for (int i = 0; i < 3; ++i) on_corner += (x[i] == 0.0 || x[i] == 1.0);
        if (on_corner == 3) continue;
        for (int i = 0; i < 3; ++i)
            if (x[i] != 0.0 && x[i] != 1.0) nodes.x0[n][i] += u(rng);
    }
    nodes.x = nodes.x0;
    return s;
}

struct PatchResult {
    std::vector<materials::SymTensor> stress;
    std::vector<Vec3> slot;
};

PatchResult runPatch(const HourglassControl& hg, const Eigen::Matrix3d& grad, double dt) {
    Scene s = distortedPatch(hg);
    FeNodes& nodes = s.mesh.nodes;
    for (Index n = 0; n < nodes.size(); ++n) nodes.v[n] = grad * nodes.x[n];
    PatchResult r;
    r.slot.assign(8 * s.mesh.hexahedra.size(), Vec3::Zero());
    const SolidPart& part = s.mesh.solid_parts[0];
    fem::hexahedronForces(s.mesh, part, std::get<materials::ElasticIsotropic>(part.material), dt, r.slot);
    r.stress = s.mesh.hexahedra.stress;
    return r;
}

}  // namespace

TEST(HexahedronPatch, LinearFieldGivesExactConstantStressAndNoHourglassForce) {
    Eigen::Matrix3d grad;
    grad << 1.0, 0.4, -0.2, 0.1, -0.5, 0.3, 0.6, -0.1, 0.8;
    grad *= 1e-3;
    const double dt = 1e-3;
    const PatchResult viscous = runPatch({HourglassForm::Viscous, 0.0}, grad, dt);
    const PatchResult stiff = runPatch({HourglassForm::Stiffness, 0.5}, grad, dt);
    const PatchResult damped = runPatch({HourglassForm::Viscous, 0.5}, grad, dt);
    const PatchResult physical = runPatch({HourglassForm::Physical, 1.0}, grad, dt);
    // Exact (rotation of a zero stress is zero).
    const materials::SymTensor expected = patchStress(kSteel, grad, dt);
    const double scale = std::abs(expected[0]);
    for (const auto& s : viscous.stress)
        for (int k = 0; k < 6; ++k) EXPECT_NEAR(s[k], expected[k], 1e-12 * scale);
    // Hourglass forces vanish for a linear field: with and without hourglass control, the same forces.
    double force_scale = 0.0;
    for (const Vec3& f : viscous.slot) force_scale = std::max(force_scale, f.norm());
    for (std::size_t k = 0; k < viscous.slot.size(); ++k) {
        EXPECT_LT((stiff.slot[k] - viscous.slot[k]).norm(), 1e-12 * force_scale);
        EXPECT_LT((damped.slot[k] - viscous.slot[k]).norm(), 1e-12 * force_scale);
        EXPECT_LT((physical.slot[k] - viscous.slot[k]).norm(), 1e-12 * force_scale);
    }
}

TEST(HexahedronPatch, ConstantStressIsInEquilibriumAtTheInteriorNode) {
    Eigen::Matrix3d grad;
    grad << 0.3, 0.2, 0.0, -0.1, 0.7, 0.4, 0.2, 0.0, -0.6;
    Scene s = distortedPatch({HourglassForm::Stiffness, 0.1});
    FeNodes& nodes = s.mesh.nodes;
    for (Index n = 0; n < nodes.size(); ++n) nodes.v[n] = 1e-3 * grad * nodes.x[n];
    std::vector<Vec3> slot(8 * s.mesh.hexahedra.size(), Vec3::Zero());
    const SolidPart& part = s.mesh.solid_parts[0];
    fem::hexahedronForces(s.mesh, part, std::get<materials::ElasticIsotropic>(part.material), 1e-3, slot);
    const fem::NodeSlots slots = fem::buildNodeSlots(s.mesh);
    const Index centre = 13;  // node (1, 1, 1) of the 3 x 3 x 3 grid
    ASSERT_EQ(slots.begin[centre + 1] - slots.begin[centre], 8u);
    Vec3 sum = Vec3::Zero();
    double scale = 0.0;
    for (Index k = slots.begin[centre]; k < slots.begin[centre + 1]; ++k) {
        sum += slot[slots.slot[k]];
        scale = std::max(scale, slot[slots.slot[k]].norm());
    }
    EXPECT_GT(scale, 0.0);
    EXPECT_LT(sum.norm(), 1e-12 * scale);
}

namespace {

/// Time at which the mean x-velocity of the nodes first reaches `level`, linearly interpolated
/// between frames.
struct ArrivalClock {
    std::vector<Index> nodes;
    double level;
    double time = -1.0, last_t = 0.0, last_v = 0.0;
    void sample(const Scene& s) {
        const double v = meanOver(nodes, [&](Index n) { return s.mesh.nodes.v[n].x(); });
        if (time < 0.0 && v >= level) time = last_t + (level - last_v) / (v - last_v) * (s.time - last_t);
        last_t = s.time;
        last_v = v;
    }
};

}  // namespace

TEST(HexahedronWave, FrontTravelsAtTheBarSpeed) {
    // A 1 m steel bar of 200 x 1 x 1 hexahedra, its end x = 0 driven at 1 m/s: the half-amplitude
    // point of the front passes x = 0.25 m and x = 0.75 m 0.5 m / sqrt(E / rho) apart.
    const double v0 = 1.0;
    Scene s = hexBlockScene(Vec3::Zero(), Vec3(1.0, 0.01, 0.01), {200, 1, 1}, kSteel, {});
    fix(s.mesh, nodesWhere(s.mesh, [](const Vec3& x) { return x.x() == 0.0; }), 1, Vec3(v0, 0, 0));
    for (auto& v : s.mesh.nodes.v) v.setZero();
    s.mesh.settings.velocity_ramp_time = 10e-6;  // a 10 us rise: the front stays sharp against the 100 us transit
    ArrivalClock near{nodesWhere(s.mesh, [](const Vec3& x) { return std::abs(x.x() - 0.25) < 1e-9; }), 0.5 * v0};
    ArrivalClock far{nodesWhere(s.mesh, [](const Vec3& x) { return std::abs(x.x() - 0.75) < 1e-9; }), 0.5 * v0};
    ASSERT_EQ(near.nodes.size(), 4u);
    const double c0 = std::sqrt(kSteel.young() / kSteel.density());
    s.settings.end_time = 0.9 / c0;
    s.settings.output_interval = 1e-12;  // every step
    SamplingSink sink;
    sink.sample = [&](const Scene& scene, const OutputFrame&) {
        near.sample(scene);
        far.sample(scene);

    };
    Simulation sim(s);
    const RunOutcome out = sim.run(sink);
    ASSERT_TRUE(out.stable) << out.reason;
    ASSERT_GT(near.time, 0.0);
    ASSERT_GT(far.time, 0.0);
    const double speed = 0.5 / (far.time - near.time);
    std::printf("wave front %.1f m/s, bar speed %.1f m/s (%+.3f %%), balance error %.2e\n", speed, c0,
                100.0 * (speed / c0 - 1.0), sink.frames.back().balance_error);
    EXPECT_NEAR(speed / c0, 1.0, 0.01) << "front speed " << speed << " m/s, bar speed " << c0 << " m/s";
    EXPECT_LT(sink.frames.back().balance_error, 0.01);
}

namespace {

/// Concrete cantilever 2 m x 0.1 m x 0.1 m along x, clamped at x = 0, in hexahedra (cells along,
/// across, through the depth); `tip` is the mean z of the nodes at x = L.
struct Cantilever {
    static constexpr double kLength = 2.0, kDepth = 0.1, kWidth = 0.1;
    Scene scene;
    std::vector<Index> tip;
    Cantilever(const std::array<int, 3>& cells, const HourglassControl& hg)
        : scene(hexBlockScene(Vec3(0, 0, 0), Vec3(kLength, kWidth, kDepth), cells, kConcrete, hg)) {
        fix(scene.mesh, nodesWhere(scene.mesh, [](const Vec3& x) { return x.x() == 0.0; }));
        tip = nodesWhere(scene.mesh, [](const Vec3& x) { return x.x() == kLength; });
    }
    double tipDeflection() const {
        return meanOver(tip, [&](Index n) { return scene.mesh.nodes.x[n].z() - scene.mesh.nodes.x0[n].z(); });
    }
    static double inertia() { return kWidth * kDepth * kDepth * kDepth / 12.0; }
    /// Timoshenko tip deflection under an end load P: P L^3 / (3 E I) + P L / (kappa G A), kappa = 5/6.
    static double timoshenkoDeflection(double load) {
        const double a = kWidth * kDepth;
        return load * std::pow(kLength, 3) / (3.0 * kConcrete.young() * inertia()) +
               load * kLength / (5.0 / 6.0 * kConcrete.shear() * a);
    }
    /// First bending frequency of the Euler-Bernoulli cantilever: 1.8751^2 sqrt(E I / (rho A L^4)) / (2 pi).
    static double firstFrequency() {
        const double a = kWidth * kDepth;
        return 1.875104 * 1.875104 * std::sqrt(kConcrete.young() * inertia() / (kConcrete.density() * a * std::pow(kLength, 4))) /
               (2.0 * std::numbers::pi);
    }
};

/// Runs the cantilever to rest under an end load with dynamic relaxation (mass damping near the
/// first mode's critical value), then releases it and measures the free vibration's period.
struct CantileverResult {
    double deflection = 0.0, hourglass_ratio = 0.0, balance_static = 0.0, frequency = 0.0, balance_free = 0.0;
};

CantileverResult cantileverStaticAndFree(const HourglassControl& hg, const std::array<int, 3>& cells, double end_load) {
    Cantilever c(cells, hg);
    FeMesh& mesh = c.scene.mesh;
    const double f1 = Cantilever::firstFrequency(), period = 1.0 / f1;
    load(mesh, c.tip, Vec3(0, 0, end_load), 0.5 * period);
    mesh.settings.mass_damping = 2.0 * (2.0 * std::numbers::pi * f1);
    c.scene.settings.output_interval = period / 20.0;
    Simulation sim(c.scene);
    SamplingSink sink;
    c.scene.settings.end_time = 5.0 * period;
    RunOutcome out = sim.run(sink);
    EXPECT_TRUE(out.stable) << out.reason;
    CantileverResult r;
    r.deflection = c.tipDeflection();
    const EnergySnapshot& e = sink.frames.back().energy;
    r.hourglass_ratio = e.hourglass / e.internal;
    r.balance_static = c.scene.energy.maxBalanceError();
    // Free vibration: the load and the damping are taken away at rest.
    mesh.loads.clear();
    mesh.settings.mass_damping = 0.0;
    std::vector<double> up_crossings;
    double last_t = c.scene.time, last_z = c.tipDeflection();
    SamplingSink free;
    free.sample = [&](const Scene& s, const OutputFrame&) {
        const double z = c.tipDeflection();
        if (last_z < 0.0 && z >= 0.0) up_crossings.push_back(last_t + (0.0 - last_z) / (z - last_z) * (s.time - last_t));
        last_t = s.time;
        last_z = z;
    };
    c.scene.settings.output_interval = period / 400.0;
    c.scene.settings.end_time = c.scene.time + 3.6 * period;
    out = sim.run(free);
    EXPECT_TRUE(out.stable) << out.reason;
    if (up_crossings.size() >= 2)
        r.frequency = static_cast<double>(up_crossings.size() - 1) / (up_crossings.back() - up_crossings.front());
    r.balance_free = free.frames.back().balance_error;
    return r;
}

}  // namespace

TEST(HexahedronCantilever, TipDeflectionAndFirstFrequencyMatchBeamTheory) {
    // 80 x 2 x 4 hexahedra (4 through the depth), physical hourglass stiffness QH = 1.
    const double end_load = -1.0e3;  // N: a 10.7 mm tip deflection, 0.5 % of the span (small strain)
    const CantileverResult r = cantileverStaticAndFree({HourglassForm::Physical, 1.0}, {80, 2, 4}, end_load);
    const double expected = Cantilever::timoshenkoDeflection(end_load);
    const double f1 = Cantilever::firstFrequency();
    std::printf("cantilever: tip %.5e m vs %.5e m (%+.2f %%), hourglass / internal %.3f, f1 %.3f Hz vs %.3f Hz "
                "(%+.2f %%), balance %.2e / %.2e\n",
                r.deflection, expected, 100.0 * (r.deflection / expected - 1.0), r.hourglass_ratio, r.frequency, f1,
                100.0 * (r.frequency / f1 - 1.0), r.balance_static, r.balance_free);
    EXPECT_NEAR(r.deflection / expected, 1.0, 0.05);
    EXPECT_LT(r.hourglass_ratio, 0.10);
    EXPECT_NEAR(r.frequency / f1, 1.0, 0.03);
    EXPECT_LT(r.balance_static, 0.01);
    EXPECT_LT(r.balance_free, 0.01);
}

TEST(HexahedronStability, StepAboveTheCriticalOneIsRefusedWithTheCriticalValue) {
    Scene s = hexBlockScene(Vec3::Zero(), Vec3(0.1, 0.05, 0.05), {4, 2, 2}, kSteel, {});
    const double c = std::sqrt(kSteel.waveModulus() / kSteel.density());
    const double bound = 0.025 / c;  // L_e / c, an upper bound of the critical step (bulk viscosity lowers it)
    s.settings.dt_fixed = 1.5 * bound;
    try {
        Simulation sim(s);
        FAIL() << "a step 1.5 x L_e / c was accepted";
    } catch (const SceneRefused& e) {
        EXPECT_EQ(e.key, "simulation.dt");
        const std::string msg = e.what();
        EXPECT_NE(msg.find("above the critical step"), std::string::npos) << msg;
        EXPECT_NE(msg.find("hexahedron"), std::string::npos) << msg;
    }
    s.settings.dt_fixed = 0.9 * bound / 1.07;  // below L_e / (Q2 c + sqrt((Q2 c)^2 + c^2)), the critical step
    EXPECT_NO_THROW(Simulation sim(s));
}

TEST(HexahedronStability, NearlyIncompressibleBlockRunsStablyAtItsOwnCriticalStep) {
    // nu = 0.499: the dilatational speed is 18 x the shear speed; the step follows the element's
    // volumetric-mode bound (at 0.9 L_e / c this block turns elements inside out within 42 steps).
    const materials::ElasticIsotropic rubberlike(1100.0, 5e6, 0.499);
    Scene s = hexBlockScene(Vec3::Zero(), Vec3(0.2, 0.1, 0.1), {8, 4, 4}, rubberlike, {HourglassForm::Viscous, 0.1});
    fix(s.mesh, nodesWhere(s.mesh, [](const Vec3& x) { return x.x() == 0.0; }));
    load(s.mesh, nodesWhere(s.mesh, [](const Vec3& x) { return x.x() == 0.2; }), Vec3(0, 0, -200.0), 0.01);
    s.mesh.settings.mass_damping = 50.0;
    s.settings.end_time = 0.05;
    s.settings.output_interval = 1e-3;
    SamplingSink sink;
    Simulation sim(s);
    const double c_dil = std::sqrt(rubberlike.waveModulus() / rubberlike.density());
    EXPECT_NEAR(sim.critical().dt, 0.025 / c_dil / std::sqrt(3.0) * std::sqrt(rubberlike.waveModulus() / rubberlike.bulk()),
                1e-9 * sim.critical().dt);  // 2 / omega_vol of a cube: h / sqrt(3 K / rho)
    const RunOutcome out = sim.run(sink);
    EXPECT_TRUE(out.stable) << out.reason;
    EXPECT_LT(s.energy.maxBalanceError(), 0.01);
    for (std::size_t e = 0; e < s.mesh.hexahedra.size(); ++e)
        for (double v : s.mesh.hexahedra.stress[e]) ASSERT_TRUE(std::isfinite(v));
}

TEST(HexahedronStability, AFixedStepThatElementsOutgrowStopsTheRunNamingTheElement) {
    // A fixed step just below the critical one of the undeformed block, then a violent compression:
    // bulk viscosity and shortening lower the elements' critical step below the fixed one.
    Scene s = hexBlockScene(Vec3::Zero(), Vec3(0.1, 0.1, 0.1), {4, 4, 4}, kSteel, {});
    Simulation probe(s);
    s.settings.dt_fixed = 0.98 * probe.critical().dt;
    fix(s.mesh, nodesWhere(s.mesh, [](const Vec3& x) { return x.z() == 0.0; }));
    fix(s.mesh, nodesWhere(s.mesh, [](const Vec3& x) { return x.z() == 0.1; }), 4, Vec3(0, 0, -500.0));
    s.settings.end_time = 1e-4;
    SamplingSink sink;
    Simulation sim(s);
    const RunOutcome out = sim.run(sink);
    ASSERT_FALSE(out.stable);
    EXPECT_NE(out.reason.find("hexahedron"), std::string::npos) << out.reason;
    EXPECT_NE(out.reason.find("fell below simulation.dt"), std::string::npos) << out.reason;
}

TEST(HexahedronEnergy, ResultsAreBitwiseIdenticalOnOneAndTwoThreads) {
    const auto run = [](int threads) {
        tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
        Scene s = hexBlockScene(Vec3::Zero(), Vec3(1.0, 0.1, 0.1), {100, 4, 4}, kConcrete, {HourglassForm::Physical, 1.0});
        fix(s.mesh, nodesWhere(s.mesh, [](const Vec3& x) { return x.x() == 0.0; }));
        load(s.mesh, nodesWhere(s.mesh, [](const Vec3& x) { return x.x() == 1.0; }), Vec3(0, 1e3, -1e3), 1e-3);
        s.settings.end_time = 2e-3;
        s.settings.output_interval = 1e-4;
        SamplingSink sink;
        Simulation sim(s);
        sim.run(sink);
        return std::make_pair(s.mesh.nodes.x, s.mesh.nodes.v);
    };
    const auto one = run(1), two = run(2);
    ASSERT_EQ(one.first.size(), two.first.size());
    for (std::size_t n = 0; n < one.first.size(); ++n) {
        ASSERT_EQ(one.first[n], two.first[n]) << "node " << n;
        ASSERT_EQ(one.second[n], two.second[n]) << "node " << n;
    }
}

TEST(HexahedronEnergy, FreeBlockKickedAtOneNodeConservesEnergy) {
    // The harshest start for the ledger: all the energy in one node at t = 0, then ringing.
    for (const HourglassForm form : {HourglassForm::Viscous, HourglassForm::Stiffness, HourglassForm::Physical}) {
        Scene s = hexBlockScene(Vec3::Zero(), Vec3(0.4, 0.1, 0.1), {8, 2, 2}, kConcrete, {form, form == HourglassForm::Physical ? 1.0 : 0.1});
        s.mesh.nodes.v[20] = Vec3(3.0, -2.0, 1.0);
        s.settings.end_time = 2e-3;
        s.settings.output_interval = 2e-5;
        SamplingSink sink;
        Simulation sim(s);
        const RunOutcome out = sim.run(sink);
        ASSERT_TRUE(out.stable) << out.reason;
        std::printf("one-node kick (hourglass form %d): balance error %.2e\n", static_cast<int>(form), s.energy.maxBalanceError());
        EXPECT_LT(s.energy.maxBalanceError(), 0.01);
    }
}

TEST(HexahedronLanes, PartialBlocksAndDeadLanesLeaveEveryOtherElementUnchanged) {
    // Elements go through the kernel eight at a time: a part of 13 (a partial block) and one of 16
    // must give the same forces to the same elements, and killing one must not touch the others.
    const auto forces = [](std::size_t elements, int dead) {
        const geometry::HexBlock block = geometry::hexBlock(Vec3::Zero(), Vec3(0.16, 0.01, 0.01), {16, 1, 1});
        Scene s;
        for (const auto& x : block.nodes) s.mesh.nodes.add(x);
        const std::vector<std::array<Index, 8>> first(block.hexahedra.begin(), block.hexahedra.begin() + elements);
        s.mesh.addSolidPart("bar", kSteel, {HourglassForm::Viscous, 0.1}, first);
        for (Index n = 0; n < s.mesh.nodes.size(); ++n) {
            const Vec3& x = s.mesh.nodes.x0[n];
            s.mesh.nodes.v[n] = Vec3(std::sin(40 * x.x()), x.y() * x.z() * 1e3, std::cos(30 * x.x() + 100 * x.y()));
        }
        if (dead >= 0) s.mesh.hexahedra.alive[dead] = 0;
        std::vector<Vec3> slot(8 * s.mesh.hexahedra.size(), Vec3::Zero());
        const SolidPart& part = s.mesh.solid_parts[0];
        fem::hexahedronForces(s.mesh, part, std::get<materials::ElasticIsotropic>(part.material), 1e-7, slot);
        return slot;
    };
    const auto partial = forces(13, -1), full = forces(16, -1), holed = forces(13, 5);
    for (std::size_t k = 0; k < partial.size(); ++k) {
        ASSERT_EQ(partial[k], full[k]) << "slot " << k;
        if (k / 8 == 5) ASSERT_EQ(holed[k], Vec3::Zero());
        else ASSERT_EQ(holed[k], partial[k]) << "slot " << k;
    }
}
