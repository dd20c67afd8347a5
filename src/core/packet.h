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

#include "ray.h"
#include "record_lanes.h"
#include "tri_record.h"

namespace sensorsim {

/// Four rays in SIMD lanes. All four share the signs of their directions (neg), which fixes
/// the near and far planes of every box for the whole packet.
struct Packet4 {
    __m128 o[3], d[3], inv[3], abs_o[3];
    __m128 t_min;
    bool neg[3];
};

SENSORSIM_INLINE Packet4 make_packet(const Ray r[4]) {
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

/// intersect_record for four rays against one record (see record_lanes.h).
SENSORSIM_INLINE void intersect_record4(const TriRecord& r, const Packet4& p, __m128 t_far, __m128& t_out, __m128& lam_out,
                              __m128& mu_out, int& hit, int& ambiguous) {
    const int k = static_cast<int>(r.k_flags & 3u), u = kNext[k + 1], v = kNext[k + 2];
    const RecordLanes rl{_mm_set1_ps(r.n_u),  _mm_set1_ps(r.n_v),  _mm_set1_ps(r.n_d),
                         _mm_set1_ps(r.b_nu), _mm_set1_ps(r.b_nv), _mm_set1_ps(r.b_d),
                         _mm_set1_ps(r.c_nu), _mm_set1_ps(r.c_nv), _mm_set1_ps(r.c_d)};
    const FrameRayLanes y{p.o[k], p.o[u], p.o[v], p.d[k], p.d[u], p.d[v], p.abs_o[k], p.abs_o[u], p.abs_o[v], p.t_min};
    intersect_lanes(rl, y, t_far, 0xf, t_out, lam_out, mu_out, hit, ambiguous);
}

}  // namespace sensorsim
#endif  // __SSE2__
