// bounded_cosine.h — a cosine with a known error bound, for decisions that hold whatever its
// last bits are.
//
// The measurement model's Box-Muller transform uses libm's cos (it is what NumPy's float64 cos
// calls, and the reference's bits depend on it). Where a LiDAR's range is then rounded to its
// range resolution, the reported range only depends on which multiple of the resolution is
// nearest, and that can be decided with this cheaper cosine when the decision is clear by more
// than its error; measure.cpp falls back to libm's cos otherwise (see its bound).
//
// Method: Cody-Waite reduction by pi/2 (pio2_hi has 33 significant bits, so k * pio2_hi is exact
// for the k <= 4 of a in [0, 2 pi)), then the Taylor series of cos and sin on |r| <= pi/4 + 1e-9,
// truncated where the next term is below 1e-18. The rounding of the reduction and of Horner's
// evaluation leaves an error of a few 1e-16; kBoundedCosineError, the error callers must allow,
// is set more than three orders of magnitude above that, and tests/test_measure_native.py
// checks it against libm's cos on random and near-multiple-of-pi/2 angles.
#pragma once

#include <cmath>
#include <cstddef>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace sensorsim {

/// What |bounded_cosine(a) - cos(a)| may be for a in [0, 2 pi] (cos the exact cosine).
constexpr double kBoundedCosineError = 1e-12;

/// cos(a) within kBoundedCosineError for a in [0, 2 pi]; NaN for NaN. Outside that range the
/// reduction is not exact: callers pass Box-Muller angles, u * 2 pi with u in [0, 1).
inline double bounded_cosine(double a) {
    if (std::isnan(a)) return a;
    constexpr double kTwoOverPi = 0.63661977236758134308;
    constexpr double kPio2Hi = 1.57079632673412561417;   // pi/2 to 33 bits (fdlibm's pio2_1)
    constexpr double kPio2Lo = 6.07710050650619224932e-11;  // pi/2 - kPio2Hi (fdlibm's pio2_1t)
    const double k = std::nearbyint(a * kTwoOverPi);
    const double r = (a - k * kPio2Hi) - k * kPio2Lo;
    const double r2 = r * r;
    // cos r = 1 - r^2/2! + r^4/4! - ... + r^16/16!; sin r = r - r^3/3! + ... + r^17/17!
    const double c = 1.0 + r2 * (-1.0 / 2 + r2 * (1.0 / 24 + r2 * (-1.0 / 720 + r2 * (1.0 / 40320 +
                     r2 * (-1.0 / 3628800 + r2 * (1.0 / 479001600 + r2 * (-1.0 / 87178291200.0 +
                     r2 * (1.0 / 20922789888000.0))))))));
    const double s = r * (1.0 + r2 * (-1.0 / 6 + r2 * (1.0 / 120 + r2 * (-1.0 / 5040 + r2 * (1.0 / 362880 +
                     r2 * (-1.0 / 39916800 + r2 * (1.0 / 6227020800.0 + r2 * (-1.0 / 1307674368000.0 +
                     r2 * (1.0 / 355687428096000.0)))))))));
    switch (static_cast<int>(k) & 3) {
        case 0: return c;
        case 1: return -s;
        case 2: return -c;
        default: return s;
    }
}

#if defined(__SSE2__)
/// bounded_cosine in both lanes: the same operations lane by lane, so the same values
/// (the quadrant's rounding by adding 1.5 * 2^52 is nearbyint's for these |a * 2/pi| < 2^51).
inline __m128d bounded_cosine_pd(__m128d a) {
    const __m128d shift = _mm_set1_pd(0x1.8p52);
    const __m128d k = _mm_sub_pd(_mm_add_pd(_mm_mul_pd(a, _mm_set1_pd(0.63661977236758134308)), shift), shift);
    const __m128d r = _mm_sub_pd(_mm_sub_pd(a, _mm_mul_pd(k, _mm_set1_pd(1.57079632673412561417))),
                                 _mm_mul_pd(k, _mm_set1_pd(6.07710050650619224932e-11)));
    const __m128d r2 = _mm_mul_pd(r, r);
    static constexpr double kCos[9] = {1.0 / 20922789888000.0, -1.0 / 87178291200.0, 1.0 / 479001600, -1.0 / 3628800,
                                       1.0 / 40320, -1.0 / 720, 1.0 / 24, -1.0 / 2, 1.0};
    static constexpr double kSin[9] = {1.0 / 355687428096000.0, -1.0 / 1307674368000.0, 1.0 / 6227020800.0,
                                       -1.0 / 39916800, 1.0 / 362880, -1.0 / 5040, 1.0 / 120, -1.0 / 6, 1.0};
    __m128d c = _mm_set1_pd(kCos[0]), s = _mm_set1_pd(kSin[0]);
    for (int i = 1; i < 9; ++i) {  // Horner, innermost term first, as the scalar nesting
        c = _mm_add_pd(_mm_set1_pd(kCos[i]), _mm_mul_pd(r2, c));
        s = _mm_add_pd(_mm_set1_pd(kSin[i]), _mm_mul_pd(r2, s));
    }
    s = _mm_mul_pd(r, s);
    const __m128d one = _mm_cmpeq_pd(k, _mm_set1_pd(1.0)), two = _mm_cmpeq_pd(k, _mm_set1_pd(2.0));
    const __m128d three = _mm_cmpeq_pd(k, _mm_set1_pd(3.0));
    const __m128d odd = _mm_or_pd(one, three), negative = _mm_or_pd(one, two);
    const __m128d value = _mm_or_pd(_mm_and_pd(odd, s), _mm_andnot_pd(odd, c));
    return _mm_xor_pd(value, _mm_and_pd(negative, _mm_set1_pd(-0.0)));
}
#endif

/// out[i] = bounded_cosine(a[i]) for i < n, two at a time where SSE2 is there (the values the
/// measurement uses, and the ones its test checks).
inline void bounded_cosines(const double* a, size_t n, double* out) {
    size_t i = 0;
#if defined(__SSE2__)
    for (; i + 2 <= n; i += 2) _mm_storeu_pd(out + i, bounded_cosine_pd(_mm_loadu_pd(a + i)));
#endif
    for (; i < n; ++i) out[i] = bounded_cosine(a[i]);
}

}  // namespace sensorsim
