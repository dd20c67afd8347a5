// tri_record.h — the precomputed triangle record and its projection test.
//
// After I. Wald, "Realtime Ray Tracing and Interactive Global Illumination", PhD thesis,
// Saarland University, 2004, §7.1 (the "projection" or "Wald" test), with two changes:
// the record is built relative to the scene anchor (local float coordinates), and every
// test carries a conservative error bound so that ambiguous rays can be re-decided by a
// watertight test (watertight.h) instead of slipping between neighbours.
//
// Derivation (exact arithmetic). Triangle A, B, C; N = (B - A) x (C - A); k = the axis of
// largest |N_k| (ties to the lower axis), u = (k + 1) mod 3, v = (k + 2) mod 3.
//   Plane: N . (P - A) = 0. Divide by N_k: P_k + n_u P_u + n_v P_v = n_d with
//     n_u = N_u / N_k, n_v = N_v / N_k, n_d = A_k + n_u A_u + n_v A_v.
//   Ray P = o + t d:  t = (n_d - o_k - n_u o_u - n_v o_v) / (d_k + n_u d_u + n_v d_v).
//   Barycentrics in the (u, v) projection (non-degenerate because |N_k| is the largest):
//     with c = B - A and b = C - A in (u, v), D = c_u b_v - c_v b_u  (= N_k),
//     lambda (weight of B, 0 on edge AC, 1 at B) = (b_v (P_u - A_u) - b_u (P_v - A_v)) / D
//        = P_u b_nu + P_v b_nv + b_d,  b_nu = b_v / D, b_nv = -b_u / D, b_d = (b_u A_v - b_v A_u) / D
//     mu (weight of C, 0 on edge AB, 1 at C) = (c_u (P_v - A_v) - c_v (P_u - A_u)) / D
//        = P_u c_nu + P_v c_nv + c_d,  c_nu = -c_v / D, c_nv = c_u / D, c_d = (c_v A_u - c_u A_v) / D
//   Check: at P = B, lambda = (b_v c_u - b_u c_v) / D = 1 and mu = 0; at P = C, mu = 1.
//   The hit is inside when lambda >= 0, mu >= 0 and nu = 1 - lambda - mu >= 0.
// The nine terms are computed in double from the float vertices (the same floats the
// watertight fallback sees) and each is rounded to float once.
//
// Contract of the test (intersect_record):
//   * a ray parallel to the plane gives 1/0 = +-inf and t = +-inf or NaN; the interval test
//     is written t >= t_min && t <= t_far with t_far <= FLT_MAX, so both are rejected;
//   * NaN anywhere rejects (every acceptance is a comparison that NaN fails);
//   * each of lambda, mu, nu comes with a bound on its rounding error (record rounding, the
//     error of t carried into the hit point, and the evaluation itself). A ray whose three
//     values all clear their bounds is a certain hit, one whose value falls below minus its
//     bound a certain miss; any other ray — one that passes within rounding error of an edge
//     or a vertex — is Ambiguous, and the caller decides inside or outside with the watertight
//     test, keeping this test's distance (the watertight test's own distance is poorly
//     conditioned on slivers). Two triangles sharing an edge can therefore never both reject
//     a ray through that edge.
#pragma once

#include <cmath>
#include <cstdint>

#include "float_error.h"
#include "ray.h"
#include "vec.h"

namespace sensorsim {

/// One triangle, 48 bytes, in leaf order in the scene (traversal reads it without indirection).
struct alignas(16) TriRecord {
    float n_u, n_v, n_d;   // 12 B  plane: P_k + n_u P_u + n_v P_v = n_d
    uint32_t k_flags;      //  4 B  bits 0-1: k; bit 2: N_k < 0 (the winding, for the normal)
    float b_nu, b_nv, b_d; // 12 B  lambda = P_u b_nu + P_v b_nv + b_d (weight of B)
    uint32_t prim;         //  4 B  global primitive id (index into the faces given)
    float c_nu, c_nv, c_d; // 12 B  mu = P_u c_nu + P_v c_nv + c_d (weight of C)
    uint32_t geom;         //  4 B  geometry id
};
static_assert(sizeof(TriRecord) == 48, "the triangle record is 48 bytes");

/// Why a triangle was left out at build time (never hit, never in the BVH).
enum class RecordStatus { Ok, NonFinite, ZeroArea };

/// Builds the record of triangle (a, b, c), given as the local float vertices promoted to
/// double. Returns NonFinite if a vertex has a NaN/inf, ZeroArea if N is exactly zero or a
/// term overflows float (a needle so thin its projection is singular in float).
inline RecordStatus make_record(Vec3d a, Vec3d b, Vec3d c, uint32_t prim, uint32_t geom, TriRecord& r) {
    if (!all_finite(a) || !all_finite(b) || !all_finite(c)) return RecordStatus::NonFinite;
    const Vec3d n = cross(b - a, c - a);
    if (n.x == 0.0 && n.y == 0.0 && n.z == 0.0) return RecordStatus::ZeroArea;
    const int k = max_axis(n), u = (k + 1) % 3, v = (k + 2) % 3;
    const double nk = n[k];
    const double cu = b[u] - a[u], cv = b[v] - a[v];  // c = B - A
    const double bu = c[u] - a[u], bv = c[v] - a[v];  // b = C - A
    const double det = cu * bv - cv * bu;              // = N_k up to rounding
    if (det == 0.0) return RecordStatus::ZeroArea;
    const double n_u = n[u] / nk, n_v = n[v] / nk;
    const double terms[9] = {
        n_u, n_v, a[k] + n_u * a[u] + n_v * a[v],
        bv / det, -bu / det, (bu * a[v] - bv * a[u]) / det,
        -cv / det, cu / det, (cv * a[u] - cu * a[v]) / det,
    };
    float f[9];
    for (int i = 0; i < 9; ++i) {
        f[i] = static_cast<float>(terms[i]);
        if (!std::isfinite(f[i])) return RecordStatus::ZeroArea;
    }
    r.n_u = f[0]; r.n_v = f[1]; r.n_d = f[2];
    r.b_nu = f[3]; r.b_nv = f[4]; r.b_d = f[5];
    r.c_nu = f[6]; r.c_nv = f[7]; r.c_d = f[8];
    r.k_flags = static_cast<uint32_t>(k) | (nk < 0.0 ? 4u : 0u);
    r.prim = prim;
    r.geom = geom;
    return RecordStatus::Ok;
}

enum class Verdict { Miss, Hit, Ambiguous };

constexpr int kNext[5] = {0, 1, 2, 0, 1};  // kNext[k + 1] = (k + 1) mod 3, kNext[k + 2] = (k + 2) mod 3

/// The projection test with its error bound (see the contract at the top of this file).
/// On Hit and on Ambiguous, t, lam (weight of B) and mu (weight of C) are written. t_far is the
/// far end of the accepted interval (the closest hit so far, inclusive: equal-distance ties are
/// resolved by the caller on primitive id). On Ambiguous the caller asks the watertight test
/// whether the ray is inside, and keeps this t (decide_ambiguous in watertight.h).
inline Verdict intersect_record(const TriRecord& r, const Ray& ray, float t_far, float& t_out, float& lam_out,
                                float& mu_out) {
    const int k = static_cast<int>(r.k_flags & 3u), u = kNext[k + 1], v = kNext[k + 2];
    const float den = ray.d[k] + r.n_u * ray.d[u] + r.n_v * ray.d[v];
    const float num = r.n_d - ray.o[k] - r.n_u * ray.o[u] - r.n_v * ray.o[v];
    const float nd = 1.0f / den;
    const float t = num * nd;
    if (!(t >= ray.t_min && t <= t_far)) return Verdict::Miss;
    const float hu = ray.o[u] + t * ray.d[u];
    const float hv = ray.o[v] + t * ray.d[v];
    const float lam = hu * r.b_nu + hv * r.b_nv + r.b_d;
    const float mu = hu * r.c_nu + hv * r.c_nv + r.c_d;
    const float nu = 1.0f - lam - mu;

    // Error bounds, first order in the unit roundoff, each gamma counting the roundings of the
    // expression it covers plus one for the rounding of the record terms from double.
    // t: numerator and denominator are 4- and 3-term sums of products.
    const float at = std::fabs(t);
    const float s_num = std::fabs(r.n_d) + ray.abs_o[k] + std::fabs(r.n_u) * ray.abs_o[u] + std::fabs(r.n_v) * ray.abs_o[v];
    const float s_den = std::fabs(ray.d[k]) + std::fabs(r.n_u * ray.d[u]) + std::fabs(r.n_v * ray.d[v]);
    const float err_t = std::fabs(nd) * gamma_f(6) * (s_num + at * s_den);
    // h = o + t d: its own rounding, plus the error of t carried along the ray.
    const float su = ray.abs_o[u] + at * std::fabs(ray.d[u]);
    const float sv = ray.abs_o[v] + at * std::fabs(ray.d[v]);
    const float du = std::fabs(ray.d[u]), dv = std::fabs(ray.d[v]);
    const float err_lam = gamma_f(6) * (su * std::fabs(r.b_nu) + sv * std::fabs(r.b_nv)) + gamma_f(4) * std::fabs(r.b_d) +
                          err_t * (du * std::fabs(r.b_nu) + dv * std::fabs(r.b_nv));
    const float err_mu = gamma_f(6) * (su * std::fabs(r.c_nu) + sv * std::fabs(r.c_nv)) + gamma_f(4) * std::fabs(r.c_d) +
                         err_t * (du * std::fabs(r.c_nu) + dv * std::fabs(r.c_nv));
    // Twice the first-order bound: covers the second-order terms and the rounding of the
    // bound's own evaluation with a wide margin.
    const float e_lam = 2.0f * err_lam, e_mu = 2.0f * err_mu;
    const float e_nu = e_lam + e_mu + 2.0f * gamma_f(2) * (1.0f + std::fabs(lam) + std::fabs(mu));

    if (lam < -e_lam || mu < -e_mu || nu < -e_nu) return Verdict::Miss;
    t_out = t;
    lam_out = lam;
    mu_out = mu;
    if (lam >= e_lam && mu >= e_mu && nu >= e_nu) return Verdict::Hit;
    return Verdict::Ambiguous;  // also reached when a bound is NaN or inf (a ray that grazes the plane)
}

/// The distance a record hit is reported at, in the caller's units, and whether it lies in
/// the caller's interval. The float test found the hit; its distance is recomputed here in
/// double from the record's plane and the ray before rounding (float32 distances carry a few
/// roundings: 0.17 mm at 1.7 km), then rounded once to the float32 the caller will see, and
/// that value is what the interval t_lo <= t <= t_hi (inclusive) is decided on — so casting
/// again with t_max = a reported t_hit finds the same hit, and a bound one float below it does
/// not. NaN (a ray parallel to the plane in double) fails.
inline bool report_distance(const TriRecord& r, const Ray& ray, double& t_user) {
    const int k = static_cast<int>(r.k_flags & 3u), u = kNext[k + 1], v = kNext[k + 2];
    const double n_u = r.n_u, n_v = r.n_v;
    const double den = ray.dd[k] + n_u * ray.dd[u] + n_v * ray.dd[v];
    const double num = static_cast<double>(r.n_d) - ray.od[k] - n_u * ray.od[u] - n_v * ray.od[v];
    t_user = static_cast<double>(static_cast<float>(num / den / ray.length));
    return t_user >= ray.t_lo && t_user <= ray.t_hi;
}

/// The same decision for a kernel that has only its float distance t (unit-direction units).
inline bool report_distance(float t, const Ray& ray, double& t_user) {
    t_user = static_cast<double>(static_cast<float>(static_cast<double>(t) / ray.length));
    return t_user >= ray.t_lo && t_user <= ray.t_hi;
}

/// Unit geometric normal (B - A) x (C - A) / |...| from a record (follows the winding).
inline Vec3f record_normal(const TriRecord& r) {
    // n = (1, n_u, n_v) on the axes (k, u, v), scaled by one reciprocal of its length
    const double n_u = r.n_u, n_v = r.n_v;
    const double s = ((r.k_flags & 4u) ? -1.0 : 1.0) / std::sqrt(1.0 + n_u * n_u + n_v * n_v);
    const float a = static_cast<float>(s), b = static_cast<float>(s * n_u), c = static_cast<float>(s * n_v);
    switch (r.k_flags & 3u) {
        case 0: return {a, b, c};  // u = y, v = z
        case 1: return {c, a, b};  // u = z, v = x
        default: return {b, c, a};  // u = x, v = y
    }
}

}  // namespace sensorsim
