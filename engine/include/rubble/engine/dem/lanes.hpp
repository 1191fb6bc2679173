// Lane arithmetic for the contact kernels: one code path, written over a real type T that is either
// double (one contact: walls) or a SIMD vector of doubles (one contact per lane: particle pairs).
// Branches are selects, so a lane computes exactly what the scalar path computes for its contact.
#pragma once

#include "rubble/engine/types.hpp"

#include <cmath>
#include <cstdint>
#include <experimental/simd>
#if defined(__AVX2__)
#include <immintrin.h>
#endif

namespace rubble::dem {

namespace stdx = std::experimental;
using Lane = stdx::native_simd<double>;  ///< 8 doubles with AVX-512, 4 with AVX2, 2 with SSE2
using LaneMask = Lane::mask_type;
inline constexpr int kLanes = static_cast<int>(Lane::size());

template <class T>
using MaskOf = decltype(T() < T());

inline double select(bool m, double a, double b) { return m ? a : b; }
inline Lane select(const LaneMask& m, const Lane& a, const Lane& b) {
    Lane r = b;
    stdx::where(m, r) = a;
    return r;
}
inline double sqrtOf(double x) { return std::sqrt(x); }
inline Lane sqrtOf(const Lane& x) { return stdx::sqrt(x); }
inline double absOf(double x) { return std::abs(x); }
inline Lane absOf(const Lane& x) { return stdx::abs(x); }
inline double minOf(double a, double b) { return a < b ? a : b; }
inline Lane minOf(const Lane& a, const Lane& b) { return stdx::min(a, b); }
inline double maxOf(double a, double b) { return a > b ? a : b; }
inline Lane maxOf(const Lane& a, const Lane& b) { return stdx::max(a, b); }

/// A 3-vector over T (Eigen does not vectorise across contacts).
template <class T>
struct V3 {
    T x, y, z;
};
template <class T>
V3<T> operator+(const V3<T>& a, const V3<T>& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class T>
V3<T> operator-(const V3<T>& a, const V3<T>& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class T>
V3<T> operator*(const T& s, const V3<T>& a) { return {s * a.x, s * a.y, s * a.z}; }
template <class T>
T dot(const V3<T>& a, const V3<T>& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class T>
V3<T> cross(const V3<T>& a, const V3<T>& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T, class M>
V3<T> select(const M& m, const V3<T>& a, const V3<T>& b) {
    return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}

inline V3<double> v3(const Vec3& v) { return {v[0], v[1], v[2]}; }
inline Vec3 toVec3(const V3<double>& v) { return {v.x, v.y, v.z}; }

/// Per-lane offsets into an array of doubles, for gathers.
struct LaneOffsets {
    alignas(64) std::int32_t v[kLanes];
};

/// Lane l reads base[offset[l]]: one hardware gather with AVX2 (AVX-512 takes gatherTriples' rows).
inline Lane gatherLanes(const double* base, const LaneOffsets& offset) {
#if defined(__AVX2__) && !defined(__AVX512F__)
    if constexpr (kLanes == 4)
        return Lane(_mm256_mask_i32gather_pd(_mm256_setzero_pd(), base,
                                             _mm_load_si128(reinterpret_cast<const __m128i*>(offset.v)),
                                             _mm256_castsi256_pd(_mm256_set1_epi64x(-1)), 8));
#endif
    return Lane([&](auto l) { return base[offset.v[l]]; });
}

/// Lane l reads the 3-vector at base + offset[l] (an array of xyz triples): with AVX-512, eight row
/// loads and two 4x4 transposes, cheaper than three gathers.
inline V3<Lane> gatherTriples(const double* base, const LaneOffsets& offset) {
#if defined(__AVX512F__) && defined(__AVX512VL__)
    if constexpr (kLanes == 8) {
        __m256d row[8];  // x y z 0 (the masked fourth element is never read)
        for (int l = 0; l < 8; ++l) row[l] = _mm256_maskz_loadu_pd(0x7, base + offset.v[l]);
        __m256d x[2], y[2], z[2];
        for (int h = 0; h < 2; ++h) {
            const __m256d* r = row + 4 * h;
            const __m256d ab_even = _mm256_unpacklo_pd(r[0], r[1]), ab_odd = _mm256_unpackhi_pd(r[0], r[1]);
            const __m256d cd_even = _mm256_unpacklo_pd(r[2], r[3]), cd_odd = _mm256_unpackhi_pd(r[2], r[3]);
            x[h] = _mm256_permute2f128_pd(ab_even, cd_even, 0x20);
            y[h] = _mm256_permute2f128_pd(ab_odd, cd_odd, 0x20);
            z[h] = _mm256_permute2f128_pd(ab_even, cd_even, 0x31);
        }
        const auto join = [](__m256d lo, __m256d hi) {
            return Lane(_mm512_insertf64x4(_mm512_zextpd256_pd512(lo), hi, 1));
        };
        return {join(x[0], x[1]), join(y[0], y[1]), join(z[0], z[1])};
    }
#endif
    return {gatherLanes(base, offset), gatherLanes(base + 1, offset), gatherLanes(base + 2, offset)};
}

/// Sum of the lanes in lane order (a fixed order: deterministic).
inline double laneSum(double x) { return x; }
inline double laneSum(const Lane& x) {
    double s = 0.0;
    for (int l = 0; l < kLanes; ++l) s += x[l];
    return s;
}

}  // namespace rubble::dem
