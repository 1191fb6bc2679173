// Hexahedra at eight integration points (2x2x2 Gauss, physics.md §4.3) after the switch on damage,
// against exact results: the patch test (a linear field gives the exact uniform stress at every
// point and no hourglass force), the critical step of the element's highest mode (against the
// eigenvalues of the element stiffness assembled here from scratch), and a CSCM bar pulled apart
// whose cracking elements switch, erode at half their volume and keep the faces and the ledger.
#include "fem_fixtures.hpp"

#include "rubble/engine/fem/fem_passes.hpp"
#include "rubble/engine/fem/fe_engines.hpp"
#include "rubble/engine/fem/hex8_kinematics.hpp"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstdio>
#include <random>

using namespace rubble;
using namespace rubble::test;

namespace {

const materials::ElasticIsotropic kConcrete(2400.0, 30e9, 0.2);

void switchAll(Scene& s, double damage = 1.0) {
    s.mesh.useFullIntegration(0, damage);
    for (Index e = 0; e < s.mesh.hexahedra.size(); ++e) s.mesh.switchToFullIntegration(e);
}

/// Highest omega^2 of one element under lumped mass rho V / 8 per node: K = sum_p det J_p
/// B_p^T D B_p at the 2x2x2 Gauss points, assembled here with its own shape functions.
double exactHighestModeSquared(const fem::NodeValues& x, const materials::ElasticIsotropic& m) {
    const double lambda = m.lame(), mu = m.shear(), a = 1.0 / std::sqrt(3.0);
    Eigen::Matrix<double, 24, 24> k = Eigen::Matrix<double, 24, 24>::Zero();
    double volume = 0.0;
    for (int p = 0; p < 8; ++p) {
        const double c[3] = {fem::kSign[0][p] * a, fem::kSign[1][p] * a, fem::kSign[2][p] * a};
        Eigen::Matrix<double, 3, 8> dn;
        for (int n = 0; n < 8; ++n)
            for (int d = 0; d < 3; ++d) {
                double v = 0.125 * fem::kSign[d][n];
                for (int e = 0; e < 3; ++e)
                    if (e != d) v *= 1.0 + fem::kSign[e][n] * c[e];
                dn(d, n) = v;
            }
        Eigen::Matrix3d jac;  // J_id = dx_i / dxi_d
        for (int i = 0; i < 3; ++i)
            for (int d = 0; d < 3; ++d) jac(i, d) = (Eigen::Map<const Eigen::Matrix<double, 1, 8>>(x[i].data()) * dn.row(d).transpose())(0);
        const Eigen::Matrix<double, 3, 8> grad = jac.transpose().inverse() * dn;
        Eigen::Matrix<double, 6, 24> b = Eigen::Matrix<double, 6, 24>::Zero();
        for (int n = 0; n < 8; ++n) {
            b(0, 3 * n) = grad(0, n), b(1, 3 * n + 1) = grad(1, n), b(2, 3 * n + 2) = grad(2, n);
            b(3, 3 * n) = grad(1, n), b(3, 3 * n + 1) = grad(0, n);
            b(4, 3 * n + 1) = grad(2, n), b(4, 3 * n + 2) = grad(1, n);
            b(5, 3 * n) = grad(2, n), b(5, 3 * n + 2) = grad(0, n);
        }
        Eigen::Matrix<double, 6, 6> dm = Eigen::Matrix<double, 6, 6>::Zero();
        dm.topLeftCorner<3, 3>().setConstant(lambda);
        for (int i = 0; i < 3; ++i) dm(i, i) += 2.0 * mu, dm(3 + i, 3 + i) = mu;
        k += jac.determinant() * b.transpose() * dm * b;
        volume += jac.determinant();
    }
    const double mass = 0.125 * m.density() * volume;
    return Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 24, 24>>(k / mass).eigenvalues().maxCoeff();
}

fem::NodeValues elementNodes(const FeNodes& nodes, const std::array<Index, 8>& conn) {
    fem::NodeValues x;
    for (int n = 0; n < 8; ++n)
        for (int i = 0; i < 3; ++i) x[i][n] = nodes.x[conn[n]][i];
    return x;
}

fem::NodeValues elementNodes(const Scene& s, Index e) { return elementNodes(s.mesh.nodes, s.mesh.hexahedra.nodes[e]); }

}  // namespace

TEST(FullIntegration, IsChosenPerPartWithinItsBounds) {
    Scene s = hexBlockScene(Vec3::Zero(), Vec3(0.2, 0.2, 0.2), {2, 2, 2}, kConcrete, {HourglassForm::Physical, 1.0});
    EXPECT_THROW(s.mesh.switchToFullIntegration(0), std::logic_error);  // the part may not switch
    EXPECT_THROW(s.mesh.useFullIntegration(0, 0.0), std::invalid_argument);
    EXPECT_THROW(s.mesh.useFullIntegration(0, 1.5), std::invalid_argument);
    EXPECT_THROW(s.mesh.useFullIntegration(0, 0.5, -1.0), std::invalid_argument);
    EXPECT_THROW(s.mesh.useFullIntegration(3, 0.5), std::out_of_range);
    s.mesh.useFullIntegration(0, 0.5);
    s.mesh.switchToFullIntegration(2);
    EXPECT_EQ(s.mesh.hexahedra.full_slot[2], 0);
    EXPECT_EQ(s.mesh.hexahedra.full_stress.size(), 8u);
    EXPECT_THROW(s.mesh.switchToFullIntegration(2), std::logic_error);  // once
    Scene plate = hexBlockScene(Vec3::Zero(), Vec3(0.6, 0.6, 0.1), {6, 6, 1}, kConcrete, {HourglassForm::Physical, 1.0});
    plate.mesh.useThicknessPoints(0);
    EXPECT_THROW(plate.mesh.useFullIntegration(0, 0.5), std::invalid_argument);
}

TEST(FullIntegration, LinearFieldGivesTheExactUniformStressAtEveryPointAndNoHourglassForce) {
    Scene s = hexBlockScene(Vec3::Zero(), Vec3(0.6, 0.6, 0.6), {3, 3, 3}, kConcrete, {HourglassForm::Physical, 1.0});
    for (Index n = 0; n < s.mesh.nodes.size(); ++n) {  // distort the interior nodes
        Vec3& x = s.mesh.nodes.x0[n];
        if ((x.array() > 0.0).all() && (x.array() < 0.6).all())
            x += Vec3(0.03 * std::sin(7.0 * n), 0.02 * std::cos(5.0 * n), 0.025 * std::sin(3.0 * n));
    }
    s.mesh.nodes.x = s.mesh.nodes.x0;
    switchAll(s);
    const auto [slot, expected] = linearFieldStep(s, kConcrete);
    const double scale = std::abs(expected[0]);
    ASSERT_EQ(s.mesh.hexahedra.full_stress.size(), 8u * 27u);
    for (const auto& p : s.mesh.hexahedra.full_stress)
        for (int k = 0; k < 6; ++k) EXPECT_NEAR(p[k], expected[k], 1e-12 * scale);
    // Uniform stress: the forces of the centre element are -sigma b, as for one point.
    const fem::HexGradients g = fem::hexGradients(elementNodes(s, 13));
    const auto& sg = s.mesh.hexahedra.stress[13];
    for (int n = 0; n < 8; ++n) {
        const Vec3 f(-(sg[0] * g.b[0][n] + sg[3] * g.b[1][n] + sg[5] * g.b[2][n]),
                     -(sg[3] * g.b[0][n] + sg[1] * g.b[1][n] + sg[4] * g.b[2][n]),
                     -(sg[5] * g.b[0][n] + sg[4] * g.b[1][n] + sg[2] * g.b[2][n]));
        EXPECT_LT((slot[8 * 13 + n] - f).norm(), 1e-9 * f.norm() + 1e-12) << "node " << n;
    }
    for (double e : s.mesh.hexahedra.hourglass_energy) EXPECT_EQ(e, 0.0);
}

TEST(FullIntegration, CriticalStepFollowsTheHighestModeOfCubesAndDistortedElements) {
    // One element: the FB estimate L_e / c is 1.22 times the stable step of a cube at eight points.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    double worst_fb = 1e9;
    for (int trial = 0; trial < 40; ++trial) {
        // The nodes are moved before the part is made: its lumped mass is rho V0 / 8.
        Scene s;
        geometry::HexBlock block = geometry::hexBlock(Vec3::Zero(), Vec3(0.2, 0.2, 0.2), {1, 1, 1});
        const double amount = trial == 0 ? 0.0 : 0.05 * (trial % 5 + 1) / 5.0;
        for (Vec3& x : block.nodes) s.mesh.nodes.add(x + amount * Vec3(u(rng), u(rng), u(rng)));
        if (!(fem::hexGradients(elementNodes(s.mesh.nodes, block.hexahedra[0])).volume > 0.0)) continue;
        s.mesh.addSolidPart("block", kConcrete, {HourglassForm::Physical, 1.0}, block.hexahedra);
        switchAll(s);
        const fem::NodeValues x = elementNodes(s, 0);
        std::vector<Vec3> slot(8, Vec3::Zero());
        const SolidPart& part = s.mesh.solid_parts[0];
        const fem::ElementPassResult r =
            fem::hexahedronForces(s.mesh, part, std::get<materials::ElasticIsotropic>(part.material), 1e-9, slot);
        const double c = std::sqrt(kConcrete.waveModulus() / kConcrete.density());
        const double length = fem::hexGradients(x).volume / fem::largestFaceArea(x);
        const double qs = s.mesh.settings.bulk_linear * c;
        const double exact = 2.0 / std::sqrt(exactHighestModeSquared(x, kConcrete));
        const double ce = length / exact;  // the stable step's own wave speed (L_e omega / 2), never below c
        const double expected = length / (qs + std::sqrt(qs * qs + std::max(c * c, 1.02 * ce * ce)));
        EXPECT_LT(r.critical_dt, exact) << "trial " << trial;  // stable
        EXPECT_NEAR(r.critical_dt / expected, 1.0, 1e-3) << "trial " << trial;
        worst_fb = std::min(worst_fb, exact / (length / c));
        if (trial == 0) EXPECT_NEAR(exact / (length / c), std::sqrt(2.0 / 3.0), 1e-9);  // the cube
    }
    std::printf("eight points: stable step / (L_e / c) down to %.3f over the distorted elements\n", worst_fb);
    EXPECT_LT(worst_fb, 0.82);
}

namespace {

struct BarResult {
    std::size_t switched = 0, eroded = 0;
    double balance = 0.0, hourglass = 0.0, internal = 0.0;
    std::vector<double> damage;
    bool faces_kept = false;
};

/// A CSCM bar 0.4 x 0.05 x 0.05 m (8 elements) pulled apart at 1 m/s for 3 cm (7.5 % strain).
BarResult pulledBar(double switch_damage, int threads, double hourglass_density = 0.0) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    Scene s;
    s.settings.gravity = Vec3::Zero();
    const geometry::HexBlock block = geometry::hexBlock(Vec3::Zero(), Vec3(0.4, 0.05, 0.05), {8, 1, 1});
    for (const auto& x : block.nodes) s.mesh.nodes.add(x);
    s.mesh.addSolidPart("concrete", materials::CscmConcrete(materials::cscmDefaults(28.0, 19.0, 2400.0)),
                        {HourglassForm::Physical, 1.0}, block.hexahedra);
    if (switch_damage <= 1.0) s.mesh.useFullIntegration(0, switch_damage, hourglass_density);
    fix(s.mesh, nodesWhere(s.mesh, [](const Vec3& x) { return x.x() == 0.0; }), 1);
    fix(s.mesh, nodesWhere(s.mesh, [](const Vec3& x) { return x.norm() == 0.0; }), 7);
    fix(s.mesh, nodesWhere(s.mesh, [](const Vec3& x) { return x.x() == 0.4; }), 1, Vec3(1.0, 0, 0));
    for (auto& v : s.mesh.nodes.v) v.setZero();
    s.mesh.settings.velocity_ramp_time = 1e-4;
    s.settings.end_time = 0.03;
    s.settings.output_interval = 1e-4;
    SamplingSink sink;
    Simulation sim(s);
    const RunOutcome out = sim.run(sink);
    EXPECT_TRUE(out.stable) << out.reason;
    BarResult r;
    const Hexahedra& h = s.mesh.hexahedra;
    for (std::size_t e = 0; e < h.size(); ++e) {
        r.eroded += h.alive[e] == 0;
        if (!h.full_slot.empty() && h.full_slot[e] >= 0) {
            ++r.switched;
            EXPECT_EQ(h.hourglass[e], (std::array<double, 12>{})) << "element " << e;  // no hourglass control at eight points
        }
        r.damage.push_back(h.damage[e]);
    }
    r.balance = s.energy.maxBalanceError();
    r.hourglass = s.energy.current.hourglass;
    r.internal = s.energy.current.internal;
    r.faces_kept = s.mesh.exterior.sorted() == fem::exteriorFacesFromScratch(h.nodes, h.alive);
    return r;
}

}  // namespace

TEST(FullIntegration, CrackingBarSwitchesErodesAndKeepsFacesAndLedgerOnAnyThreadCount) {
    const BarResult one = pulledBar(0.1, 1), two = pulledBar(0.1, 2);
    std::printf("CSCM bar pulled apart, switch at d = 0.1: %zu of 8 switched, %zu eroded, balance %.2e, "
                "hourglass / internal %.2e\n", two.switched, two.eroded, two.balance, two.hourglass / two.internal);
    EXPECT_GE(two.switched, 1u);
    EXPECT_GE(two.eroded, 1u);
    EXPECT_TRUE(two.faces_kept);
    EXPECT_LT(two.balance, 0.01);
    EXPECT_EQ(one.switched, two.switched);
    EXPECT_EQ(one.damage, two.damage);  // the switch is made in element order after the pass
    // An hourglass work per volume no element reaches keeps every element at one point.
    const BarResult never = pulledBar(0.1, 2, 1e12);
    EXPECT_EQ(never.switched, 0u);
    EXPECT_GE(never.eroded, 1u);
}
