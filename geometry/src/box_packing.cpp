// Random sequential addition in a box with a uniform hash grid of cell d_max for overlap checks.
#include "rubble/geometry/box_packing.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

namespace rubble::geometry {

namespace {
/// Uniform double in [0, 1) from the top 53 bits: the same sequence on every platform.
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

double expectedSphereVolume(double d_min, double d_max) {
    if (d_max <= d_min) return M_PI / 6.0 * d_min * d_min * d_min;
    const double mean_d3 = (std::pow(d_max, 4) - std::pow(d_min, 4)) / (4.0 * (d_max - d_min));
    return M_PI / 6.0 * mean_d3;
}
}  // namespace

Eigen::Vector3d autoRegionSize(std::size_t count, double d_min, double d_max, double solid_fraction, double aspect) {
    const double volume = static_cast<double>(count) * expectedSphereVolume(d_min, d_max) / solid_fraction;
    const double width = std::cbrt(volume / aspect);
    return {width, width, aspect * width};
}

SpherePacking packBox(const BoxPackingSpec& spec) {
    std::mt19937_64 rng(spec.seed);
    const Eigen::Vector3d size = spec.hi - spec.lo;
    const double box_volume = size.prod();
    std::vector<double> diameters;
    if (spec.count > 0) {
        diameters.resize(spec.count);
        for (double& d : diameters) d = spec.d_min + (spec.d_max - spec.d_min) * unit(rng);
    } else {
        double volume = 0.0;
        while (volume < spec.solid_fraction * box_volume) {
            const double d = spec.d_min + (spec.d_max - spec.d_min) * unit(rng);
            diameters.push_back(d);
            volume += M_PI / 6.0 * d * d * d;
        }
        if (!diameters.empty()) diameters.pop_back();  // stay at or below the target
    }
    std::sort(diameters.begin(), diameters.end(), std::greater<>());

    const double cell = spec.d_max;
    const Eigen::Vector3i dims = (size / cell).array().ceil().cast<int>().max(1);
    std::vector<std::vector<std::uint32_t>> grid(static_cast<std::size_t>(dims.prod()));
    const auto cellIndex = [&](const Eigen::Vector3i& c) {
        return (static_cast<std::size_t>(c.z()) * dims.y() + c.y()) * dims.x() + c.x();
    };
    const auto cellOf = [&](const Eigen::Vector3d& x) {
        Eigen::Vector3i c = ((x - spec.lo) / cell).array().floor().cast<int>();
        return c.cwiseMax(0).cwiseMin(dims - Eigen::Vector3i::Ones()).eval();
    };

    SpherePacking out;
    out.centres.reserve(diameters.size());
    out.radii.reserve(diameters.size());
    double placed_volume = 0.0;
    for (std::size_t s = 0; s < diameters.size(); ++s) {
        const double r = 0.5 * diameters[s];
        const Eigen::Vector3d room = size - Eigen::Vector3d::Constant(2.0 * r);
        if ((room.array() < 0.0).any())
            throw std::runtime_error("a sphere of diameter " + std::to_string(diameters[s]) +
                                     " m does not fit in the particle region");
        bool placed = false;
        for (std::size_t attempt = 0; attempt < spec.attempts_per_sphere && !placed; ++attempt) {
            const Eigen::Vector3d x = spec.lo + Eigen::Vector3d::Constant(r) +
                                      Eigen::Vector3d(unit(rng) * room.x(), unit(rng) * room.y(), unit(rng) * room.z());
            const Eigen::Vector3i c = cellOf(x);
            bool free = true;
            for (int dz = -1; dz <= 1 && free; ++dz)
                for (int dy = -1; dy <= 1 && free; ++dy)
                    for (int dx = -1; dx <= 1 && free; ++dx) {
                        const Eigen::Vector3i q = c + Eigen::Vector3i(dx, dy, dz);
                        if ((q.array() < 0).any() || (q.array() >= dims.array()).any()) continue;
                        for (std::uint32_t k : grid[cellIndex(q)]) {
                            const double reach = r + out.radii[k];
                            if ((x - out.centres[k]).squaredNorm() < reach * reach) {
                                free = false;
                                break;
                            }
                        }
                    }
            if (!free) continue;
            grid[cellIndex(c)].push_back(static_cast<std::uint32_t>(out.centres.size()));
            out.centres.push_back(x);
            out.radii.push_back(r);
            placed_volume += 4.0 / 3.0 * M_PI * r * r * r;
            placed = true;
        }
        if (!placed) {
            std::ostringstream msg;
            msg << "could place only " << out.centres.size() << " of " << diameters.size()
                << " spheres (solid fraction " << placed_volume / box_volume
                << " reached): lower particles.solid_fraction or enlarge the region";
            throw std::runtime_error(msg.str());
        }
    }
    out.solid_fraction = placed_volume / box_volume;
    return out;
}

}  // namespace rubble::geometry
