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

}  // namespace sensorsim
