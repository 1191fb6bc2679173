// The particle–particle contact network of the current state, for the fields (output.contact_network):
// the pairs in touch and their normal force, what force chains are drawn from.
#pragma once

#include "rubble/engine/scene.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace rubble::dem {

struct ContactNetwork {
    std::vector<std::array<std::uint32_t, 2>> pairs;  ///< particle slots (owner, other) of each pair in touch
    std::vector<double> normal_force;                 ///< |F_n| of each, N (0 where the no-tension clip holds it)
};

/// The pairs of the contact list whose spheres overlap, with the normal force the pair kernel gives
/// at the present positions and velocities (spring, dashpot and clip of Eq. 13-14, the dashpots'
/// memories read, not changed). Runs only when called (at snapshot time).
ContactNetwork contactNetwork(const Scene& scene);

}  // namespace rubble::dem
