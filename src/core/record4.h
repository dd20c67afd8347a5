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

#include "ray.h"
#include "record_lanes.h"
#include "tri_record.h"

namespace sensorsim {

/// The ray, broadcast once per trace.
struct RayLanes {
    __m128 o[3], d[3], abs_o[3];
    __m128 t_min;
};

SENSORSIM_INLINE RayLanes make_ray_lanes(const Ray& ray) {
    RayLanes r;
    for (int a = 0; a < 3; ++a) {
        r.o[a] = _mm_set1_ps(ray.o[a]);
        r.d[a] = _mm_set1_ps(ray.d[a]);
        r.abs_o[a] = _mm_set1_ps(ray.abs_o[a]);
    }
    r.t_min = _mm_set1_ps(ray.t_min);
    return r;
}

namespace detail {
SENSORSIM_INLINE __m128 select3(__m128 m0, __m128 m1, __m128 m2, __m128 a0, __m128 a1, __m128 a2) {
    return _mm_or_ps(_mm_or_ps(_mm_and_ps(m0, a0), _mm_and_ps(m1, a1)), _mm_and_ps(m2, a2));
}
}  // namespace detail

/// Tests records r[0..3] (all four are read: the record array is padded) against one ray.
/// Lanes >= count are never reported. Writes the certain-hit lanes to hit and the ambiguous
/// lanes (for the watertight fallback) to ambiguous; t, lam, mu are valid in both.
SENSORSIM_INLINE void intersect_records4(const TriRecord* r, int count, const RayLanes& ray, __m128 t_far, __m128& t_out,
                               __m128& lam_out, __m128& mu_out, int& hit, int& ambiguous) {
    using detail::select3;
    const float* f = reinterpret_cast<const float*>(r);  // 12 floats a record, 16-byte aligned
    __m128 a0 = _mm_load_ps(f + 0), a1 = _mm_load_ps(f + 12), a2 = _mm_load_ps(f + 24), a3 = _mm_load_ps(f + 36);
    __m128 b0 = _mm_load_ps(f + 4), b1 = _mm_load_ps(f + 16), b2 = _mm_load_ps(f + 28), b3 = _mm_load_ps(f + 40);
    __m128 c0 = _mm_load_ps(f + 8), c1 = _mm_load_ps(f + 20), c2 = _mm_load_ps(f + 32), c3 = _mm_load_ps(f + 44);
    _MM_TRANSPOSE4_PS(a0, a1, a2, a3);  // n_u, n_v, n_d, k_flags
    _MM_TRANSPOSE4_PS(b0, b1, b2, b3);  // b_nu, b_nv, b_d, prim
    _MM_TRANSPOSE4_PS(c0, c1, c2, c3);  // c_nu, c_nv, c_d, geom
    const __m128i k = _mm_and_si128(_mm_castps_si128(a3), _mm_set1_epi32(3));
    const __m128 k0 = _mm_castsi128_ps(_mm_cmpeq_epi32(k, _mm_setzero_si128()));
    const __m128 k1 = _mm_castsi128_ps(_mm_cmpeq_epi32(k, _mm_set1_epi32(1)));
    const __m128 k2 = _mm_castsi128_ps(_mm_cmpeq_epi32(k, _mm_set1_epi32(2)));
    // The ray's components in each record's (k, u, v) frame: k -> (k + 1) mod 3 -> (k + 2) mod 3.
    const FrameRayLanes y{select3(k0, k1, k2, ray.o[0], ray.o[1], ray.o[2]),
                          select3(k0, k1, k2, ray.o[1], ray.o[2], ray.o[0]),
                          select3(k0, k1, k2, ray.o[2], ray.o[0], ray.o[1]),
                          select3(k0, k1, k2, ray.d[0], ray.d[1], ray.d[2]),
                          select3(k0, k1, k2, ray.d[1], ray.d[2], ray.d[0]),
                          select3(k0, k1, k2, ray.d[2], ray.d[0], ray.d[1]),
                          select3(k0, k1, k2, ray.abs_o[0], ray.abs_o[1], ray.abs_o[2]),
                          select3(k0, k1, k2, ray.abs_o[1], ray.abs_o[2], ray.abs_o[0]),
                          select3(k0, k1, k2, ray.abs_o[2], ray.abs_o[0], ray.abs_o[1]),
                          ray.t_min};
    const RecordLanes rl{a0, a1, a2, b0, b1, b2, c0, c1, c2};
    intersect_lanes(rl, y, t_far, (1 << count) - 1, t_out, lam_out, mu_out, hit, ambiguous);
}

}  // namespace sensorsim
#else
namespace sensorsim {
struct RayLanes {};  // the scalar build tests records one by one
}  // namespace sensorsim
#endif  // __SSE2__
