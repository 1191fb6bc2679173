// *MAT_PLASTIC_KINEMATIC (LS-DYNA MAT_003) for one truss or beam fibre, physics.md §2: bilinear
// elastic-plastic with combined hardening (beta = 0 kinematic .. 1 isotropic), Cowper-Symonds rate
// factor on the yield stress (VP = 0), sigma_y = k(|eps_dot|) (sigma0 + beta E_p eps_p),
// E_p = E E_t / (E - E_t), 1-D radial return on xi = sigma_tr - alpha; erosion at eps_p >= FS.
#pragma once

#include "rubble/materials/cowper_symonds.hpp"
#include "rubble/materials/uniaxial_material.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rubble::materials {

/// MAT_003's fields (SI). Defaults: the paper's rebar (Table 3) with C = 40.4 /s, P = 5, beta = 0.
struct PlasticKinematicParameters {
    double density = 7850.0;          ///< RO
    double young = 200e9;             ///< E
    double poisson = 0.3;             ///< PR
    double yield_stress = 455.7e6;    ///< SIGY (sigma0)
    double tangent_modulus = 2000e6;  ///< ETAN (E_t)
    double beta = 0.0;                ///< BETA: 0 kinematic, 1 isotropic hardening
    CowperSymonds rate{40.4, 5.0};    ///< SRC, SRP (either 0: no rate effects)
    double failure_strain = 0.1;      ///< FS (0: no failure)

    /// E_p = E E_t / (E - E_t), the plastic (hardening) modulus.
    double plasticModulus() const { return young * tangent_modulus / (young - tangent_modulus); }

    /// Throws std::invalid_argument naming the field for rho <= 0, E <= 0, nu outside (-1, 0.5),
    /// sigma0 <= 0, E_t outside [0, E), beta outside [0, 1], C or P < 0, FS < 0.
    void check(const std::string& who = "plastic-kinematic material") const {
        if (!(density > 0.0)) throw std::invalid_argument(who + ": density must be > 0");
        if (!(young > 0.0)) throw std::invalid_argument(who + ": Young's modulus must be > 0");
        if (!(poisson > -1.0 && poisson < 0.5))
            throw std::invalid_argument(who + ": Poisson's ratio " + std::to_string(poisson) + " is outside (-1, 0.5)");
        if (!(yield_stress > 0.0)) throw std::invalid_argument(who + ": SIGY must be > 0");
        if (!(tangent_modulus >= 0.0 && tangent_modulus < young))
            throw std::invalid_argument(who + ": ETAN " + std::to_string(tangent_modulus) + " must lie in [0, E)");
        if (!(beta >= 0.0 && beta <= 1.0))
            throw std::invalid_argument(who + ": BETA " + std::to_string(beta) + " must lie in [0, 1]");
        rate.check(who);
        if (!(failure_strain >= 0.0)) throw std::invalid_argument(who + ": FS must be >= 0");
    }
};

/// The yield radius |xi| = sigma_y of MAT_003 at rate factor k and plastic strain eps_p.
inline double plasticKinematicYield(const PlasticKinematicParameters& m, double k, double plastic_strain) {
    return k * (m.yield_stress + m.beta * m.plasticModulus() * plastic_strain);
}

class PlasticKinematic {
public:
    static constexpr std::size_t kHistory = 1;  ///< back stress alpha

    /// Throws std::invalid_argument as PlasticKinematicParameters::check.
    explicit PlasticKinematic(const PlasticKinematicParameters& parameters = {}) : m_(parameters) {
        m_.check();
        hardening_ = m_.plasticModulus();
    }

    /// history[0] = back stress alpha. The rate is |d_eps| / dt (dt = 0: no rate effect), the
    /// factor explicit (from this step's rate). The return is consistent with the scaled isotropic
    /// part: dgamma = phi / (E + (1 - beta) E_p + k beta E_p) (= phi / (E + E_p) at k = 1), so the
    /// stress lands on the yield surface.
    void update(UniaxialPoint& p, std::span<double> history) const {
        double& alpha = history[0];
        const double trial = p.stress + m_.young * p.strain_increment;
        const double xi = trial - alpha;
        // k >= 1, so a trial inside the static yield radius is elastic at any rate (no pow needed).
        const bool inside_static = std::abs(xi) <= plasticKinematicYield(m_, 1.0, p.plastic_strain);
        const double rate = p.dt > 0.0 ? std::abs(p.strain_increment) / p.dt : 0.0;
        const double k = inside_static ? 1.0 : m_.rate.factor(rate);
        const double phi = std::abs(xi) - plasticKinematicYield(m_, k, p.plastic_strain);
        if (phi <= 0.0) {
            p.stress = trial;
        } else {
            const double kinematic = (1.0 - m_.beta) * hardening_;
            const double dgamma = phi / (m_.young + kinematic + k * m_.beta * hardening_);
            const double sign = xi > 0.0 ? 1.0 : -1.0;
            p.stress = trial - m_.young * dgamma * sign;
            alpha += kinematic * dgamma * sign;
            p.plastic_strain += dgamma;
        }
        if (m_.failure_strain > 0.0 && p.plastic_strain >= m_.failure_strain) p.erode = true;
    }

    const PlasticKinematicParameters& parameters() const { return m_; }
    double density() const { return m_.density; }
    double young() const { return m_.young; }
    double poisson() const { return m_.poisson; }
    double shear() const { return m_.young / (2.0 * (1.0 + m_.poisson)); }
    double yieldStress() const { return m_.yield_stress; }
    double tangentModulus() const { return m_.tangent_modulus; }
    double plasticModulus() const { return hardening_; }  ///< E_p = E E_t / (E - E_t)
    double beta() const { return m_.beta; }
    double failureStrain() const { return m_.failure_strain; }
    double rateFactor(double rate) const { return m_.rate.factor(rate); }
    bool canErode() const { return m_.failure_strain > 0.0; }

private:
    PlasticKinematicParameters m_;
    double hardening_ = 0.0;
};

static_assert(UniaxialMaterial<PlasticKinematic>);

}  // namespace rubble::materials
