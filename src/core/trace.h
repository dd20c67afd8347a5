// trace.h — tracing rays through a built scene: the BVH traversal, the leaf tests, the packet
// path and the batch loops. Included only by the per-instruction-set files (trace_sse2.cpp,
// trace_avx2.cpp, trace_avx512.cpp), each of which compiles this same code for its own
// instruction set and instantiates it under its own tag type (scene.h, `simd`), so that one
// build carries every variant and the scene picks one at run time.
//
// How one source serves several instruction sets without mixing them up: every header this file
// needs is included first, with the build's baseline flags; then SENSORSIM_TRACE_BEGIN (defined
// by the including file) switches the target for the definitions that follow. The helpers below
// live in an unnamed namespace and the Scene members are templates on the tag, so no function
// compiled for one instruction set can stand in for another's at link time. The lane operations
// are the same IEEE operations in every variant and nothing is contracted into fused
// multiply-adds (-ffp-contract=off), so every variant returns the same bits (tested).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>

#include "float_error.h"
#include "kernel.h"
#include "parallel_for.h"
#include "ray.h"
#include "scene.h"
#include "tri_record.h"
#include "watertight.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

#if !defined(SENSORSIM_TRACE_BEGIN) || !defined(SENSORSIM_TRACE_END)
#error "trace.h is included by trace_<isa>.cpp, which defines SENSORSIM_TRACE_BEGIN and SENSORSIM_TRACE_END"
#endif

SENSORSIM_TRACE_BEGIN

#include "lanes.h"

namespace sensorsim {
namespace {

constexpr size_t kCastChunk = 256;       // consecutive rays stay together: scan order is coherent
constexpr size_t kSerialBelow = 2048;    // fewer rays than this: not worth starting threads
constexpr int kStackSize = 576;          // > (kWidth - 1) pending children x the tree's depth bound (bvh.h)

/// Robust slab test of the child boxes of a wide node (T. Ize, "Robust BVH Ray
/// Traversal", JCGT 2(2), 2013): near and far planes chosen by the sign of the direction; a NaN
/// from 0 * inf (a ray lying in a slab plane) drops out of the max/min instead of poisoning it
/// (max(a, b) = a > b ? a : b keeps b when a is NaN, exactly as SSE's maxps does); the far
/// distance is padded by 1 + 2 gamma(3) so rounding never culls a box the ray touches.
/// Writes each child's entry distance; returns a bit mask of the children entered.
/// near_off / far_off: byte offsets in a WideNode of the four near and far planes of each axis
/// (lo or hi by the sign of the direction), so that the test loads them without a select.
struct NodeRay {
    bool neg[3];
    float o[3], inv[3], t_min;
    uint32_t near_off[3], far_off[3];
};

inline NodeRay make_node_ray(const Ray& ray) {
    NodeRay nr;
    const uint32_t lo_off[3] = {offsetof(WideNode, lo_x), offsetof(WideNode, lo_y), offsetof(WideNode, lo_z)};
    const uint32_t hi_off[3] = {offsetof(WideNode, hi_x), offsetof(WideNode, hi_y), offsetof(WideNode, hi_z)};
    for (int a = 0; a < 3; ++a) {
        nr.neg[a] = ray.inv[a] < 0.0f;
        nr.o[a] = ray.o[a];
        nr.inv[a] = ray.inv[a];
        nr.near_off[a] = nr.neg[a] ? hi_off[a] : lo_off[a];
        nr.far_off[a] = nr.neg[a] ? lo_off[a] : hi_off[a];
    }
    nr.t_min = ray.t_min;
    return nr;
}

#if !defined(__SSE2__)
SENSORSIM_INLINE int slab_test(const WideNode& n, const NodeRay& r, float t_far, float t_enter[kWidth]) {
    constexpr float kPad = 1.0f + 2.0f * gamma_f(3);
    const float* lo[3] = {n.lo_x, n.lo_y, n.lo_z};
    const float* hi[3] = {n.hi_x, n.hi_y, n.hi_z};
    int mask = 0;
    for (int j = 0; j < kWidth; ++j) {
        float tn = r.t_min, tf = std::numeric_limits<float>::infinity();
        for (int a = 0; a < 3; ++a) {
            const float t0 = ((r.neg[a] ? hi[a] : lo[a])[j] - r.o[a]) * r.inv[a];
            const float t1 = ((r.neg[a] ? lo[a] : hi[a])[j] - r.o[a]) * r.inv[a];
            tn = t0 > tn ? t0 : tn;  // NaN compares false: dropped
            tf = t1 < tf ? t1 : tf;
        }
        tf = std::min(tf * kPad, t_far);
        t_enter[j] = tn;
        if (tn <= tf) mask |= 1 << j;
    }
    return mask;
}
#endif

/// Starts loading an entered child (an inner node's two cache lines, or a leaf's records), so
/// that the cache misses of siblings overlap instead of queueing one after the other.
SENSORSIM_INLINE void prefetch(const WideNode* nodes, const TriRecord* recs, uint64_t ref) {
#if defined(__SSE2__)
    const uint32_t index = ref_index(ref), count = ref_count(ref);
    const char* p = count == 0 ? reinterpret_cast<const char*>(nodes + index) : reinterpret_cast<const char*>(recs + index);
    const size_t bytes = count == 0 ? sizeof(WideNode) : count * sizeof(TriRecord);
    for (size_t off = 0; off < bytes; off += 64) _mm_prefetch(p + off, _MM_HINT_T0);
#else
    (void)nodes, (void)recs, (void)ref;
#endif
}

/// report_distance with the kernel's own distance: the record's plane for the record kernels,
/// the float t for the others.
template <Kernel K>
inline bool accept(const TriRecord& r, const Ray& ray, float t, double& t_user) {
    if constexpr (K == Kernel::MollerTrumbore || K == Kernel::Watertight) return report_distance(t, ray, t_user);
    else return report_distance(r, ray, t_user);
}

/// Reads ray i of a caller's arrays into the local frame and prepares it (see make_ray).
template <typename T>
inline bool load_ray(const T* origins, const T* directions, size_t i, Vec3d anchor, double t_min, double t_max,
                     Ray& ray) {
    const double o[3] = {static_cast<double>(origins[3 * i]) - anchor.x,
                         static_cast<double>(origins[3 * i + 1]) - anchor.y,
                         static_cast<double>(origins[3 * i + 2]) - anchor.z};
    const double d[3] = {static_cast<double>(directions[3 * i]), static_cast<double>(directions[3 * i + 1]),
                         static_cast<double>(directions[3 * i + 2])};
    return make_ray(o, d, t_min, t_max, ray);
}

/// The float part of W prepared rays, lane by lane: what a packet and its frustum are made of,
/// without gathering it again from W Rays.
template <int W>
struct RayBlock {
    alignas(64) float o[3][W];
    alignas(64) float d[3][W];
    alignas(64) float inv[3][W];
    alignas(64) float abs_o[3][W];
    alignas(64) float t_min[W];
    alignas(64) float t_max[W];

    void set(int l, const Ray& r) {  // lane l from a Ray
        for (int a = 0; a < 3; ++a) o[a][l] = r.o[a], d[a][l] = r.d[a], inv[a][l] = r.inv[a], abs_o[a][l] = r.abs_o[a];
        t_min[l] = r.t_min;
        t_max[l] = r.t_max;
    }
    void get(int l, Ray& r) const {  // the float part of a Ray from lane l
        for (int a = 0; a < 3; ++a) r.o[a] = o[a][l], r.d[a] = d[a][l], r.inv[a] = inv[a][l], r.abs_o[a] = abs_o[a][l];
        r.t_min = t_min[l];
        r.t_max = t_max[l];
    }
};

#if defined(SENSORSIM_TRACE_AVX2)
/// The double part of N Rays from the lanes the vector setups stored (load_rays4, load_rays8);
/// their float part stays in the block (RayBlock::get).
template <int N>
SENSORSIM_INLINE void set_double_part(Ray* rays, const double (&o)[3][N], const double (&unit)[3][N],
                                      const double (&len)[N], double t_lo, double t_hi) {
    for (int l = 0; l < N; ++l) {
        Ray& ray = rays[l];
        for (int a = 0; a < 3; ++a) {
            ray.od[a] = o[a][l];
            ray.dd[a] = unit[a][l];
        }
        ray.length = len[l];
        ray.t_lo = t_lo;
        ray.t_hi = t_hi;
    }
}

/// load_ray for rays i .. i + 3 in four double lanes: make_ray's operations in make_ray's order
/// (each IEEE operation rounds the same in a lane as in a scalar register), so the same Rays,
/// bit for bit; the four long dependency chains of a ray's setup (two divisions and a square
/// root in double, one float division) run side by side instead of one after another.
/// The float part goes into lanes q .. q + 3 of block (RayBlock) only, for the packet setup; the
/// caller copies it into the Rays (RayBlock::get) where they are traced otherwise.
/// Returns false, writing nothing, when any of the four needs one of make_ray's refusals (a
/// NaN or infinity, a zero direction, a local origin beyond float range) or the interval is not
/// the plain case 0 <= t_min <= t_max: the caller then takes load_ray ray by ray.
template <typename T, typename Block>
SENSORSIM_INLINE bool load_rays4(const T* origins, const T* directions, size_t i, Vec3d anchor, double t_min,
                                 double t_max, Ray* rays, Block& block, int q) {
    constexpr double kFar = std::numeric_limits<float>::max();
    const double t_hi = t_max < kFar ? t_max : kFar;  // as make_ray
    if (!(t_min >= 0.0 && t_min <= t_hi)) return false;
    const double anchor_a[3] = {anchor.x, anchor.y, anchor.z};
    // built in registers: four scalar stores and a wide load would wait for store forwarding
    auto lanes = [&](const T* p, int a) {
        p += 3 * i + a;
        if constexpr (std::is_same_v<T, float>) {
            return _mm256_cvtps_pd(_mm_setr_ps(p[0], p[3], p[6], p[9]));
        } else {
            return _mm256_setr_pd(p[0], p[3], p[6], p[9]);
        }
    };
    const __m256d sign = _mm256_set1_pd(-0.0), inf = _mm256_set1_pd(std::numeric_limits<double>::infinity());
    __m256d o[3], d[3], ad[3];
    __m256d finite = _mm256_castsi256_pd(_mm256_set1_epi64x(-1));
    for (int a = 0; a < 3; ++a) {
        o[a] = _mm256_sub_pd(lanes(origins, a), _mm256_set1_pd(anchor_a[a]));
        d[a] = lanes(directions, a);
        ad[a] = _mm256_andnot_pd(sign, d[a]);
        finite = _mm256_and_pd(finite, _mm256_cmp_pd(_mm256_andnot_pd(sign, o[a]), inf, _CMP_LT_OQ));
        finite = _mm256_and_pd(finite, _mm256_cmp_pd(ad[a], inf, _CMP_LT_OQ));
    }
    const __m256d m = _mm256_max_pd(_mm256_max_pd(ad[0], ad[1]), ad[2]);  // maxpd: a > b ? a : b
    finite = _mm256_and_pd(finite, _mm256_cmp_pd(m, _mm256_setzero_pd(), _CMP_GT_OQ));
    if (_mm256_movemask_pd(finite) != 0xF) return false;
    const __m256d one = _mm256_set1_pd(1.0);
    const __m256d inv_m = _mm256_div_pd(one, m);
    const __m256d s0 = _mm256_mul_pd(d[0], inv_m), s1 = _mm256_mul_pd(d[1], inv_m), s2 = _mm256_mul_pd(d[2], inv_m);
    const __m256d n = _mm256_sqrt_pd(
        _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(s0, s0), _mm256_mul_pd(s1, s1)), _mm256_mul_pd(s2, s2)));
    const __m256d len = _mm256_mul_pd(m, n);
    const __m256d inv_n = _mm256_div_pd(one, n);
    const __m256d unit[3] = {_mm256_mul_pd(s0, inv_n), _mm256_mul_pd(s1, inv_n), _mm256_mul_pd(s2, inv_n)};

    const __m128 zero_f = _mm_setzero_ps(), one_f = _mm_set1_ps(1.0f), sign_f = _mm_set1_ps(-0.0f);
    const __m128 inf_f = _mm_set1_ps(std::numeric_limits<float>::infinity());
    __m128 fo[3], fd[3], fi[3], fa[3];
    __m128 origin_finite = _mm_castsi128_ps(_mm_set1_epi32(-1));
    for (int a = 0; a < 3; ++a) {
        fo[a] = _mm_add_ps(_mm256_cvtpd_ps(o[a]), zero_f);  // + 0.0f turns -0.0 into +0.0
        fd[a] = _mm_add_ps(_mm256_cvtpd_ps(unit[a]), zero_f);
        fi[a] = _mm_blendv_ps(_mm_div_ps(one_f, fd[a]), inf_f, _mm_cmpeq_ps(fd[a], zero_f));
        fa[a] = _mm_andnot_ps(sign_f, fo[a]);
        origin_finite = _mm_and_ps(origin_finite, _mm_cmplt_ps(fa[a], inf_f));
    }
    if (_mm_movemask_ps(origin_finite) != 0xF) return false;
    for (int a = 0; a < 3; ++a) {
        _mm_store_ps(block.o[a] + q, fo[a]), _mm_store_ps(block.d[a] + q, fd[a]);
        _mm_store_ps(block.inv[a] + q, fi[a]), _mm_store_ps(block.abs_o[a] + q, fa[a]);
    }

    // The interval, as make_ray's float_down / float_up: round to nearest, then one float step
    // towards the bound where the rounding went past it. Both are >= 0 here (t_min >= 0), so a
    // step down is the bit pattern minus one and a step up plus one.
    constexpr double kWiden = 1.0 / 262144.0;
    const __m256d lo = _mm256_mul_pd(_mm256_mul_pd(_mm256_set1_pd(t_min), len), _mm256_set1_pd(1.0 - kWiden));
    const __m256d hi = _mm256_mul_pd(_mm256_mul_pd(_mm256_set1_pd(t_hi), len), _mm256_set1_pd(1.0 + kWiden));
    const __m128 lo_f = _mm256_cvtpd_ps(lo), hi_f = _mm256_cvtpd_ps(hi);
    const __m256i even = _mm256_setr_epi32(0, 2, 4, 6, 0, 2, 4, 6);
    auto narrow = [&](__m256d mask) {  // a 64-bit lane mask to a 32-bit one
        return _mm256_castsi256_si128(_mm256_permutevar8x32_epi32(_mm256_castpd_si256(mask), even));
    };
    const __m128i above = narrow(_mm256_cmp_pd(_mm256_cvtps_pd(lo_f), lo, _CMP_GT_OQ));
    const __m128i below = narrow(_mm256_cmp_pd(_mm256_cvtps_pd(hi_f), hi, _CMP_LT_OQ));
    const __m128 t_min_f = _mm_castsi128_ps(_mm_add_epi32(_mm_castps_si128(lo_f), above));  // mask -1: minus one
    const __m128 t_up = _mm_castsi128_ps(_mm_sub_epi32(_mm_castps_si128(hi_f), below));
    const __m128 t_max_f = _mm_min_ps(t_up, _mm_set1_ps(std::numeric_limits<float>::max()));  // t_up < max ? t_up : max
    _mm_store_ps(block.t_min + q, t_min_f), _mm_store_ps(block.t_max + q, t_max_f);
    alignas(32) double o_l[3][4], unit_l[3][4], len_l[4];
    for (int a = 0; a < 3; ++a) _mm256_store_pd(o_l[a], o[a]), _mm256_store_pd(unit_l[a], unit[a]);
    _mm256_store_pd(len_l, len);
    set_double_part(rays, o_l, unit_l, len_l, t_min, t_hi);
    return true;
}
#endif

#if defined(SENSORSIM_TRACE_AVX512)
/// load_rays4 for two quads at once, rays i0 .. i0 + 3 and i1 .. i1 + 3, in eight double lanes
/// (lanes q .. q + 7 of block): the same operations in the same order, so the same bits. Twice
/// the rays share each long dependency chain (division, square root, division), which is what
/// the setup waits on. Returns false, writing nothing, where load_rays4 would for either quad.
template <typename T, typename Block>
SENSORSIM_INLINE bool load_rays8(const T* origins, const T* directions, size_t i0, size_t i1, Vec3d anchor,
                                 double t_min, double t_max, Ray* rays, Block& block, int q) {
    // (the zero-masking forms with every lane set are the plain instructions; GCC 12 warns about
    // an uninitialised operand inside the unmasked ones)
    constexpr __mmask8 kAll = 0xFF;
    constexpr double kFar = std::numeric_limits<float>::max();
    const double t_hi = t_max < kFar ? t_max : kFar;  // as make_ray
    if (!(t_min >= 0.0 && t_min <= t_hi)) return false;
    const double anchor_a[3] = {anchor.x, anchor.y, anchor.z};
    auto lanes = [&](const T* p, int a) {
        const T* p0 = p + 3 * i0 + a;
        const T* p1 = p + 3 * i1 + a;
        if constexpr (std::is_same_v<T, float>) {
            return _mm512_maskz_cvtps_pd(kAll, _mm256_setr_ps(p0[0], p0[3], p0[6], p0[9], p1[0], p1[3], p1[6], p1[9]));
        } else {
            return _mm512_setr_pd(p0[0], p0[3], p0[6], p0[9], p1[0], p1[3], p1[6], p1[9]);
        }
    };
    const __m512d inf = _mm512_set1_pd(std::numeric_limits<double>::infinity());
    __m512d o[3], d[3], ad[3];
    __mmask8 finite = 0xFF;
    for (int a = 0; a < 3; ++a) {
        o[a] = _mm512_sub_pd(lanes(origins, a), _mm512_set1_pd(anchor_a[a]));
        d[a] = lanes(directions, a);
        ad[a] = _mm512_abs_pd(d[a]);
        finite &= _mm512_cmp_pd_mask(_mm512_abs_pd(o[a]), inf, _CMP_LT_OQ);
        finite &= _mm512_cmp_pd_mask(ad[a], inf, _CMP_LT_OQ);
    }
    const __m512d m = _mm512_maskz_max_pd(kAll, _mm512_maskz_max_pd(kAll, ad[0], ad[1]), ad[2]);
    finite &= _mm512_cmp_pd_mask(m, _mm512_setzero_pd(), _CMP_GT_OQ);
    if (finite != 0xFF) return false;
    const __m512d one = _mm512_set1_pd(1.0);
    const __m512d inv_m = _mm512_div_pd(one, m);
    const __m512d s0 = _mm512_mul_pd(d[0], inv_m), s1 = _mm512_mul_pd(d[1], inv_m), s2 = _mm512_mul_pd(d[2], inv_m);
    const __m512d n = _mm512_maskz_sqrt_pd(kAll, 
        _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(s0, s0), _mm512_mul_pd(s1, s1)), _mm512_mul_pd(s2, s2)));
    const __m512d len = _mm512_mul_pd(m, n);
    const __m512d inv_n = _mm512_div_pd(one, n);
    const __m512d unit[3] = {_mm512_mul_pd(s0, inv_n), _mm512_mul_pd(s1, inv_n), _mm512_mul_pd(s2, inv_n)};

    const __m256 zero_f = _mm256_setzero_ps(), one_f = _mm256_set1_ps(1.0f);
    const __m256 inf_f = _mm256_set1_ps(std::numeric_limits<float>::infinity());
    const __m256 sign_f = _mm256_set1_ps(-0.0f);
    __m256 fo[3], fd[3], fi[3], fa[3];
    __mmask8 origin_finite = 0xFF;
    for (int a = 0; a < 3; ++a) {
        fo[a] = _mm256_add_ps(_mm512_maskz_cvtpd_ps(kAll, o[a]), zero_f);  // + 0.0f turns -0.0 into +0.0
        fd[a] = _mm256_add_ps(_mm512_maskz_cvtpd_ps(kAll, unit[a]), zero_f);
        fi[a] = _mm256_blendv_ps(_mm256_div_ps(one_f, fd[a]), inf_f, _mm256_cmp_ps(fd[a], zero_f, _CMP_EQ_OQ));
        fa[a] = _mm256_andnot_ps(sign_f, fo[a]);
        origin_finite &= _mm256_cmp_ps_mask(fa[a], inf_f, _CMP_LT_OQ);
    }
    if (origin_finite != 0xFF) return false;
    for (int a = 0; a < 3; ++a) {
        _mm256_storeu_ps(block.o[a] + q, fo[a]), _mm256_storeu_ps(block.d[a] + q, fd[a]);
        _mm256_storeu_ps(block.inv[a] + q, fi[a]), _mm256_storeu_ps(block.abs_o[a] + q, fa[a]);
    }

    // the interval as in load_rays4: a step of one float towards the bound where rounding went past it
    constexpr double kWiden = 1.0 / 262144.0;
    const __m512d lo = _mm512_mul_pd(_mm512_mul_pd(_mm512_set1_pd(t_min), len), _mm512_set1_pd(1.0 - kWiden));
    const __m512d hi = _mm512_mul_pd(_mm512_mul_pd(_mm512_set1_pd(t_hi), len), _mm512_set1_pd(1.0 + kWiden));
    const __m256 lo_f = _mm512_maskz_cvtpd_ps(kAll, lo), hi_f = _mm512_maskz_cvtpd_ps(kAll, hi);
    const __mmask8 above = _mm512_cmp_pd_mask(_mm512_maskz_cvtps_pd(kAll, lo_f), lo, _CMP_GT_OQ);
    const __mmask8 below = _mm512_cmp_pd_mask(_mm512_maskz_cvtps_pd(kAll, hi_f), hi, _CMP_LT_OQ);
    const __m256i one_i = _mm256_set1_epi32(1);
    const __m256 t_min_f = _mm256_castsi256_ps(_mm256_mask_sub_epi32(_mm256_castps_si256(lo_f), above, _mm256_castps_si256(lo_f), one_i));
    const __m256 t_up = _mm256_castsi256_ps(_mm256_mask_add_epi32(_mm256_castps_si256(hi_f), below, _mm256_castps_si256(hi_f), one_i));
    const __m256 t_max_f = _mm256_min_ps(t_up, _mm256_set1_ps(std::numeric_limits<float>::max()));
    _mm256_storeu_ps(block.t_min + q, t_min_f), _mm256_storeu_ps(block.t_max + q, t_max_f);
    alignas(64) double o_l[3][8], unit_l[3][8], len_l[8];
    for (int a = 0; a < 3; ++a) _mm512_store_pd(o_l[a], o[a]), _mm512_store_pd(unit_l[a], unit[a]);
    _mm512_store_pd(len_l, len);
    set_double_part(rays, o_l, unit_l, len_l, t_min, t_hi);
    return true;
}
#endif

/// Rays are worth a packet when they leave within kPacketSpread of each other in nearly the same
/// direction (a LiDAR sweep or a camera frame) and share direction signs (one set of near
/// planes). Anything else is traced ray by ray: same results, no wasted lanes.
constexpr float kPacketSpread = 0.5f;    // metres between origins
constexpr float kPacketCosine = 0.998f;  // about 3.6 degrees between directions
inline bool coherent(const Ray* r, int n) {
    for (int l = 1; l < n; ++l) {
        float dot = 0.0f;
        for (int a = 0; a < 3; ++a) {
            if ((r[l].inv[a] < 0.0f) != (r[0].inv[a] < 0.0f)) return false;
            if (std::fabs(r[l].o[a] - r[0].o[a]) > kPacketSpread) return false;
            dot += r[l].d[a] * r[0].d[a];
        }
        if (!(dot >= kPacketCosine)) return false;
    }
    return true;
}

#if defined(__SSE2__)
/// The lane types of each variant: the leaf test's (one ray, several records) and the
/// packets' (several rays, one record).
template <typename Simd>
struct LaneTypes {
    using Leaf = F4;
    using Packet = F4;
};
#if defined(SENSORSIM_TRACE_AVX2)
template <>
struct LaneTypes<simd::Avx2> {
    using Leaf = F8;
    using Packet = Pair<F8>;  // sixteen rays (thirty-two measured 0.86-0.99x)
};
#endif
#if defined(SENSORSIM_TRACE_AVX512)
template <>
struct LaneTypes<simd::Avx512> {
    using Leaf = F8;       // a leaf holds up to twelve records: sixteen lanes would be half empty
    using Packet = F16;    // sixteen rays in one register
};
#endif
#endif

#if defined(__SSE2__)
/// The slab test above in lanes of V, as many children at a time as V has lanes.
template <typename V>
SENSORSIM_INLINE int slab_test_lanes(const WideNode& n, const NodeRay& r, float t_far, float t_enter[kWidth]) {
    static_assert(kWidth % V::kLanes == 0, "a node's children fill whole lane groups");
    constexpr float kPad = 1.0f + 2.0f * gamma_f(3);
    const char* base = reinterpret_cast<const char*>(&n);
    int mask = 0;
    for (int g = 0; g < kWidth; g += V::kLanes) {
        V tn = V::splat(r.t_min);
        V tf = V::splat(std::numeric_limits<float>::infinity());
        for (int a = 0; a < 3; ++a) {
            const V near_plane = V::load(reinterpret_cast<const float*>(base + r.near_off[a]) + g);
            const V far_plane = V::load(reinterpret_cast<const float*>(base + r.far_off[a]) + g);
            const V o = V::splat(r.o[a]), inv = V::splat(r.inv[a]);
            tn = vmax((near_plane - o) * inv, tn);
            tf = vmin((far_plane - o) * inv, tf);
        }
        tf = vmin(tf * V::splat(kPad), V::splat(t_far));
        store(t_enter + g, tn);
        mask |= movemask(le(tn, tf)) << g;
    }
    return mask;
}

/// The node tests' lanes: the variant's widest that a node's children fill.
template <typename Simd>
using NodeLanes = std::conditional_t<(LaneTypes<Simd>::Leaf::kLanes <= kWidth), typename LaneTypes<Simd>::Leaf, F4>;

template <typename Simd>
SENSORSIM_INLINE int slab_test(const WideNode& n, const NodeRay& r, float t_far, float t_enter[kWidth]) {
    return slab_test_lanes<NodeLanes<Simd>>(n, r, t_far, t_enter);
}

/// The box of a packet's rays for the node test: per axis, the range of the origins and of the
/// reciprocal directions (one sign for the whole packet), and the lowest t_min.
///
/// The frustum test is conservative: a child it rejects is rejected by the slab test of every
/// ray of the packet. Each ray's near-plane distance fl(fl(p - o) * inv) is monotone in o for
/// a fixed inv and in inv for a fixed o (rounding is monotone), so over the box its minimum is
/// at one of the four corners (o_lo | o_hi, inv_lo | inv_hi), evaluated with the same float
/// operations; likewise the maximum of the far-plane distance. The lower bound of the entry
/// distance is therefore <= every ray's own, and the upper bound of the exit >= every ray's,
/// also after the padding and against the packet's largest closest hit so far. An axis on
/// which some ray's direction is exactly zero (inv = inf, where 0 * inf gives NaN) is left
/// out of the bounds, which only loosens them. The child's entry distance is the lower bound.
struct Frustum {
    float o_lo[3], o_hi[3], inv_lo[3], inv_hi[3];
    bool bounded[3];
    bool one_origin;  // o_lo == o_hi on every axis (a sweep, a frame): two corners, not four
    uint32_t near_off[3], far_off[3];
    float t_min;
};

inline Frustum make_frustum(const Ray* r, int n) {
    Frustum f;
    const uint32_t lo_off[3] = {offsetof(WideNode, lo_x), offsetof(WideNode, lo_y), offsetof(WideNode, lo_z)};
    const uint32_t hi_off[3] = {offsetof(WideNode, hi_x), offsetof(WideNode, hi_y), offsetof(WideNode, hi_z)};
    f.t_min = r[0].t_min;
    for (int l = 1; l < n; ++l) f.t_min = std::min(f.t_min, r[l].t_min);
    for (int a = 0; a < 3; ++a) {
        f.o_lo[a] = f.o_hi[a] = r[0].o[a];
        f.inv_lo[a] = f.inv_hi[a] = r[0].inv[a];
        bool finite = std::isfinite(r[0].inv[a]);
        for (int l = 1; l < n; ++l) {
            f.o_lo[a] = std::min(f.o_lo[a], r[l].o[a]);
            f.o_hi[a] = std::max(f.o_hi[a], r[l].o[a]);
            f.inv_lo[a] = std::min(f.inv_lo[a], r[l].inv[a]);
            f.inv_hi[a] = std::max(f.inv_hi[a], r[l].inv[a]);
            finite = finite && std::isfinite(r[l].inv[a]);
        }
        f.bounded[a] = finite;
        f.one_origin = (a == 0 || f.one_origin) && f.o_lo[a] == f.o_hi[a];
        const bool neg = r[0].inv[a] < 0.0f;  // shared by the packet (coherent())
        f.near_off[a] = neg ? hi_off[a] : lo_off[a];
        f.far_off[a] = neg ? lo_off[a] : hi_off[a];
    }
    return f;
}

/// A packet's rays in lanes and the frustum around them.
template <typename V>
struct PacketSetup {
    Packet<V> packet;
    Frustum frustum;
    /// Where the rays' float part is when their Rays lack it (packet_setup from a block), or null.
    const RayBlock<V::kLanes>* block = nullptr;

    float t_max(const Ray* rays, int l) const { return block ? block->t_max[l] : rays[l].t_max; }
    Ray whole(const Ray* rays, int l) const {  // ray l with its float part
        Ray r = rays[l];
        if (block) block->get(l, r);
        return r;
    }
};

/// From V::kLanes Rays.
template <typename V>
SENSORSIM_INLINE PacketSetup<V> packet_setup(const Ray* r) {
    return {make_packet<V>(r), make_frustum(r, V::kLanes)};
}

/// From a RayBlock the vector setup wrote: the same values, read lane-wise instead of gathered
/// ray by ray, and the frustum's bounds as lane reductions (make_frustum's minima and maxima of
/// the same values).
template <typename V, int W>
SENSORSIM_INLINE PacketSetup<V> packet_setup(const RayBlock<W>& b) {
    static_assert(V::kLanes == W, "one lane a ray");
    constexpr int kAll = static_cast<int>((1u << W) - 1);
    const uint32_t lo_off[3] = {offsetof(WideNode, lo_x), offsetof(WideNode, lo_y), offsetof(WideNode, lo_z)};
    const uint32_t hi_off[3] = {offsetof(WideNode, hi_x), offsetof(WideNode, hi_y), offsetof(WideNode, hi_z)};
    const V inf = V::splat(std::numeric_limits<float>::infinity());
    PacketSetup<V> s;
    s.block = &b;
    Packet<V>& p = s.packet;
    Frustum& f = s.frustum;
    p.t_min = V::load(b.t_min);
    f.t_min = hmin(p.t_min);
    f.one_origin = true;
    for (int a = 0; a < 3; ++a) {
        p.o[a] = V::load(b.o[a]);
        p.d[a] = V::load(b.d[a]);
        p.inv[a] = V::load(b.inv[a]);
        p.abs_o[a] = V::load(b.abs_o[a]);
        p.neg[a] = b.inv[a][0] < 0.0f;
        f.o_lo[a] = hmin(p.o[a]);
        f.o_hi[a] = hmax(p.o[a]);
        f.inv_lo[a] = hmin(p.inv[a]);
        f.inv_hi[a] = hmax(p.inv[a]);
        f.bounded[a] = movemask(lt(abs_v(p.inv[a]), inf)) == kAll;
        f.one_origin = f.one_origin && f.o_lo[a] == f.o_hi[a];
        f.near_off[a] = p.neg[a] ? hi_off[a] : lo_off[a];
        f.far_off[a] = p.neg[a] ? lo_off[a] : hi_off[a];
    }
    return s;
}

/// coherent() on a block's lanes: the same tests with the same float operations, every ray at once.
template <typename V, int W>
SENSORSIM_INLINE bool coherent(const RayBlock<W>& b) {
    static_assert(V::kLanes == W, "one lane a ray");
    constexpr int kAll = static_cast<int>((1u << W) - 1);
    const V zero = V::splat(0.0f);
    V dot = zero;
    for (int a = 0; a < 3; ++a) {
        const int neg = movemask(lt(V::load(b.inv[a]), zero));
        if (neg != 0 && neg != kAll) return false;
        if (movemask(lt(V::splat(kPacketSpread), abs_v(V::load(b.o[a]) - V::splat(b.o[a][0])))) != 0) return false;
        dot = dot + V::load(b.d[a]) * V::splat(b.d[a][0]);
    }
    return movemask(ge(dot, V::splat(kPacketCosine))) == kAll;
}

template <typename V>
SENSORSIM_INLINE int frustum_test_lanes(const WideNode& n, const Frustum& f, float t_far, float t_enter[kWidth]) {
    constexpr float kPad = 1.0f + 2.0f * gamma_f(3);
    const char* base = reinterpret_cast<const char*>(&n);
    int mask = 0;
    for (int g = 0; g < kWidth; g += V::kLanes) {
        V tn = V::splat(f.t_min);
        V tf = V::splat(std::numeric_limits<float>::infinity());
        for (int a = 0; a < 3; ++a) {
            if (!f.bounded[a]) continue;
            const V near_plane = V::load(reinterpret_cast<const float*>(base + f.near_off[a]) + g);
            const V far_plane = V::load(reinterpret_cast<const float*>(base + f.far_off[a]) + g);
            const V o_lo = V::splat(f.o_lo[a]), o_hi = V::splat(f.o_hi[a]);
            const V inv_lo = V::splat(f.inv_lo[a]), inv_hi = V::splat(f.inv_hi[a]);
            const V n0 = near_plane - o_lo, f0 = far_plane - o_lo;
            V t_near = vmin(n0 * inv_lo, n0 * inv_hi);
            V t_far_a = vmax(f0 * inv_lo, f0 * inv_hi);
            if (!f.one_origin) {  // the other two corners
                const V n1 = near_plane - o_hi, f1 = far_plane - o_hi;
                t_near = vmin(t_near, vmin(n1 * inv_lo, n1 * inv_hi));
                t_far_a = vmax(t_far_a, vmax(f1 * inv_lo, f1 * inv_hi));
            }
            tn = vmax(t_near, tn);
            tf = vmin(t_far_a, tf);
        }
        tf = vmin(tf * V::splat(kPad), V::splat(t_far));
        store(t_enter + g, tn);
        mask |= movemask(le(tn, tf)) << g;
    }
    return mask;
}

/// The children of n that are leaves, as a bit mask.
SENSORSIM_INLINE int leaf_mask(const WideNode& n) {
    int m = 0;
    for (int j = 0; j < kWidth; ++j) m |= (ref_count(n.ref[j]) != 0) << j;
    return m;
}

template <typename Simd>
SENSORSIM_INLINE int frustum_test(const WideNode& n, const Frustum& f, float t_far, float t_enter[kWidth]) {
    return frustum_test_lanes<NodeLanes<Simd>>(n, f, t_far, t_enter);
}
#endif

/// The traversal stack of one walk: children not yet visited, an inner node (count 0) or a
/// leaf as its 64-bit ref, with its entry distance beside it (two plain arrays: no struct
/// copies, so stores forward to the loads that follow).
struct Stack {
    uint64_t ref[kStackSize];
    float t[kStackSize];
    int size = 0;
};

/// The children of n in `mask` were entered at distances t_enter: the nearest is returned, to
/// be visited next without a trip through the stack; the others are pushed, ordered far to
/// near among themselves (insertion sort of at most kWidth - 1). Each is prefetched.
SENSORSIM_INLINE uint64_t descend(const WideNode& n, int mask, const float* t_enter, const WideNode* nodes,
                                  const TriRecord* recs, Stack& stack) {
    int j = __builtin_ctz(static_cast<unsigned>(mask));
    mask &= mask - 1;
    uint64_t near_ref = n.ref[j];
    float near_t = t_enter[j];
    prefetch(nodes, recs, near_ref);
    const int base = stack.size;
    while (mask) {
        j = __builtin_ctz(static_cast<unsigned>(mask));
        mask &= mask - 1;
        uint64_t r = n.ref[j];
        float t = t_enter[j];
        prefetch(nodes, recs, r);
        if (t < near_t) {
            std::swap(r, near_ref);
            std::swap(t, near_t);
        }
        int q = stack.size++;
        while (q > base && stack.t[q - 1] < t) {
            stack.ref[q] = stack.ref[q - 1];
            stack.t[q] = stack.t[q - 1];
            --q;
        }
        stack.ref[q] = r;
        stack.t[q] = t;
    }
    return near_ref;
}

/// Pops the next child still in reach of `best` (inclusive: a tie at best may still win on
/// id) into ref; false when none is left.
SENSORSIM_INLINE bool pop_within(Stack& stack, float best, uint64_t& ref) {
    while (stack.size > 0) {
        --stack.size;
        if (stack.t[stack.size] <= best) {
            ref = stack.ref[stack.size];
            return true;
        }
    }
    return false;
}

}  // namespace

template <typename Simd, Kernel K>
Verdict Scene::test_triangle(const TriRecord& r, const Ray& ray, RayShear& shear, bool& shear_ready, float t_far,
                             float& t, float& lam, float& mu) const {
    if constexpr (K == Kernel::RecordUnguarded || K == Kernel::RecordAbsolute) {
        return intersect_record_unguarded(r, ray, t_far, t, lam, mu);
    } else {
        const std::array<uint32_t, 3> f = faces_[r.prim];
        if constexpr (K == Kernel::Record) {
            const Verdict v = intersect_record(r, ray, t_far, t, lam, mu);
            if (v != Verdict::Ambiguous) return v;
            if (!shear_ready) {
                shear = make_shear(ray);
                shear_ready = true;
            }
            return decide_ambiguous(vertices_[f[0]], vertices_[f[1]], vertices_[f[2]], ray, shear, lam, mu);
        } else if constexpr (K == Kernel::MollerTrumbore) {
            return intersect_moller_trumbore(vertices_[f[0]], vertices_[f[1]], vertices_[f[2]], ray, t_far, t, lam, mu);
        } else {
            if (!shear_ready) {
                shear = make_shear(ray);
                shear_ready = true;
            }
            return intersect_watertight(vertices_[f[0]], vertices_[f[1]], vertices_[f[2]], ray, shear, t_far, t, lam, mu);
        }
    }
}

template <typename Simd, bool AnyHit, Kernel K>
bool Scene::trace(const Ray& ray, Hit& hit) const {
    if (nodes_.empty()) return false;
    const WideNode* nodes = nodes_.data();
    const TriRecord* recs = records_.data();
    const NodeRay nr = make_node_ray(ray);

    Search search;
    search.best = ray.t_max;
    const float& best = search.best;
#if defined(__SSE2__)
    const RayLanes<typename LaneTypes<Simd>::Leaf> lanes = make_ray_lanes<typename LaneTypes<Simd>::Leaf>(ray);
#else
    const int lanes = 0;  // the scalar build tests records one by one
#endif

    Stack stack;
    uint64_t ref = 0;  // the root
    for (;;) {
        const uint32_t child = ref_index(ref), count = ref_count(ref);
        if (count == 0) {
            const WideNode& n = nodes[child];
            alignas(32) float t_enter[kWidth];
#if defined(__SSE2__)
            const int mask = slab_test<Simd>(n, nr, best, t_enter);
#else
            const int mask = slab_test(n, nr, best, t_enter);
#endif
            if (mask != 0) {
                ref = descend(n, mask, t_enter, nodes, recs, stack);
                continue;
            }
        } else if (test_leaf<Simd, AnyHit, K>(child, count, ray, lanes, search)) {  // any hit: done
            hit = search.hit;
            return true;
        }
        if (!pop_within(stack, best, ref)) {
            if (search.found) hit = search.hit;
            return search.found;
        }
    }
}

template <typename Simd, Kernel K, int N>
void Scene::trace_interleaved(const Ray* rays, const bool* valid, Hit* hits, bool* found) const {
    // trace<Simd, false, K> for N independent rays, one step (a node or a leaf) of each in
    // turn: while one ray works on its node, the prefetches of the others' next nodes are in
    // flight, so the cache misses of incoherent rays overlap instead of queueing. Each ray's own
    // walk is exactly trace()'s, so are its results.
    const WideNode* nodes = nodes_.data();
    const TriRecord* recs = records_.data();
#if defined(__SSE2__)
    using Leaf = typename LaneTypes<Simd>::Leaf;
#endif
    struct Walk {
        NodeRay nr;
#if defined(__SSE2__)
        RayLanes<Leaf> lanes;
#else
        int lanes;
#endif
        Search search;
        uint64_t ref;
        Stack stack;
    };
    Walk walks[N];
    int active[N];
    int n_active = 0;
    for (int l = 0; l < N; ++l) {
        if (!valid[l] || nodes_.empty()) continue;  // found[l] and hits[l] left as they are
        Walk& w = walks[l];
        w.nr = make_node_ray(rays[l]);
#if defined(__SSE2__)
        w.lanes = make_ray_lanes<Leaf>(rays[l]);
#else
        w.lanes = 0;
#endif
        w.search.best = rays[l].t_max;
        w.ref = 0;  // the root
        prefetch(nodes, recs, 0);
        active[n_active++] = l;
    }
    while (n_active > 0) {
        for (int a = 0; a < n_active;) {
            const int l = active[a];
            Walk& w = walks[l];
            const float best = w.search.best;
            const uint32_t child = ref_index(w.ref), count = ref_count(w.ref);
            if (count == 0) {
                const WideNode& n = nodes[child];
                alignas(32) float t_enter[kWidth];
#if defined(__SSE2__)
                const int mask = slab_test<Simd>(n, w.nr, best, t_enter);
#else
                const int mask = slab_test(n, w.nr, best, t_enter);
#endif
                if (mask != 0) {
                    w.ref = descend(n, mask, t_enter, nodes, recs, w.stack);
                    ++a;
                    continue;
                }
            } else {
                test_leaf<Simd, false, K>(child, count, rays[l], w.lanes, w.search);
            }
            if (pop_within(w.stack, w.search.best, w.ref)) {
                ++a;
                continue;
            }
            found[l] = w.search.found;
            if (w.search.found) hits[l] = w.search.hit;
            active[a] = active[--n_active];  // done: its slot goes to the last active walk
        }
    }
}

template <typename Simd, bool AnyHit, Kernel K, typename Lanes>
bool Scene::test_leaf(uint32_t first, uint32_t count, const Ray& ray, const Lanes& lanes, Search& s) const {
    const TriRecord* recs = records_.data();
    const uint32_t end = first + count;
#if defined(__SSE2__)
    if constexpr (K == Kernel::Record) {
        // A group of records at a time (eight lanes in the AVX2 variant, four when no more than
        // four are left); lanes merged in record order (lanes.h's contract).
        constexpr uint32_t W = decltype(lanes.t_min)::kLanes;
        for (uint32_t g = first; g < end; g += W) {
            const uint32_t n = std::min<uint32_t>(W, end - g);
            alignas(32) float tl[8], ll[8], ml[8];
            int hits, ambiguous;
            if constexpr (W == 4) {
                F4 t, lam, mu;
                intersect_records(recs + g, static_cast<int>(n), lanes, F4::splat(s.best), t, lam, mu, hits, ambiguous);
                if ((hits | ambiguous) == 0) continue;
                store(tl, t), store(ll, lam), store(ml, mu);
            } else {
#if defined(SENSORSIM_TRACE_AVX2)
                if (n <= 4) {  // half the records read, the same bits
                    F4 t, lam, mu;
                    intersect_records(recs + g, static_cast<int>(n), lower_half(lanes), F4::splat(s.best), t, lam, mu,
                                      hits, ambiguous);
                    if ((hits | ambiguous) == 0) continue;
                    store(tl, t), store(ll, lam), store(ml, mu);
                } else {
                    F8 t, lam, mu;
                    intersect_records(recs + g, static_cast<int>(n), lanes, F8::splat(s.best), t, lam, mu, hits,
                                      ambiguous);
                    if ((hits | ambiguous) == 0) continue;
                    store(tl, t), store(ll, lam), store(ml, mu);
                }
#endif
            }
            int todo = hits | ambiguous;
            while (todo) {
                const int j = __builtin_ctz(static_cast<unsigned>(todo));
                todo &= todo - 1;
                const TriRecord& r = recs[g + j];
                float t = tl[j], lam = ll[j], mu = ml[j];
                if (!(t <= s.best)) continue;  // what the scalar test checks against the current best
                if (ambiguous & (1 << j)) {
                    if (!s.shear_ready) {
                        s.shear = make_shear(ray);
                        s.shear_ready = true;
                    }
                    const std::array<uint32_t, 3> f = faces_[r.prim];
                    if (decide_ambiguous(vertices_[f[0]], vertices_[f[1]], vertices_[f[2]], ray, s.shear, lam, mu) !=
                        Verdict::Hit)
                        continue;
                }
                double t_user;
                if ((t < s.best || r.prim < s.best_prim) && accept<K>(r, ray, t, t_user)) {
                    s.best = t;
                    s.best_prim = r.prim;
                    s.hit = {t, g + j, lam, mu, t_user};
                    s.found = true;
                    if (AnyHit) return true;
                }
            }
        }
        return false;
    }
#endif
    (void)lanes;
    for (uint32_t i = first; i < end; ++i) {
        const TriRecord& r = recs[i];
        float t, lam, mu;
        const Verdict v = test_triangle<Simd, K>(r, ray, s.shear, s.shear_ready, s.best, t, lam, mu);
        double t_user;
        if (v == Verdict::Hit && (t < s.best || r.prim < s.best_prim) && accept<K>(r, ray, t, t_user)) {
            s.best = t;
            s.best_prim = r.prim;
            s.hit = {t, i, lam, mu, t_user};
            s.found = true;
            if (AnyHit) return true;
        }
    }
    return false;
}

#if defined(__SSE2__)
template <typename Simd, typename V, typename Setup>
void Scene::trace_packet(const Ray* rays, const Setup& setup, Hit* hits, bool* found) const {
    constexpr int W = V::kLanes;
    for (int l = 0; l < W; ++l) found[l] = false;
    if (nodes_.empty()) return;
    const WideNode* nodes = nodes_.data();
    const TriRecord* recs = records_.data();
    const Packet<V>& p = setup.packet;

    alignas(32) float best[W];
    uint32_t best_prim[W];
    bool shear_ready[W];
    RayShear shear[W];
    for (int l = 0; l < W; ++l) {
        best[l] = setup.t_max(rays, l);
        best_prim[l] = ~0u;
        shear_ready[l] = false;
    }
    V best_v = V::load(best);
    float best_max = *std::max_element(best, best + W);
    const Frustum& frustum = setup.frustum;
    constexpr float kPad = 1.0f + 2.0f * gamma_f(3);
    const V inf = V::splat(std::numeric_limits<float>::infinity());

    // Same stack discipline as trace(); a child's entry distance is the frustum's lower bound.
    Stack stack;
    uint64_t ref = 0;
    for (;;) {
        const uint32_t child = ref_index(ref), count = ref_count(ref);
        if (count == 0) {
            const WideNode& n = nodes[child];
            alignas(32) float t_enter[kWidth];
            int mask = frustum_test<Simd>(n, frustum, best_max, t_enter);
            // Leaves the frustum enters are checked ray by ray: testing a leaf's records
            // for the whole packet costs far more than this test of one box.
            const float* lo[3] = {n.lo_x, n.lo_y, n.lo_z};
            const float* hi[3] = {n.hi_x, n.hi_y, n.hi_z};
            for (int leaves = mask & leaf_mask(n); leaves; leaves &= leaves - 1) {
                const int j = __builtin_ctz(static_cast<unsigned>(leaves));
                V tn = p.t_min, tf = inf;
                for (int a = 0; a < 3; ++a) {
                    const V near_plane = V::splat((p.neg[a] ? hi[a] : lo[a])[j]);
                    const V far_plane = V::splat((p.neg[a] ? lo[a] : hi[a])[j]);
                    tn = vmax((near_plane - p.o[a]) * p.inv[a], tn);
                    tf = vmin((far_plane - p.o[a]) * p.inv[a], tf);
                }
                tf = vmin(tf * V::splat(kPad), best_v);
                if (movemask(le(tn, tf)) == 0) mask &= ~(1 << j);
            }
            if (mask != 0) {
                ref = descend(n, mask, t_enter, nodes, recs, stack);
                continue;
            }
        } else {
            const uint32_t end = child + count;
            for (uint32_t i = child; i < end; ++i) {
                const TriRecord& r = recs[i];
                V t_v, lam_v, mu_v;
                int hit, ambiguous;
                intersect_record_packet(r, p, best_v, t_v, lam_v, mu_v, hit, ambiguous);
                if ((hit | ambiguous) == 0) continue;
                alignas(32) float t[W], lam[W], mu[W];
                store(t, t_v);
                store(lam, lam_v);
                store(mu, mu_v);
                bool changed = false;
                int todo = hit | ambiguous;
                while (todo) {
                    const int l = __builtin_ctz(static_cast<unsigned>(todo));
                    todo &= todo - 1;
                    float tt = t[l], ll = lam[l], mm = mu[l];
                    if (ambiguous & (1 << l)) {  // (rare)
                        const Ray ray = setup.whole(rays, l);
                        if (!shear_ready[l]) {
                            shear[l] = make_shear(ray);
                            shear_ready[l] = true;
                        }
                        const std::array<uint32_t, 3> f = faces_[r.prim];
                        if (decide_ambiguous(vertices_[f[0]], vertices_[f[1]], vertices_[f[2]], ray, shear[l], ll, mm) !=
                            Verdict::Hit)
                            continue;
                    }
                    double t_user;
                    if ((tt < best[l] || r.prim < best_prim[l]) && accept<Kernel::Record>(r, rays[l], tt, t_user)) {
                        best[l] = tt;
                        best_prim[l] = r.prim;
                        hits[l] = {tt, i, ll, mm, t_user};
                        found[l] = true;
                        changed = true;
                    }
                }
                if (changed) {
                    best_v = V::load(best);
                    best_max = *std::max_element(best, best + W);
                }
            }
        }
        if (!pop_within(stack, best_max, ref)) return;
    }
}
#endif

/// How spread out a packet's hits are, from the closest-hit distances of its rays (t, found): 0
/// when none hits, 1 when some hit and some miss, else the range of the distances over the
/// nearest: a stand-in for how much of the scene the packet's frustum swept.
template <int N>
inline float hit_spread(const float* t, const bool* found) {
    int hit_count = 0;
    float lo = std::numeric_limits<float>::infinity(), hi = 0.0f;
    for (int l = 0; l < N; ++l) {
        if (!found[l]) continue;
        ++hit_count;
        lo = std::min(lo, t[l]);
        hi = std::max(hi, t[l]);
    }
    if (hit_count == 0) return 0.0f;
    if (hit_count < N || !(lo > 0.0f)) return 1.0f;
    return (hi - lo) / lo;
}

template <typename Simd, Kernel K, typename T>
void Scene::cast_with(const T* origins, const T* directions, size_t n, size_t columns, double t_min, double t_max,
                      const HitOutputs& out, int threads) const {
    const Vec3d anchor = stats_.anchor;
    auto one_ray = [&](size_t i) {
        Ray ray;
        Hit hit{};
        const bool found = load_ray(origins, directions, i, anchor, t_min, t_max, ray) && trace<Simd, false, K>(ray, hit);
        write_hit(i, found, hit, out);
    };
#if defined(__SSE2__)
    // A group: as many rays as the variant's packet lanes (16 in AVX2 and AVX-512, 4 in SSE2),
    // four consecutive ones from each of start[0 .. W / 4). A group that is not coherent as a
    // whole is tried in narrower packets, and what is left is walked ray by ray, interleaved.
    // Packets are written for the default kernel only. The results go to the outputs and to
    // hits and found.
    using V = typename LaneTypes<Simd>::Packet;
    constexpr int W = V::kLanes;
    auto group = [&](const size_t* start, Hit* hits, bool* found) {
        auto index = [&](int l) { return start[l / 4] + static_cast<size_t>(l % 4); };
        Ray rays[W];
        bool valid[W];
        bool all_valid = true;
#if defined(SENSORSIM_TRACE_AVX2)
        RayBlock<W> block;  // the same rays lane by lane, for the packet
        bool in_block_only[W / 4];  // quads whose float part is in the block only
        for (int q = 0; q < W; q += 4) {
#if defined(SENSORSIM_TRACE_AVX512)
            if (q % 8 == 0 && W - q >= 8 &&
                load_rays8(origins, directions, start[q / 4], start[q / 4 + 1], anchor, t_min, t_max, rays + q, block, q)) {
                in_block_only[q / 4] = in_block_only[q / 4 + 1] = true;
                std::fill(valid + q, valid + q + 8, true);
                q += 4;
                continue;
            }
#endif
            in_block_only[q / 4] = load_rays4(origins, directions, start[q / 4], anchor, t_min, t_max, rays + q, block, q);
            if (in_block_only[q / 4]) {
                std::fill(valid + q, valid + q + 4, true);
            } else {
                for (int l = q; l < q + 4; ++l) {
                    valid[l] = load_ray(origins, directions, index(l), anchor, t_min, t_max, rays[l]);
                    if (valid[l]) block.set(l, rays[l]);
                }
            }
        }
        for (int l = 0; l < W; ++l) all_valid = all_valid && valid[l];
        const bool packet = K == Kernel::Record && all_valid && coherent<V>(block);
#else
        for (int l = 0; l < W; ++l) {
            valid[l] = load_ray(origins, directions, index(l), anchor, t_min, t_max, rays[l]);
            all_valid = all_valid && valid[l];
        }
        const bool packet = K == Kernel::Record && all_valid && coherent(rays, W);
#endif
        for (int l = 0; l < W; ++l) hits[l] = Hit{}, found[l] = false;
        if (packet) {
#if defined(SENSORSIM_TRACE_AVX2)
            trace_packet<Simd, V>(rays, packet_setup<V>(block), hits, found);
#else
            trace_packet<Simd, V>(rays, packet_setup<V>(rays), hits, found);
#endif
        } else {
#if defined(SENSORSIM_TRACE_AVX2)
            for (int l = 0; l < W; ++l)
                if (in_block_only[l / 4]) block.get(l, rays[l]);
#endif
            // Parts that are coherent by themselves go as narrower packets (halving the
            // width down to four rays); every other valid ray is traced alone, interleaved
            // with the rest.
            bool alone[W];
            for (int l = 0; l < W; ++l) alone[l] = valid[l];
            auto packets_of = [&](auto lanes) {
                using P = decltype(lanes);
                constexpr int PW = P::kLanes;
                for (int h = 0; K == Kernel::Record && h + PW <= W; h += PW) {
                    if (std::all_of(alone + h, alone + h + PW, [](bool b) { return b; }) && coherent(rays + h, PW)) {
                        trace_packet<Simd, P>(rays + h, packet_setup<P>(rays + h), hits + h, found + h);
                        std::fill(alone + h, alone + h + PW, false);
                    }
                }
            };
#if defined(SENSORSIM_TRACE_AVX2)
            if constexpr (W > 8) packets_of(F8{});
#endif
            if constexpr (W > 4) packets_of(F4{});
            constexpr int kAlone = W < 8 ? W : 8;  // walks interleaved at a time
            for (int h = 0; h < W; h += kAlone) trace_interleaved<Simd, K, kAlone>(rays + h, alone + h, hits + h, found + h);
        }
        for (int l = 0; l < W; ++l) write_hit(index(l), found[l], hits[l], out);
    };
#endif
    // Rays [b, e) in scan order: groups of W consecutive rays, the rest one by one.
    auto in_order = [&](size_t b, size_t e) {
        size_t i = b;
#if defined(__SSE2__)
        Hit hits[W];
        bool found[W];
        for (; i + W <= e; i += W) {
            size_t start[W / 4];
            for (int q = 0; q < W / 4; ++q) start[q] = i + 4 * static_cast<size_t>(q);
            group(start, hits, found);
        }
#endif
        for (; i < e; ++i) one_ray(i);
    };
    const size_t rows = columns > 0 ? n / columns : 0;
#if defined(__SSE2__)
    if constexpr (W == 16) {
        if (columns >= 16 && rows >= 4 && n >= kSerialBelow) {
            // The rays are a grid of rows x columns, row-major (a sweep's beams x columns, a frame's
            // pixels): bands of four rows go to the threads, and each band is traced in blocks of
            // 4 x 16 rays, either as four tiles of 4 x 4 or as four runs of 16 along a row. Tiles
            // are tighter where surfaces face the sensor, runs where they are seen at grazing
            // angles (the ground far away: neighbours across rows hit far apart) or at an edge
            // against the sky, so each block takes the shape in which the previous block's rays
            // would have made the tighter packets (hit_spread), switching only for a clear gain
            // (kSwitch): neighbouring blocks see nearly the same. Once in runs, up to kRunBlocks
            // blocks go at a time, row by row, and the last of them decides. The shape changes only
            // which rays share a packet, never a result.
            constexpr float kSwitch = 0.5f;
            constexpr size_t kRunBlocks = 16;  // runs: up to 256 columns at a time, row by row
            const size_t bands = rows / 4;
            parallel_for(bands, threads, 1, [&](size_t b, size_t e) {
                Hit hits[4][W];
                bool found[4][W];
                for (size_t band = b; band < e; ++band) {
                    const size_t row0 = 4 * band;
                    bool tiles = true;
                    size_t c0 = 0;
                    while (c0 + 16 <= columns) {
                        // Tiles: one block, tile by tile. Runs: up to kRunBlocks blocks, row by row, so that
                        // each packet follows its neighbour along the row (+5-10% on the terrain's sweep and
                        // frame against one block at a time: the nodes of the last packet are still in cache).
                        const size_t blocks = tiles ? 1 : std::min(kRunBlocks, (columns - c0) / 16);
                        for (int g = 0; g < 4; ++g) {
                            for (size_t k = 0; k < blocks; ++k) {
                                size_t start[4];
                                for (int q = 0; q < 4; ++q)
                                    start[q] = tiles ? (row0 + q) * columns + c0 + 4 * g   // tile g: 4 rows x 4
                                                 : (row0 + g) * columns + c0 + 16 * k + 4 * q;  // run g: row g
                                group(start, hits[g], found[g]);
                            }
                        }
                        c0 += 16 * (blocks - 1);  // hits hold the last block's; its 16 are added below
                        // The block's distances regrouped both ways: lane l of group g lies at row
                        // l / 4, column 4 g + l % 4 of the block when traced as tiles, at row g,
                        // column l when traced as runs.
                        float tile_t[4][16], run_t[4][16];
                        bool tile_found[4][16], run_found[4][16];
                        for (int g = 0; g < 4; ++g)
                            for (int l = 0; l < 16; ++l) {
                                const int row = tiles ? l / 4 : g, col = tiles ? 4 * g + l % 4 : l;
                                tile_t[col / 4][4 * row + col % 4] = run_t[row][col] = hits[g][l].t;
                                tile_found[col / 4][4 * row + col % 4] = run_found[row][col] = found[g][l];
                            }
                        float as_tiles = 0.0f, as_runs = 0.0f;
                        for (int g = 0; g < 4; ++g) {
                            as_tiles += hit_spread<16>(tile_t[g], tile_found[g]);
                            as_runs += hit_spread<16>(run_t[g], run_found[g]);
                        }
                        if (tiles ? as_runs < kSwitch * as_tiles : as_tiles < kSwitch * as_runs) tiles = !tiles;
                        c0 += 16;
                    }
                    for (size_t r = row0; r < row0 + 4; ++r) in_order(r * columns + c0, (r + 1) * columns);
                }
            });
            in_order(4 * bands * columns, n);  // the rows left over, and rays beyond the last whole row
            return;
        }
    }
#endif
    parallel_for(n, n < kSerialBelow ? 1 : threads, kCastChunk, in_order);
}

template <typename Simd, Kernel K, typename T>
void Scene::occluded_with(const T* origins, const T* directions, size_t n, double t_min, double t_max, uint8_t* out,
                     int threads) const {
    const Vec3d anchor = stats_.anchor;
    parallel_for(n, n < kSerialBelow ? 1 : threads, kCastChunk, [&](size_t b, size_t e) {
        for (size_t i = b; i < e; ++i) {
            Ray ray;
            Hit hit{};
            out[i] = (load_ray(origins, directions, i, anchor, t_min, t_max, ray) && trace<Simd, true, K>(ray, hit)) ? 1 : 0;
        }
    });
}

namespace {
/// Calls f with the kernel as a compile-time constant (std::integral_constant<Kernel, k>).
template <typename F>
SENSORSIM_INLINE void with_kernel(Kernel kernel, F&& f) {
    switch (kernel) {
        case Kernel::Record: return f(std::integral_constant<Kernel, Kernel::Record>{});
        case Kernel::RecordUnguarded: return f(std::integral_constant<Kernel, Kernel::RecordUnguarded>{});
        case Kernel::RecordAbsolute: return f(std::integral_constant<Kernel, Kernel::RecordAbsolute>{});
        case Kernel::MollerTrumbore: return f(std::integral_constant<Kernel, Kernel::MollerTrumbore>{});
        case Kernel::Watertight: return f(std::integral_constant<Kernel, Kernel::Watertight>{});
    }
}
}  // namespace

template <typename Simd, typename T>
void Scene::cast_isa(const T* origins, const T* directions, size_t n, size_t columns, double t_min, double t_max,
                     const HitOutputs& out, int threads) const {
    with_kernel(kernel_, [&](auto k) {
        cast_with<Simd, decltype(k)::value>(origins, directions, n, columns, t_min, t_max, out, threads);
    });
}

template <typename Simd, typename T>
void Scene::occluded_isa(const T* origins, const T* directions, size_t n, double t_min, double t_max, uint8_t* out,
                         int threads) const {
    with_kernel(kernel_, [&](auto k) {
        occluded_with<Simd, decltype(k)::value>(origins, directions, n, t_min, t_max, out, threads);
    });
}

}  // namespace sensorsim

SENSORSIM_TRACE_END

/// The entry points a trace_<isa>.cpp instantiates for its tag (inside namespace sensorsim).
#define SENSORSIM_INSTANTIATE_TRACE(Tag)                                                                     \
    template void Scene::cast_isa<Tag, float>(const float*, const float*, size_t, size_t, double, double,     \
                                              const HitOutputs&, int) const;                                  \
    template void Scene::cast_isa<Tag, double>(const double*, const double*, size_t, size_t, double, double,  \
                                               const HitOutputs&, int) const;                                 \
    template void Scene::occluded_isa<Tag, float>(const float*, const float*, size_t, double, double, uint8_t*, \
                                                  int) const;                                                 \
    template void Scene::occluded_isa<Tag, double>(const double*, const double*, size_t, double, double,      \
                                                   uint8_t*, int) const;
