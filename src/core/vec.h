// vec.h — the small fixed-size vector the core is written in.
#pragma once

#include <cmath>
#include <cstddef>

namespace sensorsim {

/// Three components of T; plain data, no invariants. Arithmetic is component-wise IEEE 754
/// (NaN propagates); nothing here is compiled with fast-math, so x != x still detects NaN.
template <typename T>
struct Vec3 {
    T x, y, z;

    constexpr T operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
    constexpr T& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }

    template <typename U>
    explicit constexpr operator Vec3<U>() const {
        return {static_cast<U>(x), static_cast<U>(y), static_cast<U>(z)};
    }
};

using Vec3f = Vec3<float>;
using Vec3d = Vec3<double>;

template <typename T> constexpr Vec3<T> operator+(Vec3<T> a, Vec3<T> b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <typename T> constexpr Vec3<T> operator-(Vec3<T> a, Vec3<T> b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <typename T> constexpr Vec3<T> operator*(Vec3<T> a, T s) { return {a.x * s, a.y * s, a.z * s}; }
template <typename T> constexpr T dot(Vec3<T> a, Vec3<T> b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <typename T> constexpr Vec3<T> cross(Vec3<T> a, Vec3<T> b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <typename T> inline Vec3<T> abs(Vec3<T> a) { return {std::abs(a.x), std::abs(a.y), std::abs(a.z)}; }
template <typename T> inline bool all_finite(Vec3<T> a) {
    return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

/// Index of the component of largest magnitude; ties go to the lower index (deterministic).
template <typename T> inline int max_axis(Vec3<T> a) {
    const T ax = std::abs(a.x), ay = std::abs(a.y), az = std::abs(a.z);
    if (ax >= ay && ax >= az) return 0;
    return ay >= az ? 1 : 2;
}

}  // namespace sensorsim
