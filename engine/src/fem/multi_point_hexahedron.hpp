// Hexahedra with several integration points, one by one (physics.md §4.3): each point p has its
// gradient G_p, weight w_p (sum w_p = V) and its own stress and material state; forces
// f_iI = -sum_p w_p (sigma_p - q I)_ij G_pjI, bulk viscosity on the weighted mean of tr D and the
// critical step as ELFORM 1, hourglass control on the modes the points leave. Two layouts:
// - two points through the thickness of a thin member, at xi_t = -+1/sqrt(3) on its thickness axis
//   t, w_p = V/2, G_p = dN/dx(p) - (dN/dx(-) + dN/dx(+))/2 + b/V (shifted so that their mean is the
//   uniform FB gradient: a linear field stays exact); they resolve the modes whose natural pair
//   contains t, hourglass control acts on the other two; the element goes when both points fail.
// - eight points, 2x2x2 Gauss (LS-DYNA ELFORM 2), w_p = det J(p), G_p = dN/dx(p): every mode is
//   resolved, no hourglass control; the element goes when the failed points hold half its volume.
//   An element switches to it when its damage reaches the part's full_integration_damage
//   (switchToFullIntegration).
#pragma once

#include "rubble/engine/fem/fe_timestep.hpp"
#include "rubble/engine/fem/fem_passes.hpp"
#include "rubble/engine/fem/hex8_kinematics.hpp"
#include "rubble/materials/solid_material.hpp"
#include "history_rotation.hpp"
#include "hourglass_forces.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <vector>

namespace rubble::fem {

/// Shape-function gradients dN_I/dx at natural point `c` of the element with nodes `x`; `det`
/// receives det J there.
inline NodeValues pointGradients(const NodeValues& x, const std::array<double, 3>& c, double& det) {
    double dn[3][8];
    for (int n = 0; n < 8; ++n)
        for (int d = 0; d < 3; ++d) {
            double p = 0.125 * kSign[d][n];
            for (int e = 0; e < 3; ++e)
                if (e != d) p *= 1.0 + kSign[e][n] * c[e];
            dn[d][n] = p;
        }
    double j[3][3];  // J_ij = dx_i / dxi_j
    for (int i = 0; i < 3; ++i)
        for (int d = 0; d < 3; ++d) {
            double s = 0.0;
            for (int n = 0; n < 8; ++n) s += x[i][n] * dn[d][n];
            j[i][d] = s;
        }
    det = j[0][0] * (j[1][1] * j[2][2] - j[1][2] * j[2][1]) - j[0][1] * (j[1][0] * j[2][2] - j[1][2] * j[2][0]) +
          j[0][2] * (j[1][0] * j[2][1] - j[1][1] * j[2][0]);
    double inv[3][3];  // (J^-1)_di
    inv[0][0] = (j[1][1] * j[2][2] - j[1][2] * j[2][1]) / det;
    inv[0][1] = (j[0][2] * j[2][1] - j[0][1] * j[2][2]) / det;
    inv[0][2] = (j[0][1] * j[1][2] - j[0][2] * j[1][1]) / det;
    inv[1][0] = (j[1][2] * j[2][0] - j[1][0] * j[2][2]) / det;
    inv[1][1] = (j[0][0] * j[2][2] - j[0][2] * j[2][0]) / det;
    inv[1][2] = (j[0][2] * j[1][0] - j[0][0] * j[1][2]) / det;
    inv[2][0] = (j[1][0] * j[2][1] - j[1][1] * j[2][0]) / det;
    inv[2][1] = (j[0][1] * j[2][0] - j[0][0] * j[2][1]) / det;
    inv[2][2] = (j[0][0] * j[1][1] - j[0][1] * j[1][0]) / det;
    NodeValues grad;
    for (int i = 0; i < 3; ++i)
        for (int n = 0; n < 8; ++n) grad[i][n] = inv[0][i] * dn[0][n] + inv[1][i] * dn[1][n] + inv[2][i] * dn[2][n];
    return grad;
}

/// The part's constants the element pass reads.
struct SolidPassConstants {
    HourglassConstants hourglass;
    double bulk_speed_sq = 0.0;
    bool nearly_incompressible = false;
    double lambda = 0.0, mu = 0.0;  ///< elastic Lame constants
};

/// The state of one integration point in the Hexahedra arrays.
struct PointState {
    materials::SymTensor& stress;
    double& plastic_strain;
    double& damage;
    std::uint8_t& failed;
    std::span<double> history;
};

/// The point layout of one element: gradients, weights, the modes left to hourglass control and
/// the share of the volume whose points must fail before the element erodes.
template <int N>
struct PointLayout {
    std::array<NodeValues, N> grad;
    std::array<double, N> weight;
    ModeMask hourglass_modes;
    double erode_share = 1.0;
    double wave_speed = 0.0;  ///< c of the critical step L_e / (Q + sqrt(Q^2 + c^2))
};

/// omega^2 of the element's highest elastic mode under its lumped mass m per node, by power
/// iteration on K = sum_p w_p G_p^T D G_p (D isotropic: lambda, mu) from `mode` (updated: the
/// iteration's vector, normalised): one iteration from the last vector, or 60 from a fixed vector
/// with every component when `mode` is all zero (the element has just switched). The Rayleigh
/// quotient is returned, a lower bound that the warm start keeps converged as the element deforms
/// a step at a time.
template <int N>
double highestModeSquared(const PointLayout<N>& layout, double lambda, double mu, double m, std::array<double, 24>& mode) {
    double norm = 0.0;
    for (double c : mode) norm += c * c;
    int iterations = 1;
    if (!(norm > 0.0)) {
        for (int k = 0; k < 24; ++k) mode[k] = 1.0 + 0.37 * k - 0.011 * k * k;
        norm = 0.0;
        for (double c : mode) norm += c * c;
        iterations = 60;
    }
    double rayleigh = 0.0;
    for (int it = 0; it < iterations; ++it) {
        std::array<double, 24> y{};
        for (int p = 0; p < N; ++p) {
            double grad_u[3][3] = {};
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j)
                    for (int n = 0; n < 8; ++n) grad_u[i][j] += mode[3 * n + i] * layout.grad[p][j][n];
            const double tr = grad_u[0][0] + grad_u[1][1] + grad_u[2][2];
            double sigma[3][3];
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) sigma[i][j] = mu * (grad_u[i][j] + grad_u[j][i]) + (i == j ? lambda * tr : 0.0);
            for (int n = 0; n < 8; ++n)
                for (int i = 0; i < 3; ++i)
                    for (int j = 0; j < 3; ++j) y[3 * n + i] += layout.weight[p] * sigma[i][j] * layout.grad[p][j][n];
        }
        double xy = 0.0, yy = 0.0;
        for (int k = 0; k < 24; ++k) {
            xy += mode[k] * y[k];
            yy += y[k] * y[k];
        }
        rayleigh = xy / (norm * m);
        if (!(yy > 0.0)) break;
        const double inv = 1.0 / std::sqrt(yy);
        for (int k = 0; k < 24; ++k) mode[k] = y[k] * inv;
        norm = 1.0;
    }
    return rayleigh;
}

/// Element `e` with the point layout `layout` over the interval dt; `point(p)` gives point p's
/// PointState. State, forces into its slots, energies, its critical step and erosion into `acc`;
/// an element inverted at a point gets zero forces and sets acc.inverted.
template <class Material, int N, class PointOf>
void multiPointHexahedron(FeMesh& mesh, const Material& material, const SolidPassConstants& pc,
                          std::size_t e, double dt, const NodeValues& v, const HexGradients& g, double length,
                          const PointLayout<N>& layout, PointOf&& point, std::span<Vec3> slot_force, ElementPassResult& acc) {
    Hexahedra& hex = mesh.hexahedra;
    const FeSettings& set = mesh.settings;
    const HourglassConstants& hc = pc.hourglass;
    Vec3* out = slot_force.data() + 8 * e;
    // Each point's stress update over the interval (its rate at the mid-step geometry).
    std::array<materials::SymTensor, N> s;
    double trace = 0.0, failed_share = 0.0;
    materials::SymTensor mean_stress{};
    double mean_plastic = 0.0, mean_damage = 0.0;
    for (int p = 0; p < N; ++p) {
        const double share = layout.weight[p] / g.volume;
        std::array<std::array<double, 3>, 3> l;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                double sum = 0.0;
                for (int n = 0; n < 8; ++n) sum += v[i][n] * layout.grad[p][j][n];
                l[i][j] = sum;
            }
        double mid_det = 1.0;
        l = midStepGradient(l, dt, mid_det);
        if (!(g.volume > 0.0 && layout.weight[p] > 0.0 && mid_det > 0.0)) {
            if (!acc.inverted || e < acc.inverted_element) {
                acc.inverted = true;
                acc.inverted_element = static_cast<Index>(e);
            }
            for (int k = 0; k < 8; ++k) out[k].setZero();
            return;
        }
        const std::array<double, 6> d = {l[0][0], l[1][1], l[2][2], 0.5 * (l[0][1] + l[1][0]), 0.5 * (l[1][2] + l[2][1]),
                                         0.5 * (l[2][0] + l[0][2])};
        const std::array<double, 3> spin = {0.5 * (l[0][1] - l[1][0]), 0.5 * (l[1][2] - l[2][1]), 0.5 * (l[0][2] - l[2][0])};
        trace += share * (d[0] + d[1] + d[2]);
        const auto rotation = hughesWingetRotation(spin, dt);
        PointState state = point(p);
        materials::SolidPoint sp;
        sp.dt = dt;
        sp.stress = rotateSymmetric(rotation, state.stress);
        for (int k = 0; k < 6; ++k) sp.strain_increment[k] = d[k] * dt;
        sp.characteristic_length = length;
        sp.plastic_strain = state.plastic_strain;
        sp.damage = state.damage;
        rotateHistoryTensors<Material>(rotation, state.history);
        material.update(sp, state.history);
        state.stress = sp.stress;
        state.plastic_strain = sp.plastic_strain;
        state.damage = sp.damage;
        if (sp.erode) state.failed = 1;
        if (state.failed) failed_share += share;
        s[p] = sp.stress;
        for (int k = 0; k < 6; ++k) mean_stress[k] += share * sp.stress[k];
        mean_plastic += share * sp.plastic_strain;
        mean_damage += share * sp.damage;
    }
    hex.stress[e] = mean_stress;
    hex.plastic_strain[e] = mean_plastic;
    hex.damage[e] = mean_damage;
    if (failed_share >= layout.erode_share * (1.0 - 1e-12) && !hex.erode_flag[e]) {
        hex.erode_flag[e] = 1;
        ++acc.erosion_flags;
    }
    // Bulk viscosity (compression only) and the critical step, as ELFORM 1.
    double q = 0.0, qs = set.bulk_linear * hc.c;
    if (trace < 0.0) {
        q = hc.rho * length * (set.bulk_quadratic * length * trace * trace - set.bulk_linear * hc.c * trace);
        qs = set.bulk_linear * hc.c - set.bulk_quadratic * length * trace;
    }
    double dt_e = bulkViscousStep(length, layout.wave_speed, qs);
    if (pc.nearly_incompressible) dt_e = std::min(dt_e, volumetricModeStep(g, pc.bulk_speed_sq));
    if (dt_e < acc.critical_dt) {
        acc.critical_dt = dt_e;
        acc.critical_element = static_cast<Index>(e);
    }
    // f_iI = -sum_p w_p (sigma_p - q I)_ij G_pjI.
    double f[3][8] = {};
    for (int p = 0; p < N; ++p) {
        const materials::SymTensor& sp = s[p];
        const double sxx = sp[0] - q, syy = sp[1] - q, szz = sp[2] - q, w = layout.weight[p];
        for (int n = 0; n < 8; ++n) {
            const double bx = layout.grad[p][0][n], by = layout.grad[p][1][n], bz = layout.grad[p][2][n];
            f[0][n] -= w * (sxx * bx + sp[3] * by + sp[5] * bz);
            f[1][n] -= w * (sp[3] * bx + syy * by + sp[4] * bz);
            f[2][n] -= w * (sp[5] * bx + sp[4] * by + szz * bz);
        }
    }
    double hg_step_energy = 0.0;
    const bool any_mode = std::find(layout.hourglass_modes.begin(), layout.hourglass_modes.end(), true) != layout.hourglass_modes.end();
    if (hc.control.coefficient > 0.0 && any_mode) {
        const double area_scale = hc.control.form == HourglassForm::Viscous ? twoThirdsPower(g.volume) : 0.0;
        std::array<double, 12> stored = hex.hourglass[e];
        hg_step_energy = dt * hourglassForces(g, v, hc, dt, layout.hourglass_modes, area_scale, stored, f);
        if (hc.control.form != HourglassForm::Viscous) hex.hourglass[e] = stored;
    }
    // Work over the interval: the trapezoid of the nodal forces at n-1 (in the slots) and n.
    double work = 0.0;
    for (int n = 0; n < 8; ++n)
        for (int i = 0; i < 3; ++i) work -= (out[n][i] + f[i][n]) * v[i][n];
    for (int n = 0; n < 8; ++n) out[n] = Vec3(f[0][n], f[1][n], f[2][n]);
    hex.internal_energy[e] += 0.5 * dt * work - hg_step_energy;
    hex.hourglass_energy[e] += hg_step_energy;
}

/// The element's node positions and velocities.
inline void elementNodes(const FeMesh& mesh, std::size_t e, NodeValues& x, NodeValues& v) {
    const auto& conn = mesh.hexahedra.nodes[e];
    for (int n = 0; n < 8; ++n)
        for (int i = 0; i < 3; ++i) {
            x[i][n] = mesh.nodes.x[conn[n]][i];
            v[i][n] = mesh.nodes.v[conn[n]][i];
        }
}

/// One element of the part with two points through its thickness (see the file comment).
template <class Material>
void twoPointHexahedron(FeMesh& mesh, const SolidPart& part, const Material& material, const SolidPassConstants& pc,
                        std::size_t e, double dt, std::span<Vec3> slot_force, ElementPassResult& acc) {
    Hexahedra& hex = mesh.hexahedra;
    const int t = hex.thickness_axis[e];
    NodeValues x, v;
    elementNodes(mesh, e, x, v);
    const HexGradients g = hexGradients(x);
    PointLayout<2> layout;
    for (int p = 0; p < 2; ++p) {
        std::array<double, 3> c{0.0, 0.0, 0.0};
        c[t] = (p == 0 ? -1.0 : 1.0) / std::sqrt(3.0);
        double det = 0.0;
        layout.grad[p] = pointGradients(x, c, det);
        layout.weight[p] = 0.5 * g.volume;
    }
    const double inv_v = 1.0 / g.volume;
    for (int i = 0; i < 3; ++i)
        for (int n = 0; n < 8; ++n) {
            const double shift = g.b[i][n] * inv_v - 0.5 * (layout.grad[0][i][n] + layout.grad[1][i][n]);
            layout.grad[0][i][n] += shift;
            layout.grad[1][i][n] += shift;
        }
    constexpr int pair[3][2] = {{0, 1}, {1, 2}, {2, 0}};
    layout.hourglass_modes = kAllModes;
    for (int a = 0; a < 3; ++a) layout.hourglass_modes[a] = pair[a][0] != t && pair[a][1] != t;
    layout.erode_share = 1.0;
    layout.wave_speed = pc.hourglass.c;
    const std::size_t h0 = part.history_offset + (e - part.begin) * part.history_stride;
    multiPointHexahedron(mesh, material, pc, e, dt, v, g, g.volume / largestFaceArea(x), layout,
                         [&](int p) {
                             const std::size_t ep = 2 * e + p;
                             std::vector<double>& store = p == 0 ? hex.history : hex.history_upper;
                             return PointState{hex.point_stress[ep], hex.point_plastic_strain[ep], hex.point_damage[ep],
                                               hex.point_eroded[ep], std::span<double>(store.data() + h0, part.history_stride)};
                         },
                         slot_force, acc);
}

/// One element of the part with eight points (see the file comment), after switchToFullIntegration.
template <class Material>
void fullyIntegratedHexahedron(FeMesh& mesh, const SolidPart& part, const Material& material, const SolidPassConstants& pc,
                               std::size_t e, double dt, std::span<Vec3> slot_force, ElementPassResult& acc) {
    Hexahedra& hex = mesh.hexahedra;
    NodeValues x, v;
    elementNodes(mesh, e, x, v);
    const HexGradients g = hexGradients(x);
    PointLayout<8> layout;
    const double a = 1.0 / std::sqrt(3.0);
    for (int p = 0; p < 8; ++p) {
        const std::array<double, 3> c{kSign[0][p] * a, kSign[1][p] * a, kSign[2][p] * a};
        layout.grad[p] = pointGradients(x, c, layout.weight[p]);
    }
    layout.hourglass_modes = {false, false, false, false};
    layout.erode_share = 0.5;
    const std::size_t k = static_cast<std::size_t>(hex.full_slot[e]);
    // The FB estimate L_e / c holds for one point only (a cube at eight points is stable to
    // 0.82 L_e / c, distorted ones below 0.7): the step takes c_e = L_e omega_max / 2 of the
    // element's highest mode (60 iterations at the switch, then one a step, 2 % margin).
    const double omega_sq = highestModeSquared(layout, pc.lambda, pc.mu, 0.125 * pc.hourglass.rho * hex.volume0[e], hex.full_mode[k]);
    const double length = g.volume / largestFaceArea(x);
    layout.wave_speed = std::max(pc.hourglass.c, 0.5 * length * std::sqrt(1.02 * omega_sq));
    const std::size_t h0 = hex.full_history_offset[k];
    multiPointHexahedron(mesh, material, pc, e, dt, v, g, length, layout,
                         [&](int p) {
                             const std::size_t kp = 8 * k + p;
                             return PointState{hex.full_stress[kp], hex.full_plastic_strain[kp], hex.full_damage[kp],
                                               hex.full_failed[kp],
                                               std::span<double>(hex.full_history.data() + h0 + p * part.history_stride,
                                                                 part.history_stride)};
                         },
                         slot_force, acc);
}

}  // namespace rubble::fem
