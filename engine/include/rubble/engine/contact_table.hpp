// Per material-pair contact parameters (what the DES rule of PAPER Eq. 16-17 mixes). Materials
// 0..P-1 are particle materials, P.. are walls; the table is symmetric.
#pragma once

#include "rubble/materials/des_contact_parameters.hpp"

#include <cstdint>
#include <vector>

namespace rubble {

/// The constants of one material pair in the form the contact kernels use them (derived once):
/// c_n = cn_factor sqrt(m* k_n), c_t = ct_factor sqrt(m* k_n).
struct PairLaw {
    double kn_absolute, norm_k, shear_k;
    double cn_factor;   ///< 2 eta_n
    double ct_factor;   ///< 2 eta_t sqrt(ShearK)
    double friction, rolling_friction;
    bool clip_tension;
};

class ContactTable {
public:
    explicit ContactTable(std::size_t materials = 1, ContactPairParameters defaults = {})
        : n_(materials), pairs_(materials * materials, defaults) {
        derive();
    }
    std::size_t materials() const { return n_; }
    const ContactPairParameters& operator()(std::uint16_t a, std::uint16_t b) const { return pairs_[a * n_ + b]; }
    const PairLaw& law(std::uint16_t a, std::uint16_t b) const { return laws_[a * n_ + b]; }
    void set(std::uint16_t a, std::uint16_t b, const ContactPairParameters& p);
    /// Grows the table to `materials`, new pairs taking `defaults`.
    void resize(std::size_t materials, const ContactPairParameters& defaults);
    bool anyFriction() const;
    bool anyRollingFriction() const;

private:
    std::size_t n_;
    std::vector<ContactPairParameters> pairs_;
    std::vector<PairLaw> laws_;
    void derive();
};

}  // namespace rubble
