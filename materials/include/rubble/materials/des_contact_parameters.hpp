// DES contact constants: LS-DYNA rule for stiffness (PAPER Eq. 16, Karajan et al. 2014) and
// viscous damping from a damping ratio (Eq. 17). c_n pairs with k_n and c_t with k_t (the paper's
// pairing of c_n with k_t is read as a typesetting slip).
#pragma once

#include <cmath>

namespace rubble {

/// What the contact rule mixes for one pair of materials (particle–particle or particle–wall).
struct ContactPairParameters {
    double norm_k = 0.01;              ///< NormK: scale on the harmonic mean of K r
    double shear_k = 2.0 / 7.0;        ///< ShearK: k_t / k_n
    double kn_absolute = 0.0;          ///< if > 0, k_n = kn_absolute [N/m] (LS-DYNA NormK < 0)
    double damping_normal = 0.0;       ///< eta_n, critical-damping ratio of the normal dashpot
    double damping_tangential = 0.0;   ///< eta_t, ratio of the tangential dashpot
    double friction = 0.0;             ///< Coulomb coefficient mu
    double rolling_friction = 0.0;     ///< mu_r: rolling moment = mu_r * F_n * R*
    bool clip_tension = true;          ///< F_n >= 0 (the dashpot never pulls); false = textbook linear law
};

/// Bulk modulus kappa = E / (3 (1 - 2 nu)) (Eq. 16).
inline double bulkModulus(double young, double poisson) {
    return young / (3.0 * (1.0 - 2.0 * poisson));
}

/// k_n of two spheres from their K r products (Eq. 16); kr_j = infinity gives the wall limit NormK K_i r_i.
inline double normalStiffness(const ContactPairParameters& p, double kr_i, double kr_j) {
    if (p.kn_absolute > 0.0) return p.kn_absolute;
    if (std::isinf(kr_j)) return p.norm_k * kr_i;
    return p.norm_k * (kr_i * kr_j) / (kr_i + kr_j);
}

/// Dashpot coefficient c = 2 eta sqrt(m* k) (Eq. 17).
inline double dashpotCoefficient(double eta, double reduced_mass, double stiffness) {
    return 2.0 * eta * std::sqrt(reduced_mass * stiffness);
}

/// Coefficient of restitution of the linear spring–dashpot, e = exp(-pi eta / sqrt(1 - eta^2)).
inline double restitutionCoefficient(double eta) {
    return std::exp(-M_PI * eta / std::sqrt(1.0 - eta * eta));
}

/// Critical central-difference step of a damped linear oscillator: (2/omega)(sqrt(1+eta^2) - eta).
inline double criticalStepOscillator(double reduced_mass, double stiffness, double eta) {
    return 2.0 * std::sqrt(reduced_mass / stiffness) * (std::sqrt(1.0 + eta * eta) - eta);
}

}  // namespace rubble
