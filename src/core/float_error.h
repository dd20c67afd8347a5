// float_error.h — the vocabulary of floating-point error bounds (after pbrt-v4, "Managing
// Rounding Error", and Higham, "Accuracy and Stability of Numerical Algorithms", §3.1).
#pragma once

#include <limits>

/// The hot loop's small helpers are forced inline: the traversal is instantiated for five
/// kernels, and GCC's unit-growth limits otherwise leave the node test and the leaf test as
/// calls, re-broadcasting the ray's lanes at every node.
#if defined(__GNUC__)
#define SENSORSIM_INLINE inline __attribute__((always_inline))
#else
#define SENSORSIM_INLINE inline
#endif

namespace sensorsim {

/// Unit roundoff of float32 round-to-nearest: half a unit in the last place of 1, 2^-24.
constexpr float kFloatUnitRoundoff = std::numeric_limits<float>::epsilon() * 0.5f;

/// gamma(n) = n u / (1 - n u): bounds the relative error of n successive float32 roundings
/// (|fl(...) - exact| <= gamma(n) |exact| for a sum of products evaluated left to right).
constexpr float gamma_f(int n) {
    return (static_cast<float>(n) * kFloatUnitRoundoff) / (1.0f - static_cast<float>(n) * kFloatUnitRoundoff);
}

}  // namespace sensorsim
