// record_lanes.h — the record test of tri_record.h in four SIMD lanes (SSE2), written once for
// both of its uses: one ray against four records (a leaf, record4.h) and four rays against one
// record (a packet, packet.h). The callers differ only in what they broadcast.
//
// Contract: lane j computes exactly the float operations of intersect_record, in the same
// order and with no fused operations, so its t, lam, mu and its classification are
// bit-identical to the scalar test's for the same ray and record.
#pragma once

#if defined(__SSE2__)
#include <emmintrin.h>

#include "float_error.h"

namespace sensorsim {

SENSORSIM_INLINE __m128 abs_ps(__m128 x) { return _mm_andnot_ps(_mm_set1_ps(-0.0f), x); }

/// The nine record terms, one record per lane (or one record broadcast).
struct RecordLanes {
    __m128 n_u, n_v, n_d, b_nu, b_nv, b_d, c_nu, c_nv, c_d;
};

/// The ray in each lane's record frame (k = dominant normal axis, u, v the other two).
struct FrameRayLanes {
    __m128 ok, ou, ov, dk, du, dv, abs_ok, abs_ou, abs_ov, t_min;
};

/// intersect_record in four lanes, restricted to the lanes in `lanes` (a bit mask). Writes the
/// certain-hit lanes to hit and the ambiguous ones (for the watertight test) to ambiguous;
/// t, lam, mu are valid in both.
SENSORSIM_INLINE void intersect_lanes(const RecordLanes& r, const FrameRayLanes& y, __m128 t_far, int lanes, __m128& t_out,
                            __m128& lam_out, __m128& mu_out, int& hit, int& ambiguous) {
    const __m128 den = _mm_add_ps(_mm_add_ps(y.dk, _mm_mul_ps(r.n_u, y.du)), _mm_mul_ps(r.n_v, y.dv));
    const __m128 num = _mm_sub_ps(_mm_sub_ps(_mm_sub_ps(r.n_d, y.ok), _mm_mul_ps(r.n_u, y.ou)), _mm_mul_ps(r.n_v, y.ov));
    const __m128 nd = _mm_div_ps(_mm_set1_ps(1.0f), den);
    const __m128 t = _mm_mul_ps(num, nd);
    const int in_range = lanes & _mm_movemask_ps(_mm_and_ps(_mm_cmpge_ps(t, y.t_min), _mm_cmple_ps(t, t_far)));
    if (in_range == 0) {
        hit = ambiguous = 0;
        return;
    }
    const __m128 hu = _mm_add_ps(y.ou, _mm_mul_ps(t, y.du));
    const __m128 hv = _mm_add_ps(y.ov, _mm_mul_ps(t, y.dv));
    const __m128 lam = _mm_add_ps(_mm_add_ps(_mm_mul_ps(hu, r.b_nu), _mm_mul_ps(hv, r.b_nv)), r.b_d);
    const __m128 mu = _mm_add_ps(_mm_add_ps(_mm_mul_ps(hu, r.c_nu), _mm_mul_ps(hv, r.c_nv)), r.c_d);
    const __m128 nu = _mm_sub_ps(_mm_sub_ps(_mm_set1_ps(1.0f), lam), mu);

    // The error bounds of intersect_record, term for term.
    const __m128 g6 = _mm_set1_ps(gamma_f(6)), g4 = _mm_set1_ps(gamma_f(4));
    const __m128 at = abs_ps(t);
    const __m128 s_num = _mm_add_ps(_mm_add_ps(_mm_add_ps(abs_ps(r.n_d), y.abs_ok), _mm_mul_ps(abs_ps(r.n_u), y.abs_ou)),
                                    _mm_mul_ps(abs_ps(r.n_v), y.abs_ov));
    const __m128 s_den =
        _mm_add_ps(_mm_add_ps(abs_ps(y.dk), abs_ps(_mm_mul_ps(r.n_u, y.du))), abs_ps(_mm_mul_ps(r.n_v, y.dv)));
    const __m128 err_t = _mm_mul_ps(_mm_mul_ps(abs_ps(nd), g6), _mm_add_ps(s_num, _mm_mul_ps(at, s_den)));
    const __m128 adu = abs_ps(y.du), adv = abs_ps(y.dv);
    const __m128 su = _mm_add_ps(y.abs_ou, _mm_mul_ps(at, adu));
    const __m128 sv = _mm_add_ps(y.abs_ov, _mm_mul_ps(at, adv));
    const __m128 abnu = abs_ps(r.b_nu), abnv = abs_ps(r.b_nv), acnu = abs_ps(r.c_nu), acnv = abs_ps(r.c_nv);
    const __m128 err_lam = _mm_add_ps(
        _mm_add_ps(_mm_mul_ps(g6, _mm_add_ps(_mm_mul_ps(su, abnu), _mm_mul_ps(sv, abnv))), _mm_mul_ps(g4, abs_ps(r.b_d))),
        _mm_mul_ps(err_t, _mm_add_ps(_mm_mul_ps(adu, abnu), _mm_mul_ps(adv, abnv))));
    const __m128 err_mu = _mm_add_ps(
        _mm_add_ps(_mm_mul_ps(g6, _mm_add_ps(_mm_mul_ps(su, acnu), _mm_mul_ps(sv, acnv))), _mm_mul_ps(g4, abs_ps(r.c_d))),
        _mm_mul_ps(err_t, _mm_add_ps(_mm_mul_ps(adu, acnu), _mm_mul_ps(adv, acnv))));
    const __m128 two = _mm_set1_ps(2.0f);
    const __m128 e_lam = _mm_mul_ps(two, err_lam), e_mu = _mm_mul_ps(two, err_mu);
    constexpr float kNuTerm = 2.0f * gamma_f(2);  // folded exactly as in the scalar expression
    const __m128 e_nu = _mm_add_ps(_mm_add_ps(e_lam, e_mu),
                                   _mm_mul_ps(_mm_set1_ps(kNuTerm),
                                              _mm_add_ps(_mm_add_ps(_mm_set1_ps(1.0f), abs_ps(lam)), abs_ps(mu))));
    const __m128 sign = _mm_set1_ps(-0.0f);  // x ^ sign = -x
    const __m128 miss = _mm_or_ps(
        _mm_or_ps(_mm_cmplt_ps(lam, _mm_xor_ps(e_lam, sign)), _mm_cmplt_ps(mu, _mm_xor_ps(e_mu, sign))),
        _mm_cmplt_ps(nu, _mm_xor_ps(e_nu, sign)));
    const __m128 sure =
        _mm_and_ps(_mm_and_ps(_mm_cmpge_ps(lam, e_lam), _mm_cmpge_ps(mu, e_mu)), _mm_cmpge_ps(nu, e_nu));
    const int miss_mask = _mm_movemask_ps(miss), sure_mask = _mm_movemask_ps(sure);
    hit = in_range & sure_mask & ~miss_mask;
    ambiguous = in_range & ~sure_mask & ~miss_mask;
    t_out = t;
    lam_out = lam;
    mu_out = mu;
}

}  // namespace sensorsim
#endif  // __SSE2__
