// ray.h — a ray in the scene's local float32 frame, set up once per cast.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

namespace sensorsim {

/// A ray prepared for traversal. Invariants (established by make_ray, relied on everywhere):
/// o and d finite; d of unit length (computed in double, rounded once); no component of o or
/// d is -0.0 (canonicalised to +0.0, so that +0 and -0 rays give identical results);
/// inv[i] = 1 / d[i], or +inf where d[i] == 0; 0 <= t_min <= t_max <= FLT_MAX (so a parallel
/// ray's t = +-inf or NaN can never be accepted).
struct Ray {
    float o[3];
    float d[3];
    float inv[3];
    float abs_o[3];  ///< |o|, for the error bounds of the record test
    float t_min;     ///< the caller's interval in unit-direction units, widened (see make_ray)
    float t_max;
    // The same ray in double, for the distance a hit is reported at (report_distance):
    double od[3];           ///< origin in the local frame, before rounding
    double dd[3];           ///< unit direction, before rounding
    double length;          ///< |d| of the caller's direction
    double t_lo, t_hi;      ///< the caller's interval, in the caller's units, exact
};

/// The largest float <= x and the smallest float >= x (x finite and >= 0, or +inf).
inline float float_down(double x) {
    float f = static_cast<float>(x);
    if (static_cast<double>(f) > x) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
    return f;
}
inline float float_up(double x) {
    float f = static_cast<float>(x);
    if (static_cast<double>(f) < x) f = std::nextafter(f, std::numeric_limits<float>::infinity());
    return f;
}

/// Builds a Ray from a caller's ray given in double in the local frame (origin already minus
/// the anchor). Returns false — the ray misses everything — when o or d has a NaN or infinity,
/// d has zero length, or the interval is empty after scaling to unit direction.
/// ray.length receives |d|: a hit at unit-direction distance s is at s / |d| in the caller's units.
inline bool make_ray(const double o[3], const double d[3], double t_min, double t_max, Ray& ray) {
    for (int i = 0; i < 3; ++i)
        if (!std::isfinite(o[i]) || !std::isfinite(d[i])) return false;
    // Scale by the largest component first so that the squared norm can neither overflow
    // nor underflow (directions of 1e-200 or 1e200 are legal).
    // (Comparisons, not std::fmax/fmin: those are library calls without fast-math, and every
    // value here is finite or +inf, where the two agree.)
    const double a0 = std::fabs(d[0]), a1 = std::fabs(d[1]), a2 = std::fabs(d[2]);
    const double m01 = a0 > a1 ? a0 : a1;
    const double m = m01 > a2 ? m01 : a2;
    if (!(m > 0.0)) return false;
    // (Reciprocals, then products: two divisions a ray instead of six; the unit vector is
    // rounded to float below, far coarser than the double rounding this changes.)
    const double inv_m = 1.0 / m;
    const double s0 = d[0] * inv_m, s1 = d[1] * inv_m, s2 = d[2] * inv_m;
    const double n = std::sqrt(s0 * s0 + s1 * s1 + s2 * s2);
    const double len = m * n;  // |d|; may overflow to inf only for |d| > 1.8e308, i.e. never here
    const double inv_n = 1.0 / n;
    const double unit[3] = {s0 * inv_n, s1 * inv_n, s2 * inv_n};
    for (int i = 0; i < 3; ++i) {
        ray.o[i] = static_cast<float>(o[i]) + 0.0f;  // + 0.0f turns -0.0 into +0.0
        ray.d[i] = static_cast<float>(unit[i]) + 0.0f;
        ray.inv[i] = ray.d[i] == 0.0f ? std::numeric_limits<float>::infinity() : 1.0f / ray.d[i];
        ray.abs_o[i] = std::fabs(ray.o[i]);
        if (!std::isfinite(ray.o[i])) return false;  // a local origin beyond float range
    }
    // The traversal's float interval is the caller's, in unit-direction units, widened by
    // 2^-18 (many float steps: more than the float distance's own error) so that it never
    // rejects a hit the exact test accepts; the exact test is report_distance's, on the
    // distance as it will be reported. t_max is capped at FLT_MAX in the caller's units, so a
    // reported distance is always a finite float32 (a hit beyond that is a miss).
    constexpr double kFar = std::numeric_limits<float>::max();
    constexpr double kWiden = 1.0 / 262144.0;  // 2^-18
    const double t_hi = t_max < kFar ? t_max : kFar;  // a NaN t_max gives kFar, as fmin would
    const double lo = t_min * len * (1.0 - kWiden), hi = t_hi * len * (1.0 + kWiden);
    if (!(t_min <= t_hi)) return false;
    ray.t_min = float_down(lo);
    const float t_up = float_up(hi);
    ray.t_max = t_up < std::numeric_limits<float>::max() ? t_up : std::numeric_limits<float>::max();
    for (int i = 0; i < 3; ++i) {
        ray.od[i] = o[i];
        ray.dd[i] = unit[i];
    }
    ray.length = len;
    ray.t_lo = t_min;
    ray.t_hi = t_hi;
    return true;
}

}  // namespace sensorsim
