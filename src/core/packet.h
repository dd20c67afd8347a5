// packet.h — four coherent rays traced together (SSE2): one node fetch, one stack and one set
// of branches serve all four. After I. Wald, P. Slusallek, C. Benthin, M. Wagner, "Interactive
// Rendering with Coherent Ray Tracing", Eurographics 2001, on the wide BVH.
//
// Contract: the lanes compute, ray by ray, exactly the float operations of the single-ray test
// (tri_record.h), in the same order and with no fused operations, so a ray gives the same
// bits in a packet as alone; only the order in which nodes are visited differs, and the
// closest hit (ties to the lower primitive id) does not depend on that order.
#pragma once

#if defined(__SSE2__)
#include <emmintrin.h>

#include <cmath>

#include "float_error.h"
#include "ray.h"
#include "tri_record.h"

namespace sensorsim {

/// Four rays in SIMD lanes. All four share the signs of their directions (neg), which fixes
/// the near and far planes of every box for the whole packet.
struct Packet4 {
    __m128 o[3], d[3], inv[3], abs_o[3];
    __m128 t_min;
    bool neg[3];
};

inline Packet4 make_packet(const Ray r[4]) {
    Packet4 p;
    for (int a = 0; a < 3; ++a) {
        p.o[a] = _mm_setr_ps(r[0].o[a], r[1].o[a], r[2].o[a], r[3].o[a]);
        p.d[a] = _mm_setr_ps(r[0].d[a], r[1].d[a], r[2].d[a], r[3].d[a]);
        p.inv[a] = _mm_setr_ps(r[0].inv[a], r[1].inv[a], r[2].inv[a], r[3].inv[a]);
        p.abs_o[a] = _mm_setr_ps(r[0].abs_o[a], r[1].abs_o[a], r[2].abs_o[a], r[3].abs_o[a]);
        p.neg[a] = r[0].inv[a] < 0.0f;
    }
    p.t_min = _mm_setr_ps(r[0].t_min, r[1].t_min, r[2].t_min, r[3].t_min);
    return p;
}

inline __m128 abs4(__m128 x) { return _mm_andnot_ps(_mm_set1_ps(-0.0f), x); }

/// intersect_record for four rays. Returns the lanes that are certain hits in *hit and the
/// ambiguous ones in *ambiguous (to be decided by the watertight test); t, lam, mu are valid in
/// the hit lanes.
inline void intersect_record4(const TriRecord& r, const Packet4& p, __m128 t_far, __m128& t_out, __m128& lam_out,
                              __m128& mu_out, int& hit, int& ambiguous) {
    const int k = static_cast<int>(r.k_flags & 3u), u = kNext[k + 1], v = kNext[k + 2];
    const __m128 n_u = _mm_set1_ps(r.n_u), n_v = _mm_set1_ps(r.n_v), n_d = _mm_set1_ps(r.n_d);
    const __m128 den = _mm_add_ps(_mm_add_ps(p.d[k], _mm_mul_ps(n_u, p.d[u])), _mm_mul_ps(n_v, p.d[v]));
    const __m128 num =
        _mm_sub_ps(_mm_sub_ps(_mm_sub_ps(n_d, p.o[k]), _mm_mul_ps(n_u, p.o[u])), _mm_mul_ps(n_v, p.o[v]));
    const __m128 nd = _mm_div_ps(_mm_set1_ps(1.0f), den);
    const __m128 t = _mm_mul_ps(num, nd);
    const int in_range = _mm_movemask_ps(_mm_and_ps(_mm_cmpge_ps(t, p.t_min), _mm_cmple_ps(t, t_far)));
    if (in_range == 0) {
        hit = ambiguous = 0;
        return;
    }
    const __m128 b_nu = _mm_set1_ps(r.b_nu), b_nv = _mm_set1_ps(r.b_nv), b_d = _mm_set1_ps(r.b_d);
    const __m128 c_nu = _mm_set1_ps(r.c_nu), c_nv = _mm_set1_ps(r.c_nv), c_d = _mm_set1_ps(r.c_d);
    const __m128 hu = _mm_add_ps(p.o[u], _mm_mul_ps(t, p.d[u]));
    const __m128 hv = _mm_add_ps(p.o[v], _mm_mul_ps(t, p.d[v]));
    const __m128 lam = _mm_add_ps(_mm_add_ps(_mm_mul_ps(hu, b_nu), _mm_mul_ps(hv, b_nv)), b_d);
    const __m128 mu = _mm_add_ps(_mm_add_ps(_mm_mul_ps(hu, c_nu), _mm_mul_ps(hv, c_nv)), c_d);
    const __m128 nu = _mm_sub_ps(_mm_sub_ps(_mm_set1_ps(1.0f), lam), mu);

    const __m128 g6 = _mm_set1_ps(gamma_f(6)), g4 = _mm_set1_ps(gamma_f(4));
    const __m128 at = abs4(t);
    const __m128 s_num = _mm_add_ps(_mm_add_ps(_mm_add_ps(_mm_set1_ps(std::fabs(r.n_d)), p.abs_o[k]),
                                               _mm_mul_ps(_mm_set1_ps(std::fabs(r.n_u)), p.abs_o[u])),
                                    _mm_mul_ps(_mm_set1_ps(std::fabs(r.n_v)), p.abs_o[v]));
    const __m128 s_den = _mm_add_ps(_mm_add_ps(abs4(p.d[k]), abs4(_mm_mul_ps(n_u, p.d[u]))), abs4(_mm_mul_ps(n_v, p.d[v])));
    const __m128 err_t = _mm_mul_ps(_mm_mul_ps(abs4(nd), g6), _mm_add_ps(s_num, _mm_mul_ps(at, s_den)));
    const __m128 du = abs4(p.d[u]), dv = abs4(p.d[v]);
    const __m128 su = _mm_add_ps(p.abs_o[u], _mm_mul_ps(at, du));
    const __m128 sv = _mm_add_ps(p.abs_o[v], _mm_mul_ps(at, dv));
    const __m128 abnu = _mm_set1_ps(std::fabs(r.b_nu)), abnv = _mm_set1_ps(std::fabs(r.b_nv));
    const __m128 acnu = _mm_set1_ps(std::fabs(r.c_nu)), acnv = _mm_set1_ps(std::fabs(r.c_nv));
    const __m128 err_lam =
        _mm_add_ps(_mm_add_ps(_mm_mul_ps(g6, _mm_add_ps(_mm_mul_ps(su, abnu), _mm_mul_ps(sv, abnv))),
                              _mm_mul_ps(g4, _mm_set1_ps(std::fabs(r.b_d)))),
                   _mm_mul_ps(err_t, _mm_add_ps(_mm_mul_ps(du, abnu), _mm_mul_ps(dv, abnv))));
    const __m128 err_mu =
        _mm_add_ps(_mm_add_ps(_mm_mul_ps(g6, _mm_add_ps(_mm_mul_ps(su, acnu), _mm_mul_ps(sv, acnv))),
                              _mm_mul_ps(g4, _mm_set1_ps(std::fabs(r.c_d)))),
                   _mm_mul_ps(err_t, _mm_add_ps(_mm_mul_ps(du, acnu), _mm_mul_ps(dv, acnv))));
    const __m128 two = _mm_set1_ps(2.0f);
    const __m128 e_lam = _mm_mul_ps(two, err_lam), e_mu = _mm_mul_ps(two, err_mu);
    constexpr float kNuTerm = 2.0f * gamma_f(2);
    const __m128 e_nu = _mm_add_ps(
        _mm_add_ps(e_lam, e_mu),
        _mm_mul_ps(_mm_set1_ps(kNuTerm), _mm_add_ps(_mm_add_ps(_mm_set1_ps(1.0f), abs4(lam)), abs4(mu))));
    const __m128 neg0 = _mm_set1_ps(-0.0f);
    const __m128 miss = _mm_or_ps(_mm_or_ps(_mm_cmplt_ps(lam, _mm_xor_ps(e_lam, neg0)), _mm_cmplt_ps(mu, _mm_xor_ps(e_mu, neg0))),
                                  _mm_cmplt_ps(nu, _mm_xor_ps(e_nu, neg0)));
    const __m128 sure = _mm_and_ps(_mm_and_ps(_mm_cmpge_ps(lam, e_lam), _mm_cmpge_ps(mu, e_mu)), _mm_cmpge_ps(nu, e_nu));
    const int miss_mask = _mm_movemask_ps(miss), sure_mask = _mm_movemask_ps(sure);
    hit = in_range & sure_mask & ~miss_mask;
    ambiguous = in_range & ~sure_mask & ~miss_mask;
    t_out = t;
    lam_out = lam;
    mu_out = mu;
}

}  // namespace sensorsim
#endif  // __SSE2__
