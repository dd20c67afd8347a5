// watertight.h — the watertight ray/triangle test, used only for the rays the record test
// cannot decide (tri_record.h), so it stays off the hot path.
//
// S. Woop, C. Benthin, I. Wald, "Watertight Ray/Triangle Intersection", Journal of Computer
// Graphics Techniques 2(1), 2013. The ray is turned into the +z axis by a translation and a
// shear; the 2-D edge functions U, V, W of the sheared triangle are then evaluated from the
// vertices alone, so a shared edge gives bit-identical values in both triangles (same float
// vertices, same ray, -ffp-contract=off: no fused operations that differ between call sites).
// An edge function that is exactly 0 in float is recomputed in double (the paper's fallback),
// where products of floats are exact. A ray through an edge or a vertex hits at least one of
// the triangles sharing it.
#pragma once

#include <cmath>

#include "ray.h"
#include "tri_record.h"
#include "vec.h"

namespace sensorsim {

/// Per-ray shear of the watertight test: kz is the dominant axis of d (ties to the lower axis).
struct RayShear {
    int kx, ky, kz;
    float sx, sy, sz;
};

inline RayShear make_shear(const Ray& ray) {
    const Vec3f d{ray.d[0], ray.d[1], ray.d[2]};
    RayShear s;
    s.kz = max_axis(d);
    s.kx = (s.kz + 1) % 3;
    s.ky = (s.kx + 1) % 3;
    s.sx = ray.d[s.kx] / ray.d[s.kz];
    s.sy = ray.d[s.ky] / ray.d[s.kz];
    s.sz = 1.0f / ray.d[s.kz];
    return s;
}

/// The sheared 2-D edge functions of the watertight test for triangle (a, b, c), and the
/// third coordinates, in the ray's frame.
struct ShearedTriangle {
    float U, V, W;     // edge functions: the weights of a, b, c (unnormalised)
    float az, bz, cz;  // sheared z: a point's distance along the ray
};

inline ShearedTriangle shear_triangle(Vec3f a, Vec3f b, Vec3f c, const Ray& ray, const RayShear& s) {
    const Vec3f o{ray.o[0], ray.o[1], ray.o[2]};
    const Vec3f A = a - o, B = b - o, C = c - o;
    const float ax = A[s.kx] - s.sx * A[s.kz], ay = A[s.ky] - s.sy * A[s.kz];
    const float bx = B[s.kx] - s.sx * B[s.kz], by = B[s.ky] - s.sy * B[s.kz];
    const float cx = C[s.kx] - s.sx * C[s.kz], cy = C[s.ky] - s.sy * C[s.kz];
    ShearedTriangle t;
    t.U = cx * by - cy * bx;
    t.V = ax * cy - ay * cx;
    t.W = bx * ay - by * ax;
    if (t.U == 0.0f || t.V == 0.0f || t.W == 0.0f) {
        // Products of two floats are exact in double; the difference is rounded once.
        t.U = static_cast<float>(static_cast<double>(cx) * by - static_cast<double>(cy) * bx);
        t.V = static_cast<float>(static_cast<double>(ax) * cy - static_cast<double>(ay) * cx);
        t.W = static_cast<float>(static_cast<double>(bx) * ay - static_cast<double>(by) * ax);
    }
    t.az = s.sz * A[s.kz];
    t.bz = s.sz * B[s.kz];
    t.cz = s.sz * C[s.kz];
    return t;
}

/// True when the ray's line meets the closed triangle: all edge functions of one sign (zero
/// counts as either) and a non-zero determinant. Says nothing about the distance.
inline bool sheared_inside(const ShearedTriangle& t) {
    if ((t.U < 0.0f || t.V < 0.0f || t.W < 0.0f) && (t.U > 0.0f || t.V > 0.0f || t.W > 0.0f)) return false;
    const float det = t.U + t.V + t.W;
    return det != 0.0f;  // false for NaN too
}

/// Watertight test of the triangle (a, b, c) in local float coordinates. Returns Hit (and
/// writes t, lam = weight of b, mu = weight of c) when the ray meets the closed triangle with
/// t_min <= t <= t_far; Miss otherwise, including a ray in the triangle's plane (det = 0) and
/// a NaN anywhere. Never returns Ambiguous. Winding does not matter (no culling).
/// Its distance T / det is poorly conditioned on slivers; the record kernel therefore asks only
/// sheared_inside() and keeps the record's own distance (see Scene::test_triangle).
inline Verdict intersect_watertight(Vec3f a, Vec3f b, Vec3f c, const Ray& ray, const RayShear& s, float t_far,
                                    float& t_out, float& lam_out, float& mu_out) {
    const ShearedTriangle q = shear_triangle(a, b, c, ray, s);
    if (!sheared_inside(q)) return Verdict::Miss;
    const float det = q.U + q.V + q.W;
    const float T = q.U * q.az + q.V * q.bz + q.W * q.cz;
    const float t = T / det;
    if (!(t >= ray.t_min && t <= t_far)) return Verdict::Miss;
    t_out = t;
    lam_out = q.V / det;
    mu_out = q.W / det;
    return Verdict::Hit;
}

/// The record kernel's fallback: the watertight test decides inside or outside, the record's
/// distance and barycentrics (already computed, within the accepted interval) are kept, the
/// barycentrics clamped onto the triangle. Returns Hit or Miss.
inline Verdict decide_ambiguous(Vec3f a, Vec3f b, Vec3f c, const Ray& ray, const RayShear& s, float& lam, float& mu) {
    if (!sheared_inside(shear_triangle(a, b, c, ray, s))) return Verdict::Miss;
    lam = lam > 0.0f ? lam : 0.0f;  // NaN-safe: a NaN becomes 0
    mu = mu > 0.0f ? mu : 0.0f;
    const float sum = lam + mu;
    if (sum > 1.0f) {
        lam = lam / sum;
        mu = mu / sum;
    }
    return Verdict::Hit;
}

}  // namespace sensorsim
