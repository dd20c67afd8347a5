// record4.h — the record test of one ray against four consecutive records of a leaf (SSE2).
//
// Contract: lane j computes exactly the float operations of intersect_record (tri_record.h)
// for record j, in the same order and with no fused operations, so its t, lam, mu and its
// classification are bit-identical to the scalar test's. What this test cannot know is the
// closest hit found by the records before j in the same group: it tests every lane against
// the same t_far, and the caller re-checks t <= its current best lane by lane, in record order,
// which reproduces the scalar loop exactly (the scalar test's verdict depends on t_far only
// through that one comparison).
#pragma once

#if defined(__SSE2__)
#include <emmintrin.h>
#include <xmmintrin.h>

#include "float_error.h"
#include "ray.h"
#include "tri_record.h"

namespace sensorsim {

/// The ray, broadcast once per trace.
struct RayLanes {
    __m128 o[3], d[3], abs_o[3], abs_d[3];
    __m128 t_min;
};

inline RayLanes make_ray_lanes(const Ray& ray) {
    RayLanes r;
    for (int a = 0; a < 3; ++a) {
        r.o[a] = _mm_set1_ps(ray.o[a]);
        r.d[a] = _mm_set1_ps(ray.d[a]);
        r.abs_o[a] = _mm_set1_ps(ray.abs_o[a]);
        r.abs_d[a] = _mm_set1_ps(std::fabs(ray.d[a]));
    }
    r.t_min = _mm_set1_ps(ray.t_min);
    return r;
}

namespace detail {
inline __m128 abs_ps(__m128 x) { return _mm_andnot_ps(_mm_set1_ps(-0.0f), x); }
inline __m128 select3(__m128 m0, __m128 m1, __m128 m2, __m128 a0, __m128 a1, __m128 a2) {
    return _mm_or_ps(_mm_or_ps(_mm_and_ps(m0, a0), _mm_and_ps(m1, a1)), _mm_and_ps(m2, a2));
}
}  // namespace detail

/// Tests records r[0..3] (all four are read: the record array is padded) against one ray.
/// Lanes >= count are never reported. Writes the certain-hit lanes to *hit and the ambiguous
/// lanes (for the watertight fallback) to *ambiguous; t, lam, mu are valid in both.
inline void intersect_records4(const TriRecord* r, int count, const RayLanes& ray, __m128 t_far, __m128& t_out,
                               __m128& lam_out, __m128& mu_out, int& hit, int& ambiguous) {
    using detail::abs_ps;
    using detail::select3;
    const float* f = reinterpret_cast<const float*>(r);  // 12 floats a record, 16-byte aligned
    __m128 a0 = _mm_load_ps(f + 0), a1 = _mm_load_ps(f + 12), a2 = _mm_load_ps(f + 24), a3 = _mm_load_ps(f + 36);
    __m128 b0 = _mm_load_ps(f + 4), b1 = _mm_load_ps(f + 16), b2 = _mm_load_ps(f + 28), b3 = _mm_load_ps(f + 40);
    __m128 c0 = _mm_load_ps(f + 8), c1 = _mm_load_ps(f + 20), c2 = _mm_load_ps(f + 32), c3 = _mm_load_ps(f + 44);
    _MM_TRANSPOSE4_PS(a0, a1, a2, a3);  // n_u, n_v, n_d, k_flags
    _MM_TRANSPOSE4_PS(b0, b1, b2, b3);  // b_nu, b_nv, b_d, prim
    _MM_TRANSPOSE4_PS(c0, c1, c2, c3);  // c_nu, c_nv, c_d, geom
    const __m128 n_u = a0, n_v = a1, n_d = a2;
    const __m128i k = _mm_and_si128(_mm_castps_si128(a3), _mm_set1_epi32(3));
    const __m128 k0 = _mm_castsi128_ps(_mm_cmpeq_epi32(k, _mm_setzero_si128()));
    const __m128 k1 = _mm_castsi128_ps(_mm_cmpeq_epi32(k, _mm_set1_epi32(1)));
    const __m128 k2 = _mm_castsi128_ps(_mm_cmpeq_epi32(k, _mm_set1_epi32(2)));
    // The ray's components in each record's (k, u, v) frame: k -> (k + 1) mod 3 -> (k + 2) mod 3.
    const __m128 dk = select3(k0, k1, k2, ray.d[0], ray.d[1], ray.d[2]);
    const __m128 du = select3(k0, k1, k2, ray.d[1], ray.d[2], ray.d[0]);
    const __m128 dv = select3(k0, k1, k2, ray.d[2], ray.d[0], ray.d[1]);
    const __m128 ok = select3(k0, k1, k2, ray.o[0], ray.o[1], ray.o[2]);
    const __m128 ou = select3(k0, k1, k2, ray.o[1], ray.o[2], ray.o[0]);
    const __m128 ov = select3(k0, k1, k2, ray.o[2], ray.o[0], ray.o[1]);

    const __m128 den = _mm_add_ps(_mm_add_ps(dk, _mm_mul_ps(n_u, du)), _mm_mul_ps(n_v, dv));
    const __m128 num = _mm_sub_ps(_mm_sub_ps(_mm_sub_ps(n_d, ok), _mm_mul_ps(n_u, ou)), _mm_mul_ps(n_v, ov));
    const __m128 nd = _mm_div_ps(_mm_set1_ps(1.0f), den);
    const __m128 t = _mm_mul_ps(num, nd);
    const int lanes = (1 << count) - 1;
    const int in_range = lanes & _mm_movemask_ps(_mm_and_ps(_mm_cmpge_ps(t, ray.t_min), _mm_cmple_ps(t, t_far)));
    if (in_range == 0) {
        hit = ambiguous = 0;
        return;
    }
    const __m128 b_nu = b0, b_nv = b1, b_d = b2, c_nu = c0, c_nv = c1, c_d = c2;
    const __m128 hu = _mm_add_ps(ou, _mm_mul_ps(t, du));
    const __m128 hv = _mm_add_ps(ov, _mm_mul_ps(t, dv));
    const __m128 lam = _mm_add_ps(_mm_add_ps(_mm_mul_ps(hu, b_nu), _mm_mul_ps(hv, b_nv)), b_d);
    const __m128 mu = _mm_add_ps(_mm_add_ps(_mm_mul_ps(hu, c_nu), _mm_mul_ps(hv, c_nv)), c_d);
    const __m128 nu = _mm_sub_ps(_mm_sub_ps(_mm_set1_ps(1.0f), lam), mu);

    const __m128 g6 = _mm_set1_ps(gamma_f(6)), g4 = _mm_set1_ps(gamma_f(4));
    const __m128 abs_ok = select3(k0, k1, k2, ray.abs_o[0], ray.abs_o[1], ray.abs_o[2]);
    const __m128 abs_ou = select3(k0, k1, k2, ray.abs_o[1], ray.abs_o[2], ray.abs_o[0]);
    const __m128 abs_ov = select3(k0, k1, k2, ray.abs_o[2], ray.abs_o[0], ray.abs_o[1]);
    const __m128 at = abs_ps(t);
    const __m128 s_num = _mm_add_ps(_mm_add_ps(_mm_add_ps(abs_ps(n_d), abs_ok), _mm_mul_ps(abs_ps(n_u), abs_ou)),
                                    _mm_mul_ps(abs_ps(n_v), abs_ov));
    const __m128 s_den = _mm_add_ps(_mm_add_ps(abs_ps(dk), abs_ps(_mm_mul_ps(n_u, du))), abs_ps(_mm_mul_ps(n_v, dv)));
    const __m128 err_t = _mm_mul_ps(_mm_mul_ps(abs_ps(nd), g6), _mm_add_ps(s_num, _mm_mul_ps(at, s_den)));
    const __m128 adu = abs_ps(du), adv = abs_ps(dv);
    const __m128 su = _mm_add_ps(abs_ou, _mm_mul_ps(at, adu));
    const __m128 sv = _mm_add_ps(abs_ov, _mm_mul_ps(at, adv));
    const __m128 abnu = abs_ps(b_nu), abnv = abs_ps(b_nv), acnu = abs_ps(c_nu), acnv = abs_ps(c_nv);
    const __m128 err_lam = _mm_add_ps(
        _mm_add_ps(_mm_mul_ps(g6, _mm_add_ps(_mm_mul_ps(su, abnu), _mm_mul_ps(sv, abnv))), _mm_mul_ps(g4, abs_ps(b_d))),
        _mm_mul_ps(err_t, _mm_add_ps(_mm_mul_ps(adu, abnu), _mm_mul_ps(adv, abnv))));
    const __m128 err_mu = _mm_add_ps(
        _mm_add_ps(_mm_mul_ps(g6, _mm_add_ps(_mm_mul_ps(su, acnu), _mm_mul_ps(sv, acnv))), _mm_mul_ps(g4, abs_ps(c_d))),
        _mm_mul_ps(err_t, _mm_add_ps(_mm_mul_ps(adu, acnu), _mm_mul_ps(adv, acnv))));
    const __m128 two = _mm_set1_ps(2.0f);
    const __m128 e_lam = _mm_mul_ps(two, err_lam), e_mu = _mm_mul_ps(two, err_mu);
    constexpr float kNuTerm = 2.0f * gamma_f(2);
    const __m128 e_nu = _mm_add_ps(_mm_add_ps(e_lam, e_mu),
                                   _mm_mul_ps(_mm_set1_ps(kNuTerm),
                                              _mm_add_ps(_mm_add_ps(_mm_set1_ps(1.0f), abs_ps(lam)), abs_ps(mu))));
    const __m128 sign = _mm_set1_ps(-0.0f);
    const __m128 miss = _mm_or_ps(_mm_or_ps(_mm_cmplt_ps(lam, _mm_xor_ps(e_lam, sign)), _mm_cmplt_ps(mu, _mm_xor_ps(e_mu, sign))),
                                  _mm_cmplt_ps(nu, _mm_xor_ps(e_nu, sign)));
    const __m128 sure = _mm_and_ps(_mm_and_ps(_mm_cmpge_ps(lam, e_lam), _mm_cmpge_ps(mu, e_mu)), _mm_cmpge_ps(nu, e_nu));
    const int miss_mask = _mm_movemask_ps(miss), sure_mask = _mm_movemask_ps(sure);
    hit = in_range & sure_mask & ~miss_mask;
    ambiguous = in_range & ~sure_mask & ~miss_mask;
    t_out = t;
    lam_out = lam;
    mu_out = mu;
}

}  // namespace sensorsim
#else
namespace sensorsim {
struct RayLanes {};  // the scalar build tests records one by one
}  // namespace sensorsim
#endif  // __SSE2__
