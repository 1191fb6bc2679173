// ContactTable: growth and feature queries (which contact-law terms a scene needs).
#include "rubble/engine/contact_table.hpp"

#include <algorithm>

namespace rubble {

void ContactTable::resize(std::size_t materials, const ContactPairParameters& defaults) {
    std::vector<ContactPairParameters> grown(materials * materials, defaults);
    for (std::size_t a = 0; a < std::min(n_, materials); ++a)
        for (std::size_t b = 0; b < std::min(n_, materials); ++b) grown[a * materials + b] = pairs_[a * n_ + b];
    n_ = materials;
    pairs_.swap(grown);
}

bool ContactTable::anyFriction() const {
    return std::any_of(pairs_.begin(), pairs_.end(), [](const auto& p) { return p.friction > 0.0; });
}

bool ContactTable::anyRollingFriction() const {
    return std::any_of(pairs_.begin(), pairs_.end(), [](const auto& p) { return p.rolling_friction > 0.0; });
}

}  // namespace rubble
