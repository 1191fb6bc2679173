// Per material-pair contact parameters (what the DES rule of PAPER Eq. 16-17 mixes). Materials
// 0..P-1 are particle materials, P.. are walls; the table is symmetric.
#pragma once

#include "rubble/materials/des_contact_parameters.hpp"

#include <cstdint>
#include <vector>

namespace rubble {

class ContactTable {
public:
    explicit ContactTable(std::size_t materials = 1, ContactPairParameters defaults = {})
        : n_(materials), pairs_(materials * materials, defaults) {}
    std::size_t materials() const { return n_; }
    const ContactPairParameters& operator()(std::uint16_t a, std::uint16_t b) const { return pairs_[a * n_ + b]; }
    void set(std::uint16_t a, std::uint16_t b, const ContactPairParameters& p) {
        pairs_[a * n_ + b] = p;
        pairs_[b * n_ + a] = p;
    }
    /// Grows the table to `materials`, new pairs taking `defaults`.
    void resize(std::size_t materials, const ContactPairParameters& defaults);
    bool anyFriction() const;
    bool anyRollingFriction() const;

private:
    std::size_t n_;
    std::vector<ContactPairParameters> pairs_;
};

}  // namespace rubble
