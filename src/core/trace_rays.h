// trace_rays.h — the ray side of the traversal: a caller's rays read into the local frame and
// prepared (make_ray, ray.h), one at a time or four and eight at a time in vector lanes with the
// same bits; which neighbours are coherent enough to go as a packet; a packet's lanes and frustum.
// Part of trace.h (included there only, inside its instruction-set region).
#pragma once

#if !defined(SENSORSIM_TRACE_BEGIN)
#error "trace_rays.h is included by trace.h only"
#endif

namespace sensorsim {
namespace {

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
        plane_offsets(a, p.neg[a], f.near_off[a], f.far_off[a]);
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
#endif

}  // namespace
}  // namespace sensorsim
