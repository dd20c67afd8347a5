// kernel.h — the ray/triangle tests a scene can be built with, behind one switch.
//
// Each kernel's contract (what the numerics report measures, see README "Accuracy"):
//   Record          the anchored projection record with error-bounded edge tests and the
//                   watertight fallback for ambiguous rays: no leaks through shared edges or
//                   vertices; local float32 coordinates (the default).
//   RecordUnguarded the same anchored record, edges tested without bounds or fallback: rays
//                   through shared edges and vertices can slip through.
//   RecordAbsolute  Wald's original formulation: the record in world float32 coordinates (no
//                   anchor) and no guard: its error grows with the distance from the origin.
//   MollerTrumbore  T. Moller, B. Trumbore, "Fast, Minimum Storage Ray/Triangle Intersection",
//                   JGT 2(1), 1997, on the anchored float32 vertices; not watertight.
//   Watertight      Woop, Benthin, Wald 2013 (watertight.h) on every triangle, on the anchored
//                   float32 vertices: watertight, and slower than Record.
#pragma once

#include <cstdint>

#include "ray.h"
#include "tri_record.h"
#include "vec.h"

namespace sensorsim {

enum class Kernel : int { Record = 0, RecordUnguarded = 1, RecordAbsolute = 2, MollerTrumbore = 3, Watertight = 4 };

/// The record test without error bounds: inside when lambda, mu and nu are all >= 0.
inline Verdict intersect_record_unguarded(const TriRecord& r, const Ray& ray, float t_far, float& t_out, float& lam_out,
                                          float& mu_out) {
    const int k = static_cast<int>(r.k_flags & 3u), u = kNext[k + 1], v = kNext[k + 2];
    const float den = ray.d[k] + r.n_u * ray.d[u] + r.n_v * ray.d[v];
    const float num = r.n_d - ray.o[k] - r.n_u * ray.o[u] - r.n_v * ray.o[v];
    const float t = num * (1.0f / den);
    if (!(t >= ray.t_min && t <= t_far)) return Verdict::Miss;
    const float hu = ray.o[u] + t * ray.d[u];
    const float hv = ray.o[v] + t * ray.d[v];
    const float lam = hu * r.b_nu + hv * r.b_nv + r.b_d;
    const float mu = hu * r.c_nu + hv * r.c_nv + r.c_d;
    if (!(lam >= 0.0f && mu >= 0.0f && 1.0f - lam - mu >= 0.0f)) return Verdict::Miss;
    t_out = t;
    lam_out = lam;
    mu_out = mu;
    return Verdict::Hit;
}

/// Moller-Trumbore on float vertices; lam = weight of b, mu = weight of c. Closed edges
/// (>= 0 tests); det == 0 (a ray in the plane) and NaN miss.
inline Verdict intersect_moller_trumbore(Vec3f a, Vec3f b, Vec3f c, const Ray& ray, float t_far, float& t_out,
                                         float& lam_out, float& mu_out) {
    const Vec3f d{ray.d[0], ray.d[1], ray.d[2]};
    const Vec3f o{ray.o[0], ray.o[1], ray.o[2]};
    const Vec3f e1 = b - a, e2 = c - a;
    const Vec3f p = cross(d, e2);
    const float det = dot(e1, p);
    if (!(det != 0.0f)) return Verdict::Miss;
    const float inv = 1.0f / det;
    const Vec3f s = o - a;
    const float lam = dot(s, p) * inv;
    if (!(lam >= 0.0f && lam <= 1.0f)) return Verdict::Miss;
    const Vec3f q = cross(s, e1);
    const float mu = dot(d, q) * inv;
    if (!(mu >= 0.0f && lam + mu <= 1.0f)) return Verdict::Miss;
    const float t = dot(e2, q) * inv;
    if (!(t >= ray.t_min && t <= t_far)) return Verdict::Miss;
    t_out = t;
    lam_out = lam;
    mu_out = mu;
    return Verdict::Hit;
}

}  // namespace sensorsim
