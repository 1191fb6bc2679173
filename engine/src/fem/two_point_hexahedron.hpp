// A hexahedron with two integration points through the thickness of its member (physics.md §4.3):
// the points sit at xi_t = -+1/sqrt(3) on the element's thickness axis t (the centre in the other
// two), each with its own stress and material state, weight V/2. Their gradients are the
// isoparametric ones, G_p = dN/dx(p) - (dN/dx(-) + dN/dx(+))/2 + b/V, shifted so that their mean is
// the uniform FB gradient: a linear field is still exact (patch test) and the volume exact. The two
// points resolve the modes that bend the member through its thickness (the hourglass modes whose
// natural pair contains t); hourglass control acts on the other two. Forces
// f_iI = -(V/2) sum_p (sigma_p - q I)_ij G_pjI; bulk viscosity and the critical step as ELFORM 1.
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

namespace rubble::fem {

/// Shape-function gradients dN_I/dx at natural point `c` of the element with nodes `x`.
inline NodeValues pointGradients(const NodeValues& x, const std::array<double, 3>& c) {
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
    const double det = j[0][0] * (j[1][1] * j[2][2] - j[1][2] * j[2][1]) - j[0][1] * (j[1][0] * j[2][2] - j[1][2] * j[2][0]) +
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
};

/// One two-point element `e` of the part over the interval dt: state, forces into its slots,
/// energies, its critical step and erosion into `acc` (see the file comment).
template <class Material>
void twoPointHexahedron(FeMesh& mesh, const SolidPart& part, const Material& material, const SolidPassConstants& pc,
                        std::size_t e, double dt, std::span<Vec3> slot_force, ElementPassResult& acc) {
    Hexahedra& hex = mesh.hexahedra;
    const FeSettings& set = mesh.settings;
    const HourglassConstants& hc = pc.hourglass;
    const int t = hex.thickness_axis[e];
    NodeValues x, v;
    const auto& conn = hex.nodes[e];
    for (int n = 0; n < 8; ++n)
        for (int i = 0; i < 3; ++i) {
            x[i][n] = mesh.nodes.x[conn[n]][i];
            v[i][n] = mesh.nodes.v[conn[n]][i];
        }
    Vec3* out = slot_force.data() + 8 * e;
    const HexGradients g = hexGradients(x);
    std::array<NodeValues, 2> grad;
    for (int p = 0; p < 2; ++p) {
        std::array<double, 3> c{0.0, 0.0, 0.0};
        c[t] = (p == 0 ? -1.0 : 1.0) / std::sqrt(3.0);
        grad[p] = pointGradients(x, c);
    }
    const double inv_v = 1.0 / g.volume;
    for (int i = 0; i < 3; ++i)
        for (int n = 0; n < 8; ++n) {
            const double shift = g.b[i][n] * inv_v - 0.5 * (grad[0][i][n] + grad[1][i][n]);
            grad[0][i][n] += shift;
            grad[1][i][n] += shift;
        }
    // Each point's stress update over the interval (its rate at the mid-step geometry).
    const double length = g.volume / largestFaceArea(x);
    std::array<materials::SymTensor, 2> s;
    double trace = 0.0;
    bool flagged[2] = {false, false};
    for (int p = 0; p < 2; ++p) {
        std::array<std::array<double, 3>, 3> l;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                double sum = 0.0;
                for (int n = 0; n < 8; ++n) sum += v[i][n] * grad[p][j][n];
                l[i][j] = sum;
            }
        double mid_det = 1.0;
        l = midStepGradient(l, dt, mid_det);
        if (!(g.volume > 0.0 && mid_det > 0.0)) {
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
        trace += 0.5 * (d[0] + d[1] + d[2]);
        const auto rotation = hughesWingetRotation(spin, dt);
        const std::size_t ep = 2 * e + p;
        materials::SolidPoint point;
        point.dt = dt;
        point.stress = rotateSymmetric(rotation, hex.point_stress[ep]);
        for (int k = 0; k < 6; ++k) point.strain_increment[k] = d[k] * dt;
        point.characteristic_length = length;
        point.plastic_strain = hex.point_plastic_strain[ep];
        point.damage = hex.point_damage[ep];
        std::vector<double>& store = p == 0 ? hex.history : hex.history_upper;
        const std::size_t h0 = part.history_offset + (e - part.begin) * part.history_stride;
        const std::span<double> history(store.data() + h0, part.history_stride);
        rotateHistoryTensors<Material>(rotation, history);
        material.update(point, history);
        hex.point_stress[ep] = point.stress;
        hex.point_plastic_strain[ep] = point.plastic_strain;
        hex.point_damage[ep] = point.damage;
        if (point.erode) hex.point_eroded[ep] = 1;
        flagged[p] = hex.point_eroded[ep] != 0;
        s[p] = point.stress;
    }
    for (int k = 0; k < 6; ++k) hex.stress[e][k] = 0.5 * (s[0][k] + s[1][k]);
    hex.plastic_strain[e] = 0.5 * (hex.point_plastic_strain[2 * e] + hex.point_plastic_strain[2 * e + 1]);
    hex.damage[e] = 0.5 * (hex.point_damage[2 * e] + hex.point_damage[2 * e + 1]);
    if (flagged[0] && flagged[1] && !hex.erode_flag[e]) {  // the element goes when both points have failed
        hex.erode_flag[e] = 1;
        ++acc.erosion_flags;
    }
    // Bulk viscosity (compression only) and the critical step, as ELFORM 1.
    double q = 0.0, qs = set.bulk_linear * hc.c;
    if (trace < 0.0) {
        q = hc.rho * length * (set.bulk_quadratic * length * trace * trace - set.bulk_linear * hc.c * trace);
        qs = set.bulk_linear * hc.c - set.bulk_quadratic * length * trace;
    }
    double dt_e = bulkViscousStep(length, hc.c, qs);
    if (pc.nearly_incompressible) dt_e = std::min(dt_e, volumetricModeStep(g, pc.bulk_speed_sq));
    if (dt_e < acc.critical_dt) {
        acc.critical_dt = dt_e;
        acc.critical_element = static_cast<Index>(e);
    }
    // f_iI = -(V/2) sum_p (sigma_p - q I)_ij G_pjI.
    double f[3][8] = {};
    for (int p = 0; p < 2; ++p) {
        const materials::SymTensor& sp = s[p];
        const double sxx = sp[0] - q, syy = sp[1] - q, szz = sp[2] - q, w = 0.5 * g.volume;
        for (int n = 0; n < 8; ++n) {
            const double bx = grad[p][0][n], by = grad[p][1][n], bz = grad[p][2][n];
            f[0][n] -= w * (sxx * bx + sp[3] * by + sp[5] * bz);
            f[1][n] -= w * (sp[3] * bx + syy * by + sp[4] * bz);
            f[2][n] -= w * (sp[5] * bx + sp[4] * by + szz * bz);
        }
    }
    // Hourglass control on the two modes the points leave: the pair without t and xi eta zeta.
    double hg_step_energy = 0.0;
    if (hc.control.coefficient > 0.0) {
        constexpr int pair[3][2] = {{0, 1}, {1, 2}, {2, 0}};
        ModeMask modes = kAllModes;
        for (int a = 0; a < 3; ++a) modes[a] = pair[a][0] != t && pair[a][1] != t;
        const double area_scale = hc.control.form == HourglassForm::Viscous ? twoThirdsPower(g.volume) : 0.0;
        std::array<double, 12> stored = hex.hourglass[e];
        hg_step_energy = dt * hourglassForces(g, v, hc, dt, modes, area_scale, stored, f);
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

}  // namespace rubble::fem
