// Element pass of the constant-stress hexahedron (LS-DYNA ELFORM 1, physics.md §4.1-4.2): uniform
// gradients and exact volume (Flanagan-Belytschko 1981). Stress update of the interval t(n-1)..t(n):
// L = v(n-1/2) grad N at the mid-step geometry x(n-1/2) = x(n) - dt/2 v(n-1/2) (midStepGradient:
// from the gradient at x(n), exact for linear fields), D = sym L,
// W = skw L, sigma <- Q sigma Q^T with the Hughes-Winget Q = (I - dt W/2)^-1 (I + dt W/2) (and the
// history tensors the material lists), then the material kernel with D dt; a rigid increment gives
// D = 0 and Q = its own rotation exactly, so the update is objective for any step. Bulk viscosity
// q = rho L (Q1 L e_kk^2 - Q2 c e_kk) in compression (e_kk = tr D), internal forces
// f_iI = -(sigma - q I)_ij b_jI and hourglass forces (hourglass_forces.hpp: FB viscous or stiffness,
// or physical) at x(n), the element's critical step L_e / (Q + sqrt(Q^2 + c^2)) with L_e = V / A_max
// at x(n), and element energies (the trapezoid of the nodal forces at n-1 and n along the nodes'
// displacement). Elements go kLanes at a time through SIMD lanes; the material update runs lane by
// lane (it may branch). Thin elements of a part with two points through the thickness, and
// elements switched to eight points, go one by one through multi_point_hexahedron.hpp; a one-point
// element that meets its part's full_integration_damage and full_integration_hourglass switches
// after the pass.
#include "rubble/engine/fem/fem_passes.hpp"
#include "rubble/engine/fem/simd_lanes.hpp"
#include "rubble/engine/fem/fe_timestep.hpp"
#include "rubble/engine/fem/hex8_kinematics.hpp"
#include "rubble/engine/fem/thickness_axes.hpp"
#include "history_rotation.hpp"
#include "hourglass_forces.hpp"
#include "multi_point_hexahedron.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace rubble::fem {

void ElementPassResult::join(const ElementPassResult& o) {
    if (o.critical_dt < critical_dt ||
        (o.critical_dt == critical_dt && std::pair(o.critical_is_beam, o.critical_element) < std::pair(critical_is_beam, critical_element))) {
        critical_dt = o.critical_dt;
        critical_element = o.critical_element;
        critical_is_beam = o.critical_is_beam;
    }
    if (o.inverted && (!inverted || o.inverted_element < inverted_element)) {
        inverted = true;
        inverted_element = o.inverted_element;
    }
    erosion_flags += o.erosion_flags;
    full_switches += o.full_switches;
}

namespace {

// Blocks of kLanes elements; a task takes this many blocks (fixed block boundaries: the same lanes
// and the same results on any thread count).
constexpr std::size_t kGrainBlocks = 32;

}  // namespace

template <class Material>
ElementPassResult hexahedronForces(FeMesh& mesh, const SolidPart& part, const Material& material, double dt_strain,
                                   std::span<Vec3> slot_force) {
    Hexahedra& hex = mesh.hexahedra;
    const FeNodes& nodes = mesh.nodes;
    const FeSettings& set = mesh.settings;
    const double rho = material.density();
    const HourglassControl hg = part.hourglass;
    const bool nearly_incompressible = isNearlyIncompressible(material.bulk(), material.shear());
    const double bulk_speed_sq = material.bulk() / rho;
    const double c = std::sqrt(material.waveModulus() / rho);  // hypo-elastic stand-in: constant per part
    const double young = 9.0 * material.bulk() * material.shear() / (3.0 * material.bulk() + material.shear());
    const HourglassConstants hc{hg, rho, c, material.waveModulus(), young, material.shear()};
    const SolidPassConstants pc{hc, bulk_speed_sq, nearly_incompressible, material.bulk() - 2.0 * material.shear() / 3.0,
                                material.shear()};
    const bool two_point = part.thickness_points == 2;
    const bool may_switch = part.full_integration_damage <= 1.0;
    const auto switches = [&hex, &part](std::size_t e) {
        return hex.damage[e] >= part.full_integration_damage &&
               hex.hourglass_energy[e] >= part.full_integration_hourglass * hex.volume0[e];
    };
    const std::size_t blocks = (part.end - part.begin + kLanes - 1) / kLanes;
    ElementPassResult result = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, blocks, kGrainBlocks), ElementPassResult{},
        [&](const tbb::blocked_range<std::size_t>& range, ElementPassResult acc) {
            for (std::size_t block = range.begin(); block != range.end(); ++block) {
                const std::size_t base = part.begin + block * kLanes;
                const int width = static_cast<int>(std::min<std::size_t>(kLanes, part.end - base));
                // Lanes of dead elements (and past the part's end) compute a copy of a live one and
                // are discarded.
                // Elements with two points through their thickness or eight points go one by one.
                bool live[kLanes] = {};
                int first_live = -1;
                for (int l = 0; l < width; ++l) {
                    const std::size_t e = base + l;
                    if (hex.alive[e] == 0) {
                        for (int k = 0; k < 8; ++k) slot_force[8 * e + k].setZero();
                    } else if (two_point && hex.thickness_axis[e] != kNoThicknessAxis) {
                        twoPointHexahedron(mesh, part, material, pc, e, dt_strain, slot_force, acc);
                    } else if (may_switch && hex.full_slot[e] >= 0) {
                        fullyIntegratedHexahedron(mesh, part, material, pc, e, dt_strain, slot_force, acc);
                    } else {
                        live[l] = true;
                        if (first_live < 0) first_live = l;
                    }
                }
                if (first_live < 0) continue;
                std::size_t elem[kLanes];
                for (int l = 0; l < kLanes; ++l) elem[l] = base + (live[l] ? l : first_live);
                NodeValuesT<Lanes> x, v;
                for (int l = 0; l < kLanes; ++l) {
                    const auto& conn = hex.nodes[elem[l]];
                    for (int n = 0; n < 8; ++n) {
                        const Vec3& xn = nodes.x[conn[n]];
                        const Vec3& vn = nodes.v[conn[n]];
                        for (int i = 0; i < 3; ++i) {
                            x[i][n][l] = xn[i];
                            v[i][n][l] = vn[i];
                        }
                    }
                }
                // Forces at x(n); the rate of the interval at x(n-1/2) = x(n) - dt/2 v(n-1/2).
                const HexGradientsT<Lanes> g = hexGradients(x);
                Lanes mid_det;
                const auto L = midStepGradient(velocityGradient(v, g), dt_strain, mid_det);
                for (int l = 0; l < kLanes; ++l) {
                    if (!live[l] || (g.volume[l] > 0.0 && mid_det[l] > 0.0)) continue;
                    const Index e = static_cast<Index>(elem[l]);
                    if (!acc.inverted || e < acc.inverted_element) {
                        acc.inverted = true;
                        acc.inverted_element = e;
                    }
                    for (int k = 0; k < 8; ++k) slot_force[8 * e + k].setZero();
                    live[l] = false;
                }
                const std::array<Lanes, 6> d = {L[0][0], L[1][1], L[2][2], 0.5 * (L[0][1] + L[1][0]),
                                                0.5 * (L[1][2] + L[2][1]), 0.5 * (L[2][0] + L[0][2])};
                const std::array<Lanes, 3> spin = {0.5 * (L[0][1] - L[1][0]), 0.5 * (L[1][2] - L[2][1]),
                                                   0.5 * (L[0][2] - L[2][0])};
                std::array<Lanes, 6> old_stress;
                for (int l = 0; l < kLanes; ++l)
                    for (int k = 0; k < 6; ++k) old_stress[k][l] = hex.stress[elem[l]][k];
                const auto rotation = hughesWingetRotation(spin, dt_strain);
                const std::array<Lanes, 6> rotated = rotateSymmetric(rotation, old_stress);
                const Lanes length = g.volume / largestFaceArea(x);
                // The material, lane by lane.
                std::array<Lanes, 6> s;
                for (int l = 0; l < kLanes; ++l) {
                    if (!live[l]) {
                        for (int k = 0; k < 6; ++k) s[k][l] = 0.0;
                        continue;
                    }
                    const std::size_t e = elem[l];
                    materials::SolidPoint p;
                    p.dt = dt_strain;
                    for (int k = 0; k < 6; ++k) {
                        p.stress[k] = rotated[k][l];
                        p.strain_increment[k] = d[k][l] * dt_strain;
                    }
                    p.characteristic_length = length[l];
                    p.plastic_strain = hex.plastic_strain[e];
                    p.damage = hex.damage[e];
                    const std::size_t h0 = part.history_offset + (e - part.begin) * part.history_stride;
                    const std::span<double> history(hex.history.data() + h0, part.history_stride);
                    if constexpr (!materials::historyTensors<Material>().empty()) {
                        std::array<std::array<double, 3>, 3> q;
                        for (int i = 0; i < 3; ++i)
                            for (int j = 0; j < 3; ++j) q[i][j] = rotation[i][j][l];
                        rotateHistoryTensors<Material>(q, history);
                    }
                    material.update(p, history);
                    hex.stress[e] = p.stress;
                    hex.plastic_strain[e] = p.plastic_strain;
                    hex.damage[e] = p.damage;
                    if (p.erode && !hex.erode_flag[e]) {
                        hex.erode_flag[e] = 1;
                        ++acc.erosion_flags;
                    }
                    for (int k = 0; k < 6; ++k) s[k][l] = p.stress[k];
                }
                // Bulk viscosity (compression only) and the element's critical step.
                const Lanes trace = d[0] + d[1] + d[2];
                const auto compressing = trace < 0.0;
                Lanes q = 0.0, qs = set.bulk_linear * c;
                stdx::where(compressing, q) = rho * length * (set.bulk_quadratic * length * trace * trace - set.bulk_linear * c * trace);
                stdx::where(compressing, qs) = set.bulk_linear * c - set.bulk_quadratic * length * trace;
                Lanes dt_e = bulkViscousStep(length, c, qs);
                if (nearly_incompressible) dt_e = minOf(dt_e, volumetricModeStep(g, bulk_speed_sq));
                for (int l = 0; l < kLanes; ++l)
                    if (live[l] && dt_e[l] < acc.critical_dt) {
                        acc.critical_dt = dt_e[l];
                        acc.critical_element = static_cast<Index>(elem[l]);
                    }
                // Internal force on node I: -(sigma - q I) b_I.
                const Lanes sxx = s[0] - q, syy = s[1] - q, szz = s[2] - q;
                Lanes f[3][8];
                for (int n = 0; n < 8; ++n) {
                    const Lanes &bx = g.b[0][n], &by = g.b[1][n], &bz = g.b[2][n];
                    f[0][n] = -(sxx * bx + s[3] * by + s[5] * bz);
                    f[1][n] = -(s[3] * bx + syy * by + s[4] * bz);
                    f[2][n] = -(s[5] * bx + s[4] * by + szz * bz);
                }
                // Hourglass: rates q_ia = sum_I v_iI gamma_aI, forces f_iI -= sum_a Q_ia gamma_aI.
                Lanes hg_step_energy = 0.0;
                if (hg.coefficient > 0.0) {
                    Lanes area_scale = 0.0;
                    if (hg.form == HourglassForm::Viscous)
                        for (int l = 0; l < kLanes; ++l) area_scale[l] = live[l] ? twoThirdsPower(g.volume[l]) : 0.0;
                    std::array<Lanes, 12> stored;
                    for (int l = 0; l < kLanes; ++l)
                        for (int k = 0; k < 12; ++k) stored[k][l] = hex.hourglass[elem[l]][k];
                    hg_step_energy = dt_strain * hourglassForces(g, v, hc, dt_strain, kAllModes, area_scale, stored, f);
                    if (hg.form != HourglassForm::Viscous)
                        for (int l = 0; l < kLanes; ++l)
                            if (live[l])
                                for (int k = 0; k < 12; ++k) hex.hourglass[elem[l]][k] = stored[k][l];
                }
                // Work done on the element over the interval: the trapezoid of its nodal forces at n-1
                // (still in its slots) and n along x(n) - x(n-1) = v(n-1/2) dt. The same rule sums the
                // nodes' kinetic energy, so the ledger closes to the scheme's own accuracy; the
                // hourglass share is booked apart and the rest is internal (stress + bulk viscosity).
                NodeValuesT<Lanes> f_old;
                for (int l = 0; l < kLanes; ++l) {
                    const Vec3* out = slot_force.data() + 8 * elem[l];
                    for (int n = 0; n < 8; ++n)
                        for (int i = 0; i < 3; ++i) f_old[i][n][l] = out[n][i];
                }
                Lanes work = 0.0;
                for (int i = 0; i < 3; ++i)
                    for (int n = 0; n < 8; ++n) work -= (f_old[i][n] + f[i][n]) * v[i][n];
                const Lanes internal = (0.5 * dt_strain) * work - hg_step_energy;
                for (int l = 0; l < kLanes; ++l) {
                    if (!live[l]) continue;
                    const std::size_t e = elem[l];
                    Vec3* out = slot_force.data() + 8 * e;
                    for (int n = 0; n < 8; ++n) out[n] = Vec3(f[0][n][l], f[1][n][l], f[2][n][l]);
                    hex.internal_energy[e] += internal[l];
                    hex.hourglass_energy[e] += hg_step_energy[l];
                    if (may_switch && switches(e)) ++acc.full_switches;
                }
            }
            return acc;
        },
        [](ElementPassResult a, const ElementPassResult& b) {
            a.join(b);
            return a;
        });
    // In element order, so that the switch is the same on any thread count.
    if (result.full_switches > 0)
        for (Index e = part.begin; e != part.end; ++e)
            if (hex.alive[e] && !hex.erode_flag[e] && hex.full_slot[e] < 0 && switches(e))
                mesh.switchToFullIntegration(e);
    return result;
}

template ElementPassResult hexahedronForces<materials::ElasticIsotropic>(FeMesh&, const SolidPart&,
                                                                         const materials::ElasticIsotropic&, double,
                                                                         std::span<Vec3>);
template ElementPassResult hexahedronForces<materials::PlasticKinematicSolid>(FeMesh&, const SolidPart&,
                                                                              const materials::PlasticKinematicSolid&,
                                                                              double, std::span<Vec3>);
template ElementPassResult hexahedronForces<materials::CscmConcrete>(FeMesh&, const SolidPart&,
                                                                     const materials::CscmConcrete&, double,
                                                                     std::span<Vec3>);

}  // namespace rubble::fem
