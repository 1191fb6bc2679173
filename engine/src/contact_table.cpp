// ContactTable: growth and feature queries (which contact-law terms a scene needs).
#include "rubble/engine/contact_table.hpp"

#include <algorithm>
#include <cmath>

namespace rubble {

void ContactTable::resize(std::size_t materials, const ContactPairParameters& defaults) {
    std::vector<ContactPairParameters> grown(materials * materials, defaults);
    for (std::size_t a = 0; a < std::min(n_, materials); ++a)
        for (std::size_t b = 0; b < std::min(n_, materials); ++b) grown[a * materials + b] = pairs_[a * n_ + b];
    n_ = materials;
    pairs_.swap(grown);
    derive();
}

void ContactTable::set(std::uint16_t a, std::uint16_t b, const ContactPairParameters& p) {
    pairs_[a * n_ + b] = p;
    pairs_[b * n_ + a] = p;
    derive();
}

void ContactTable::derive() {
    laws_.resize(pairs_.size());
    for (std::size_t k = 0; k < pairs_.size(); ++k) {
        const ContactPairParameters& p = pairs_[k];
        laws_[k] = {p.kn_absolute,         p.norm_k,     p.shear_k,          2.0 * p.damping_normal,
                    2.0 * p.damping_tangential * std::sqrt(p.shear_k), p.friction, p.rolling_friction, p.clip_tension};
    }
}

bool ContactTable::anyFriction() const {
    return std::any_of(pairs_.begin(), pairs_.end(), [](const auto& p) { return p.friction > 0.0; });
}

bool ContactTable::anyRollingFriction() const {
    return std::any_of(pairs_.begin(), pairs_.end(), [](const auto& p) { return p.rolling_friction > 0.0; });
}

}  // namespace rubble
