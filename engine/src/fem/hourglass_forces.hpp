// Hourglass forces of the one-point hexahedron (physics.md §4.2): the FB viscous and stiffness forms
// (Flanagan & Belytschko 1981) and the physical stiffness of Belytschko & Bindeman (1993) in the
// element's co-rotational frame, on every mode or on the modes a second integration point leaves.
#pragma once

#include "rubble/engine/fem/fe_mesh.hpp"
#include "rubble/engine/fem/hex8_kinematics.hpp"

#include <array>

namespace rubble::fem {

/// Physical hourglass stiffness (see HourglassForm::Physical): the rates are taken to the frame of
/// the element's axes (a1, a2 orthonormalised), the stored generalized forces advance there with
/// the continuum stiffness of each mode, and come back to global components.
template <class T>
void physicalHourglass(const HexGradientsT<T>& g, double coefficient, double young, double shear, double dt,
                       const T (&rate)[3][4], std::array<T, 12>& stored, T (&force)[3][4], T& work) {
    using detail::cross;
    using detail::dot;
    T len[3];
    for (int d = 0; d < 3; ++d) len[d] = 2.0 * sqrtOf(dot(g.axes[d], g.axes[d]));
    std::array<T, 3> e[3];
    const T inv0 = 2.0 / len[0];
    for (int i = 0; i < 3; ++i) e[0][i] = g.axes[0][i] * inv0;
    const T along = dot(g.axes[1], e[0]);
    for (int i = 0; i < 3; ++i) e[1][i] = g.axes[1][i] - along * e[0][i];
    const T inv1 = 1.0 / sqrtOf(dot(e[1], e[1]));
    for (int i = 0; i < 3; ++i) e[1][i] *= inv1;
    e[2] = cross(e[0], e[1]);
    // Natural directions of modes xi eta, eta zeta, zeta xi.
    constexpr int pair[3][2] = {{0, 1}, {1, 2}, {2, 0}};
    work = 0.0;
    for (int j = 0; j < 3; ++j) {
        for (int a = 0; a < 4; ++a) {
            T k;
            if (a < 3) {
                const int m = pair[a][0], n = pair[a][1];
                if (j == m || j == n) {
                    const int o = j == m ? n : m, w = 3 - m - n;
                    k = (4.0 / 3.0 * young) * len[w] * len[o] / len[j];
                } else {
                    k = (4.0 / 3.0 * shear) * len[j] * (len[m] * len[m] + len[n] * len[n]) / (len[m] * len[n]);
                }
            } else {
                const int p = (j + 1) % 3, q = (j + 2) % 3;
                k = (4.0 / 9.0) * g.volume * (young / (len[j] * len[j]) + shear / (len[p] * len[p]) + shear / (len[q] * len[q]));
            }
            const T local_rate = e[j][0] * rate[0][a] + e[j][1] * rate[1][a] + e[j][2] * rate[2][a];
            const T old = stored[4 * j + a];
            const T now = old + (coefficient * dt) * k * local_rate;
            stored[4 * j + a] = now;
            work += 0.5 * (old + now) * local_rate;
        }
    }
    for (int i = 0; i < 3; ++i)
        for (int a = 0; a < 4; ++a) force[i][a] = e[0][i] * stored[a] + e[1][i] * stored[4 + a] + e[2][i] * stored[8 + a];
}

/// The part's constants the hourglass forms read.
struct HourglassConstants {
    HourglassControl control;
    double rho = 0.0, c = 0.0, wave_modulus = 0.0, young = 0.0, shear = 0.0;
};

/// Modes a = 0..3 (xi eta, eta zeta, zeta xi, xi eta zeta) the hourglass control acts on.
using ModeMask = std::array<bool, 4>;
inline constexpr ModeMask kAllModes{true, true, true, true};

/// Hourglass forces of the part's form on the modes of `modes` (the rates of the others are taken
/// as zero), subtracted from f; `stored` holds the stiffness forms' forces Q_ia (updated), and
/// `area_scale` V^(2/3) for the viscous form. Returns the hourglass power sum Q_ia q_ia (the
/// stiffness forms at the interval's mean force).
template <class T>
T hourglassForces(const HexGradientsT<T>& g, const NodeValuesT<T>& v, const HourglassConstants& hc, double dt,
                  const ModeMask& modes, const T& area_scale, std::array<T, 12>& stored, T (&f)[3][8]) {
    const HourglassControl& hg = hc.control;
    const auto gamma = hourglassShapes(g);
    T rate[3][4];
    for (int i = 0; i < 3; ++i)
        for (int a = 0; a < 4; ++a) {
            T sum = 0.0;
            if (modes[a])
                for (int n = 0; n < 8; ++n) sum += v[i][n] * gamma[a][n];
            rate[i][a] = sum;
        }
    T force[3][4];
    T work = 0.0;
    if (hg.form == HourglassForm::Viscous) {
        const T ah = (hg.coefficient * hc.rho * hc.c * 0.25) * area_scale;
        for (int i = 0; i < 3; ++i)
            for (int a = 0; a < 4; ++a) {
                force[i][a] = ah * rate[i][a];
                work += force[i][a] * rate[i][a];
            }
    } else if (hg.form == HourglassForm::Physical) {
        physicalHourglass(g, hg.coefficient, hc.young, hc.shear, dt, rate, stored, force, work);
    } else {
        T bb = 0.0;
        for (int i = 0; i < 3; ++i)
            for (int n = 0; n < 8; ++n) bb += g.b[i][n] * g.b[i][n];
        const T inv_v = 1.0 / g.volume;
        const T k = (hg.coefficient * hc.wave_modulus * dt) * bb * inv_v;
        for (int i = 0; i < 3; ++i)
            for (int a = 0; a < 4; ++a) {
                const T old = stored[4 * i + a];
                const T now = old + k * rate[i][a];
                stored[4 * i + a] = now;
                force[i][a] = now;
                work += 0.5 * (old + now) * rate[i][a];
            }
    }
    for (int i = 0; i < 3; ++i)
        for (int n = 0; n < 8; ++n) {
            T sum = 0.0;
            for (int a = 0; a < 4; ++a) sum += force[i][a] * gamma[a][n];
            f[i][n] -= sum;
        }
    return work;
}

}  // namespace rubble::fem
