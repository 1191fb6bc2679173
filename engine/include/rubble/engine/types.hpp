// Basic numeric types shared by the engine (SI units throughout).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace rubble {
using Vec3 = Eigen::Vector3d;
using Index = std::uint32_t;  ///< storage slot or stable id of a particle, contact or wall primitive
}  // namespace rubble
