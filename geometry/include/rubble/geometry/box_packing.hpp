// Particle generation: a box filled by random sequential addition with non-overlapping spheres of
// diameters uniform in [d_min, d_max], to a count or a target solid fraction; deterministic per seed.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

namespace rubble::geometry {

struct BoxPackingSpec {
    Eigen::Vector3d lo = Eigen::Vector3d::Zero();
    Eigen::Vector3d hi = Eigen::Vector3d::Ones();
    std::size_t count = 0;          ///< spheres to place; 0 = fill to solid_fraction
    double d_min = 0.01, d_max = 0.02;
    double solid_fraction = 0.3;    ///< used when count == 0
    std::uint64_t seed = 1;
    std::size_t attempts_per_sphere = 2000;
};

struct SpherePacking {
    std::vector<Eigen::Vector3d> centres;
    std::vector<double> radii;
    double solid_fraction = 0.0;    ///< sphere volume / box volume, achieved
};

/// Places the spheres (largest first). Throws std::runtime_error naming the achieved solid
/// fraction when a sphere finds no free place.
SpherePacking packBox(const BoxPackingSpec& spec);

/// Box of square footprint and height aspect * width whose volume holds `count` spheres of
/// diameters uniform in [d_min, d_max] at the solid fraction (expected sphere volume).
Eigen::Vector3d autoRegionSize(std::size_t count, double d_min, double d_max, double solid_fraction, double aspect);

}  // namespace rubble::geometry
