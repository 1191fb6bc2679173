// Unit-cube point sets: mt19937_64 (its output sequence is fixed by the C++ standard, so a seed
// gives the same points everywhere) and Boost's Sobol engine.
#include "rubble/sampling/unit_cube.hpp"

#include <boost/random/sobol.hpp>

#include <bit>
#include <numeric>
#include <random>
#include <stdexcept>
#include <vector>

namespace rubble::sampling {

namespace {

/// (k + 1/2) 2^-53 for the top 53 bits k of a 64-bit word: in (0, 1), never 0 or 1.
double openUnit(std::uint64_t bits) { return (static_cast<double>(bits >> 11) + 0.5) * 0x1.0p-53; }

/// Uniform integer in [0, bound) by the multiply-shift map (bias below 2^-64 * bound).
std::uint64_t below(std::mt19937_64& rng, std::uint64_t bound) {
    return static_cast<std::uint64_t>((static_cast<unsigned __int128>(rng()) * bound) >> 64);
}

void checkShape(Eigen::Index n, int dimensions) {
    if (n < 1 || dimensions < 1) throw std::invalid_argument("point set needs n >= 1 and at least one dimension");
}

/// Matousek's linear scramble of one coordinate: y = L x (over GF(2), bits from the most significant,
/// L lower-triangular with unit diagonal) xor a random shift.
struct LinearScramble {
    std::uint64_t row[64];  // row[i]: bit i of the result (bit 63 = most significant) = parity(row[i] & x)
    std::uint64_t shift;
    explicit LinearScramble(std::mt19937_64& rng) {
        for (int i = 0; i < 64; ++i) {
            const int from_top = 63 - i;                       // this row's position counted from the top
            const std::uint64_t above = from_top == 0 ? 0 : ~std::uint64_t{0} << (64 - from_top);  // more significant bits
            row[i] = (rng() & above) | (std::uint64_t{1} << i);
        }
        shift = rng();
    }
    std::uint64_t operator()(std::uint64_t x) const {
        std::uint64_t y = 0;
        for (int i = 0; i < 64; ++i) y |= static_cast<std::uint64_t>(std::popcount(row[i] & x) & 1) << i;
        return y ^ shift;
    }
};

}  // namespace

PointMatrix monteCarloPoints(Eigen::Index n, int dimensions, std::uint64_t seed) {
    checkShape(n, dimensions);
    std::mt19937_64 rng(seed);
    PointMatrix u(n, dimensions);
    for (Eigen::Index q = 0; q < n; ++q)
        for (int j = 0; j < dimensions; ++j) u(q, j) = openUnit(rng());
    return u;
}

PointMatrix latinHypercubePoints(Eigen::Index n, int dimensions, std::uint64_t seed, LhsVariant variant) {
    checkShape(n, dimensions);
    std::mt19937_64 rng(seed);
    PointMatrix u(n, dimensions);
    std::vector<Eigen::Index> strata(static_cast<std::size_t>(n));
    for (int j = 0; j < dimensions; ++j) {
        std::iota(strata.begin(), strata.end(), Eigen::Index{0});
        for (std::size_t i = strata.size() - 1; i > 0; --i) std::swap(strata[i], strata[below(rng, i + 1)]);
        for (Eigen::Index q = 0; q < n; ++q) {
            const double xi = variant == LhsVariant::centred ? 0.5 : openUnit(rng());
            u(q, j) = (static_cast<double>(strata[static_cast<std::size_t>(q)]) + xi) / static_cast<double>(n);
        }
    }
    return u;
}

PointMatrix sobolPoints(Eigen::Index n, int dimensions, const SobolOptions& options) {
    checkShape(n, dimensions);
    if (!options.scramble) return sobolRange(options.skip + 1, n, dimensions);
    boost::random::sobol engine(static_cast<std::size_t>(dimensions));
    engine.seed(options.skip);
    std::mt19937_64 rng(options.seed);
    std::vector<LinearScramble> scrambles;
    for (int j = 0; j < dimensions; ++j) scrambles.emplace_back(rng);
    PointMatrix u(n, dimensions);
    for (Eigen::Index q = 0; q < n; ++q)
        for (int j = 0; j < dimensions; ++j) u(q, j) = openUnit(scrambles[static_cast<std::size_t>(j)](engine()));
    return u;
}

PointMatrix sobolRange(std::uint64_t first, Eigen::Index n, int dimensions) {
    checkShape(n, dimensions);
    if (first < 1) throw std::invalid_argument("Sobol integration points start at index 1 (the origin is skipped)");
    boost::random::sobol engine(static_cast<std::size_t>(dimensions));
    engine.seed(first - 1);  // Boost: after seed(k) the next point is index k + 1
    PointMatrix u(n, dimensions);
    for (Eigen::Index q = 0; q < n; ++q)
        for (int j = 0; j < dimensions; ++j) u(q, j) = std::ldexp(static_cast<double>(engine()), -64);
    return u;
}

}  // namespace rubble::sampling
