// lanes.h — the record test of tri_record.h in SIMD lanes, written once for every lane width
// (F4: four SSE2 lanes; F8: eight AVX lanes, in the AVX2 and AVX-512 variants; F16: sixteen
// AVX-512 lanes, in the AVX-512 variant's packets) and for both of its
// uses: one ray against several records of a leaf, and a packet of rays against one record.
// The callers differ only in what they broadcast.
//
// Contract: lane j computes exactly the float operations of intersect_record, in the same
// order and with no fused operations, so its t, lam, mu and its classification are
// bit-identical to the scalar test's for the same ray and record, at every lane width. What
// the leaf form cannot know is the closest hit found by the records before j in the same
// group: it tests every lane against the same t_far, and the caller re-checks t <= its current
// best lane by lane, in record order, which reproduces the scalar loop exactly (the scalar
// test's verdict depends on t_far only through that one comparison).
//
// Included only inside trace.h's instruction-set region: everything here has internal linkage,
// so each variant compiles its own copy for its own instruction set.
#pragma once

#if !defined(SENSORSIM_TRACE_BEGIN)
#error "lanes.h is included by trace.h only"
#endif

namespace sensorsim {
namespace {

#if defined(__SSE2__)
/// Four float lanes (SSE2). Masks are lanes of all ones or all zeros.
struct F4 {
    __m128 v;
    static constexpr int kLanes = 4;
    static SENSORSIM_INLINE F4 splat(float x) { return {_mm_set1_ps(x)}; }
    static SENSORSIM_INLINE F4 load(const float* p) { return {_mm_load_ps(p)}; }  // 16-byte aligned
    static SENSORSIM_INLINE F4 loadu(const float* p) { return {_mm_loadu_ps(p)}; }
};
SENSORSIM_INLINE F4 operator+(F4 a, F4 b) { return {_mm_add_ps(a.v, b.v)}; }
SENSORSIM_INLINE F4 operator-(F4 a, F4 b) { return {_mm_sub_ps(a.v, b.v)}; }
SENSORSIM_INLINE F4 operator*(F4 a, F4 b) { return {_mm_mul_ps(a.v, b.v)}; }
SENSORSIM_INLINE F4 operator/(F4 a, F4 b) { return {_mm_div_ps(a.v, b.v)}; }
SENSORSIM_INLINE F4 operator&(F4 a, F4 b) { return {_mm_and_ps(a.v, b.v)}; }
SENSORSIM_INLINE F4 operator|(F4 a, F4 b) { return {_mm_or_ps(a.v, b.v)}; }
SENSORSIM_INLINE F4 operator^(F4 a, F4 b) { return {_mm_xor_ps(a.v, b.v)}; }
SENSORSIM_INLINE F4 andnot(F4 a, F4 b) { return {_mm_andnot_ps(a.v, b.v)}; }  // ~a & b
/// max(a, b) = a > b ? a : b and min(a, b) = a < b ? a : b, as maxps/minps: a NaN in a yields b.
SENSORSIM_INLINE F4 vmax(F4 a, F4 b) { return {_mm_max_ps(a.v, b.v)}; }
SENSORSIM_INLINE F4 vmin(F4 a, F4 b) { return {_mm_min_ps(a.v, b.v)}; }
SENSORSIM_INLINE F4 lt(F4 a, F4 b) { return {_mm_cmplt_ps(a.v, b.v)}; }
SENSORSIM_INLINE F4 le(F4 a, F4 b) { return {_mm_cmple_ps(a.v, b.v)}; }
SENSORSIM_INLINE F4 ge(F4 a, F4 b) { return {_mm_cmpge_ps(a.v, b.v)}; }
SENSORSIM_INLINE int movemask(F4 a) { return _mm_movemask_ps(a.v); }
SENSORSIM_INLINE void store(float* p, F4 a) { _mm_store_ps(p, a.v); }  // 16-byte aligned

/// The twelve 32-bit fields of records r[0..3], transposed: out[f] holds field f of each record
/// (tri_record.h's order: n_u n_v n_d k_flags | b_nu b_nv b_d prim | c_nu c_nv c_d geom).
SENSORSIM_INLINE void load_records(const TriRecord* r, F4 out[12]) {
    const float* f = reinterpret_cast<const float*>(r);  // 12 floats a record, 16-byte aligned
    for (int block = 0; block < 3; ++block) {
        __m128 x0 = _mm_load_ps(f + 4 * block), x1 = _mm_load_ps(f + 12 + 4 * block);
        __m128 x2 = _mm_load_ps(f + 24 + 4 * block), x3 = _mm_load_ps(f + 36 + 4 * block);
        _MM_TRANSPOSE4_PS(x0, x1, x2, x3);
        out[4 * block] = {x0};
        out[4 * block + 1] = {x1};
        out[4 * block + 2] = {x2};
        out[4 * block + 3] = {x3};
    }
}
/// Lanes whose dominant axis (the low two bits of k_flags) is k.
SENSORSIM_INLINE F4 axis_is(F4 k_flags, int k) {
    const __m128i bits = _mm_and_si128(_mm_castps_si128(k_flags.v), _mm_set1_epi32(3));
    return {_mm_castsi128_ps(_mm_cmpeq_epi32(bits, _mm_set1_epi32(k)))};
}
#endif  // __SSE2__

#if defined(SENSORSIM_TRACE_AVX2)
/// Eight float lanes (AVX). The comparisons are the ordered ones SSE's cmpltps, cmpleps and
/// cmpgeps make (false on NaN), so every lane decides as an F4 lane does.
struct F8 {
    __m256 v;
    static constexpr int kLanes = 8;
    static SENSORSIM_INLINE F8 splat(float x) { return {_mm256_set1_ps(x)}; }
    static SENSORSIM_INLINE F8 load(const float* p) { return {_mm256_load_ps(p)}; }  // 32-byte aligned
    static SENSORSIM_INLINE F8 loadu(const float* p) { return {_mm256_loadu_ps(p)}; }
};
SENSORSIM_INLINE F8 operator+(F8 a, F8 b) { return {_mm256_add_ps(a.v, b.v)}; }
SENSORSIM_INLINE F8 operator-(F8 a, F8 b) { return {_mm256_sub_ps(a.v, b.v)}; }
SENSORSIM_INLINE F8 operator*(F8 a, F8 b) { return {_mm256_mul_ps(a.v, b.v)}; }
SENSORSIM_INLINE F8 operator/(F8 a, F8 b) { return {_mm256_div_ps(a.v, b.v)}; }
SENSORSIM_INLINE F8 operator&(F8 a, F8 b) { return {_mm256_and_ps(a.v, b.v)}; }
SENSORSIM_INLINE F8 operator|(F8 a, F8 b) { return {_mm256_or_ps(a.v, b.v)}; }
SENSORSIM_INLINE F8 operator^(F8 a, F8 b) { return {_mm256_xor_ps(a.v, b.v)}; }
SENSORSIM_INLINE F8 andnot(F8 a, F8 b) { return {_mm256_andnot_ps(a.v, b.v)}; }
SENSORSIM_INLINE F8 vmax(F8 a, F8 b) { return {_mm256_max_ps(a.v, b.v)}; }
SENSORSIM_INLINE F8 vmin(F8 a, F8 b) { return {_mm256_min_ps(a.v, b.v)}; }
SENSORSIM_INLINE F8 lt(F8 a, F8 b) { return {_mm256_cmp_ps(a.v, b.v, _CMP_LT_OS)}; }
SENSORSIM_INLINE F8 le(F8 a, F8 b) { return {_mm256_cmp_ps(a.v, b.v, _CMP_LE_OS)}; }
SENSORSIM_INLINE F8 ge(F8 a, F8 b) { return {_mm256_cmp_ps(a.v, b.v, _CMP_GE_OS)}; }
SENSORSIM_INLINE int movemask(F8 a) { return _mm256_movemask_ps(a.v); }
SENSORSIM_INLINE void store(float* p, F8 a) { _mm256_store_ps(p, a.v); }  // 32-byte aligned

/// load_records for r[0..7]: two four-record transposes joined lane-wise.
SENSORSIM_INLINE void load_records(const TriRecord* r, F8 out[12]) {
    F4 lo[12], hi[12];
    load_records(r, lo);
    load_records(r + 4, hi);
    for (int f = 0; f < 12; ++f) out[f] = {_mm256_set_m128(hi[f].v, lo[f].v)};
}
SENSORSIM_INLINE F8 axis_is(F8 k_flags, int k) {
    const __m256i bits = _mm256_and_si256(_mm256_castps_si256(k_flags.v), _mm256_set1_epi32(3));
    return {_mm256_castsi256_ps(_mm256_cmpeq_epi32(bits, _mm256_set1_epi32(k)))};
}
#endif  // SENSORSIM_TRACE_AVX2

#if defined(SENSORSIM_TRACE_AVX512)
/// A comparison's result in sixteen lanes: an AVX-512 mask register rather than a vector.
struct M16 {
    __mmask16 k;
};
SENSORSIM_INLINE M16 operator&(M16 a, M16 b) { return {static_cast<__mmask16>(a.k & b.k)}; }
SENSORSIM_INLINE M16 operator|(M16 a, M16 b) { return {static_cast<__mmask16>(a.k | b.k)}; }
SENSORSIM_INLINE int movemask(M16 a) { return a.k; }

/// Sixteen float lanes (AVX-512F/DQ), for packets only. The comparisons use the ordered
/// predicates of SSE's cmpltps, cmpleps and cmpgeps (false on NaN), and vmaxps/vminps return
/// the second operand on a NaN as SSE's do, so every lane decides as an F4 lane does. Loads and
/// stores are unaligned ones: the callers' arrays are aligned for eight lanes only.
struct F16 {
    __m512 v;
    static constexpr int kLanes = 16;
    static SENSORSIM_INLINE F16 splat(float x) { return {_mm512_set1_ps(x)}; }
    static SENSORSIM_INLINE F16 load(const float* p) { return {_mm512_loadu_ps(p)}; }
    static SENSORSIM_INLINE F16 loadu(const float* p) { return {_mm512_loadu_ps(p)}; }
};
SENSORSIM_INLINE F16 operator+(F16 a, F16 b) { return {_mm512_add_ps(a.v, b.v)}; }
SENSORSIM_INLINE F16 operator-(F16 a, F16 b) { return {_mm512_sub_ps(a.v, b.v)}; }
SENSORSIM_INLINE F16 operator*(F16 a, F16 b) { return {_mm512_mul_ps(a.v, b.v)}; }
SENSORSIM_INLINE F16 operator/(F16 a, F16 b) { return {_mm512_div_ps(a.v, b.v)}; }
SENSORSIM_INLINE F16 operator&(F16 a, F16 b) { return {_mm512_and_ps(a.v, b.v)}; }
SENSORSIM_INLINE F16 operator|(F16 a, F16 b) { return {_mm512_or_ps(a.v, b.v)}; }
SENSORSIM_INLINE F16 operator^(F16 a, F16 b) { return {_mm512_xor_ps(a.v, b.v)}; }
SENSORSIM_INLINE F16 andnot(F16 a, F16 b) { return {_mm512_andnot_ps(a.v, b.v)}; }
// (the zero-masking forms with every lane set: GCC 12's plain _mm512_max_ps/_mm512_min_ps warn
// of an uninitialised pass-through operand they never use)
SENSORSIM_INLINE F16 vmax(F16 a, F16 b) { return {_mm512_maskz_max_ps(0xFFFF, a.v, b.v)}; }
SENSORSIM_INLINE F16 vmin(F16 a, F16 b) { return {_mm512_maskz_min_ps(0xFFFF, a.v, b.v)}; }
SENSORSIM_INLINE M16 lt(F16 a, F16 b) { return {_mm512_cmp_ps_mask(a.v, b.v, _CMP_LT_OS)}; }
SENSORSIM_INLINE M16 le(F16 a, F16 b) { return {_mm512_cmp_ps_mask(a.v, b.v, _CMP_LE_OS)}; }
SENSORSIM_INLINE M16 ge(F16 a, F16 b) { return {_mm512_cmp_ps_mask(a.v, b.v, _CMP_GE_OS)}; }
SENSORSIM_INLINE void store(float* p, F16 a) { _mm512_storeu_ps(p, a.v); }
#endif  // SENSORSIM_TRACE_AVX512

#if defined(__SSE2__)
/// Twice the lanes of V, as two halves: packets wider than one register. Every operation is
/// V's on each half, so each lane computes exactly what it would in V.
template <typename V>
struct Pair {
    V lo, hi;
    static constexpr int kLanes = 2 * V::kLanes;
    static SENSORSIM_INLINE Pair splat(float x) { return {V::splat(x), V::splat(x)}; }
    static SENSORSIM_INLINE Pair load(const float* p) { return {V::load(p), V::load(p + V::kLanes)}; }
    static SENSORSIM_INLINE Pair loadu(const float* p) { return {V::loadu(p), V::loadu(p + V::kLanes)}; }
};
template <typename V>
SENSORSIM_INLINE Pair<V> operator+(Pair<V> a, Pair<V> b) { return {a.lo + b.lo, a.hi + b.hi}; }
template <typename V>
SENSORSIM_INLINE Pair<V> operator-(Pair<V> a, Pair<V> b) { return {a.lo - b.lo, a.hi - b.hi}; }
template <typename V>
SENSORSIM_INLINE Pair<V> operator*(Pair<V> a, Pair<V> b) { return {a.lo * b.lo, a.hi * b.hi}; }
template <typename V>
SENSORSIM_INLINE Pair<V> operator/(Pair<V> a, Pair<V> b) { return {a.lo / b.lo, a.hi / b.hi}; }
template <typename V>
SENSORSIM_INLINE Pair<V> operator&(Pair<V> a, Pair<V> b) { return {a.lo & b.lo, a.hi & b.hi}; }
template <typename V>
SENSORSIM_INLINE Pair<V> operator|(Pair<V> a, Pair<V> b) { return {a.lo | b.lo, a.hi | b.hi}; }
template <typename V>
SENSORSIM_INLINE Pair<V> operator^(Pair<V> a, Pair<V> b) { return {a.lo ^ b.lo, a.hi ^ b.hi}; }
template <typename V>
SENSORSIM_INLINE Pair<V> andnot(Pair<V> a, Pair<V> b) { return {andnot(a.lo, b.lo), andnot(a.hi, b.hi)}; }
template <typename V>
SENSORSIM_INLINE Pair<V> vmax(Pair<V> a, Pair<V> b) { return {vmax(a.lo, b.lo), vmax(a.hi, b.hi)}; }
template <typename V>
SENSORSIM_INLINE Pair<V> vmin(Pair<V> a, Pair<V> b) { return {vmin(a.lo, b.lo), vmin(a.hi, b.hi)}; }
template <typename V>
SENSORSIM_INLINE Pair<V> lt(Pair<V> a, Pair<V> b) { return {lt(a.lo, b.lo), lt(a.hi, b.hi)}; }
template <typename V>
SENSORSIM_INLINE Pair<V> le(Pair<V> a, Pair<V> b) { return {le(a.lo, b.lo), le(a.hi, b.hi)}; }
template <typename V>
SENSORSIM_INLINE Pair<V> ge(Pair<V> a, Pair<V> b) { return {ge(a.lo, b.lo), ge(a.hi, b.hi)}; }
template <typename V>
SENSORSIM_INLINE int movemask(Pair<V> a) { return movemask(a.lo) | (movemask(a.hi) << V::kLanes); }
template <typename V>
SENSORSIM_INLINE void store(float* p, Pair<V> a) { store(p, a.lo), store(p + V::kLanes, a.hi); }

template <typename V>
SENSORSIM_INLINE V abs_v(V x) {
    return andnot(V::splat(-0.0f), x);
}

/// The nine record terms, one record per lane (or one record broadcast).
template <typename V>
struct RecordLanes {
    V n_u, n_v, n_d, b_nu, b_nv, b_d, c_nu, c_nv, c_d;
};

/// The ray in each lane's record frame (k = dominant normal axis, u, v the other two).
template <typename V>
struct FrameRayLanes {
    V ok, ou, ov, dk, du, dv, abs_ok, abs_ou, abs_ov, t_min;
};

/// intersect_record in V::kLanes lanes, restricted to the lanes in `lanes` (a bit mask).
/// Writes the certain-hit lanes to hit and the ambiguous ones (for the watertight test) to
/// ambiguous; t, lam, mu are valid in both.
template <typename V>
SENSORSIM_INLINE void intersect_lanes(const RecordLanes<V>& r, const FrameRayLanes<V>& y, V t_far, int lanes, V& t_out,
                                      V& lam_out, V& mu_out, int& hit, int& ambiguous) {
    const V one = V::splat(1.0f);
    const V den = (y.dk + r.n_u * y.du) + r.n_v * y.dv;
    const V num = ((r.n_d - y.ok) - r.n_u * y.ou) - r.n_v * y.ov;
    const V nd = one / den;
    const V t = num * nd;
    const int in_range = lanes & movemask(ge(t, y.t_min) & le(t, t_far));
    if (in_range == 0) {
        hit = ambiguous = 0;
        return;
    }
    const V hu = y.ou + t * y.du;
    const V hv = y.ov + t * y.dv;
    const V lam = (hu * r.b_nu + hv * r.b_nv) + r.b_d;
    const V mu = (hu * r.c_nu + hv * r.c_nv) + r.c_d;
    const V nu = (one - lam) - mu;

    // The error bounds of intersect_record, term for term.
    const V g6 = V::splat(gamma_f(6)), g4 = V::splat(gamma_f(4));
    const V at = abs_v(t);
    const V s_num = ((abs_v(r.n_d) + y.abs_ok) + abs_v(r.n_u) * y.abs_ou) + abs_v(r.n_v) * y.abs_ov;
    const V s_den = (abs_v(y.dk) + abs_v(r.n_u * y.du)) + abs_v(r.n_v * y.dv);
    const V err_t = (abs_v(nd) * g6) * (s_num + at * s_den);
    const V adu = abs_v(y.du), adv = abs_v(y.dv);
    const V su = y.abs_ou + at * adu;
    const V sv = y.abs_ov + at * adv;
    const V abnu = abs_v(r.b_nu), abnv = abs_v(r.b_nv), acnu = abs_v(r.c_nu), acnv = abs_v(r.c_nv);
    const V err_lam = (g6 * (su * abnu + sv * abnv) + g4 * abs_v(r.b_d)) + err_t * (adu * abnu + adv * abnv);
    const V err_mu = (g6 * (su * acnu + sv * acnv) + g4 * abs_v(r.c_d)) + err_t * (adu * acnu + adv * acnv);
    const V two = V::splat(2.0f);
    const V e_lam = two * err_lam, e_mu = two * err_mu;
    constexpr float kNuTerm = 2.0f * gamma_f(2);  // folded exactly as in the scalar expression
    const V e_nu = (e_lam + e_mu) + V::splat(kNuTerm) * ((one + abs_v(lam)) + abs_v(mu));
    const V sign = V::splat(-0.0f);  // x ^ sign = -x
    const auto miss = (lt(lam, e_lam ^ sign) | lt(mu, e_mu ^ sign)) | lt(nu, e_nu ^ sign);  // V, or a mask type
    const auto sure = (ge(lam, e_lam) & ge(mu, e_mu)) & ge(nu, e_nu);
    const int miss_mask = movemask(miss), sure_mask = movemask(sure);
    hit = in_range & sure_mask & ~miss_mask;
    ambiguous = in_range & ~sure_mask & ~miss_mask;
    t_out = t;
    lam_out = lam;
    mu_out = mu;
}

/// The smallest and largest lane (no lane NaN, no +0 beside -0: the order of the reduction
/// cannot change the result).
SENSORSIM_INLINE float hmin(F4 a) {
    const __m128 m = _mm_min_ps(a.v, _mm_movehl_ps(a.v, a.v));
    return _mm_cvtss_f32(_mm_min_ss(m, _mm_shuffle_ps(m, m, 1)));
}
SENSORSIM_INLINE float hmax(F4 a) {
    const __m128 m = _mm_max_ps(a.v, _mm_movehl_ps(a.v, a.v));
    return _mm_cvtss_f32(_mm_max_ss(m, _mm_shuffle_ps(m, m, 1)));
}
#if defined(SENSORSIM_TRACE_AVX2)
SENSORSIM_INLINE float hmin(F8 a) { return hmin(F4{_mm_min_ps(_mm256_castps256_ps128(a.v), _mm256_extractf128_ps(a.v, 1))}); }
SENSORSIM_INLINE float hmax(F8 a) { return hmax(F4{_mm_max_ps(_mm256_castps256_ps128(a.v), _mm256_extractf128_ps(a.v, 1))}); }
#endif
#if defined(SENSORSIM_TRACE_AVX512)
// (halves by the zero-masking extract: GCC 12's cast and plain extract warn as vmax above)
SENSORSIM_INLINE F8 lower_half(F16 a) { return {_mm512_maskz_extractf32x8_ps(0xFF, a.v, 0)}; }
SENSORSIM_INLINE F8 upper_half(F16 a) { return {_mm512_maskz_extractf32x8_ps(0xFF, a.v, 1)}; }
SENSORSIM_INLINE float hmin(F16 a) { return hmin(vmin(lower_half(a), upper_half(a))); }
SENSORSIM_INLINE float hmax(F16 a) { return hmax(vmax(lower_half(a), upper_half(a))); }
#endif
template <typename V>
SENSORSIM_INLINE float hmin(Pair<V> a) { return hmin(vmin(a.lo, a.hi)); }
template <typename V>
SENSORSIM_INLINE float hmax(Pair<V> a) { return hmax(vmax(a.lo, a.hi)); }

/// One ray, broadcast once per trace, for the leaf form.
template <typename V>
struct RayLanes {
    V o[3], d[3], abs_o[3];
    V t_min;
};

template <typename V>
SENSORSIM_INLINE RayLanes<V> make_ray_lanes(const Ray& ray) {
    RayLanes<V> r;
    for (int a = 0; a < 3; ++a) {
        r.o[a] = V::splat(ray.o[a]);
        r.d[a] = V::splat(ray.d[a]);
        r.abs_o[a] = V::splat(ray.abs_o[a]);
    }
    r.t_min = V::splat(ray.t_min);
    return r;
}

/// a0, a1 or a2 by lane, as the lane's mask m0, m1 or m2 (exactly one set) says; a pure
/// selection, no arithmetic: the same bits however it is done.
template <typename V>
SENSORSIM_INLINE V select3(V m0, V m1, V m2, V a0, V a1, V a2) {
    return ((m0 & a0) | (m1 & a1)) | (m2 & a2);
}
#if defined(SENSORSIM_TRACE_AVX2)
SENSORSIM_INLINE F4 select3(F4, F4 m1, F4 m2, F4 a0, F4 a1, F4 a2) {
    return {_mm_blendv_ps(_mm_blendv_ps(a0.v, a1.v, m1.v), a2.v, m2.v)};
}
SENSORSIM_INLINE F8 select3(F8, F8 m1, F8 m2, F8 a0, F8 a1, F8 a2) {
    return {_mm256_blendv_ps(_mm256_blendv_ps(a0.v, a1.v, m1.v), a2.v, m2.v)};
}
#endif

/// Tests records r[0 .. V::kLanes) against one ray (all are read: the record array is padded);
/// lanes >= count are never reported.
template <typename V>
SENSORSIM_INLINE void intersect_records(const TriRecord* r, int count, const RayLanes<V>& ray, V t_far, V& t_out,
                                        V& lam_out, V& mu_out, int& hit, int& ambiguous) {
    V f[12];
    load_records(r, f);
    const V k0 = axis_is(f[3], 0), k1 = axis_is(f[3], 1), k2 = axis_is(f[3], 2);
    // The ray's components in each record's (k, u, v) frame: k -> (k + 1) mod 3 -> (k + 2) mod 3.
    const FrameRayLanes<V> y{select3(k0, k1, k2, ray.o[0], ray.o[1], ray.o[2]),
                             select3(k0, k1, k2, ray.o[1], ray.o[2], ray.o[0]),
                             select3(k0, k1, k2, ray.o[2], ray.o[0], ray.o[1]),
                             select3(k0, k1, k2, ray.d[0], ray.d[1], ray.d[2]),
                             select3(k0, k1, k2, ray.d[1], ray.d[2], ray.d[0]),
                             select3(k0, k1, k2, ray.d[2], ray.d[0], ray.d[1]),
                             select3(k0, k1, k2, ray.abs_o[0], ray.abs_o[1], ray.abs_o[2]),
                             select3(k0, k1, k2, ray.abs_o[1], ray.abs_o[2], ray.abs_o[0]),
                             select3(k0, k1, k2, ray.abs_o[2], ray.abs_o[0], ray.abs_o[1]),
                             ray.t_min};
    const RecordLanes<V> rl{f[0], f[1], f[2], f[4], f[5], f[6], f[8], f[9], f[10]};
    intersect_lanes(rl, y, t_far, (1 << count) - 1, t_out, lam_out, mu_out, hit, ambiguous);
}

#if defined(SENSORSIM_TRACE_AVX2)
/// The low four lanes of an eight-lane broadcast ray: the same values, for groups of <= 4 records.
SENSORSIM_INLINE RayLanes<F4> lower_half(const RayLanes<F8>& r) {
    RayLanes<F4> q;
    for (int a = 0; a < 3; ++a) {
        q.o[a] = {_mm256_castps256_ps128(r.o[a].v)};
        q.d[a] = {_mm256_castps256_ps128(r.d[a].v)};
        q.abs_o[a] = {_mm256_castps256_ps128(r.abs_o[a].v)};
    }
    q.t_min = {_mm256_castps256_ps128(r.t_min.v)};
    return q;
}
#endif

/// V::kLanes coherent rays in lanes (after I. Wald, P. Slusallek, C. Benthin, M. Wagner,
/// "Interactive Rendering with Coherent Ray Tracing", Eurographics 2001, on the wide BVH). All
/// share the signs of their directions (neg), which fixes the near and far planes of every box
/// for the whole packet.
template <typename V>
struct Packet {
    V o[3], d[3], inv[3], abs_o[3];
    V t_min;
    bool neg[3];
};

template <typename V>
SENSORSIM_INLINE Packet<V> make_packet(const Ray* r) {
    constexpr int W = V::kLanes;
    Packet<V> p;
    float lane[W];
    for (int a = 0; a < 3; ++a) {
        for (int l = 0; l < W; ++l) lane[l] = r[l].o[a];
        p.o[a] = V::loadu(lane);
        for (int l = 0; l < W; ++l) lane[l] = r[l].d[a];
        p.d[a] = V::loadu(lane);
        for (int l = 0; l < W; ++l) lane[l] = r[l].inv[a];
        p.inv[a] = V::loadu(lane);
        for (int l = 0; l < W; ++l) lane[l] = r[l].abs_o[a];
        p.abs_o[a] = V::loadu(lane);
        p.neg[a] = r[0].inv[a] < 0.0f;
    }
    for (int l = 0; l < W; ++l) lane[l] = r[l].t_min;
    p.t_min = V::loadu(lane);
    return p;
}

/// intersect_record for a packet of rays against one record.
template <typename V>
SENSORSIM_INLINE void intersect_record_packet(const TriRecord& r, const Packet<V>& p, V t_far, V& t_out, V& lam_out,
                                              V& mu_out, int& hit, int& ambiguous) {
    const RecordLanes<V> rl{V::splat(r.n_u),  V::splat(r.n_v),  V::splat(r.n_d),  V::splat(r.b_nu), V::splat(r.b_nv),
                            V::splat(r.b_d),  V::splat(r.c_nu), V::splat(r.c_nv), V::splat(r.c_d)};
    // One branch a dominant axis, so that the packet's lanes are picked by constant indices
    // (registers) rather than loaded by a variable one.
    auto test = [&](auto axis) {
        constexpr int k = decltype(axis)::value, u = (k + 1) % 3, v = (k + 2) % 3;
        const FrameRayLanes<V> y{p.o[k], p.o[u], p.o[v], p.d[k], p.d[u], p.d[v], p.abs_o[k], p.abs_o[u], p.abs_o[v], p.t_min};
        intersect_lanes(rl, y, t_far, (1 << V::kLanes) - 1, t_out, lam_out, mu_out, hit, ambiguous);
    };
    switch (r.k_flags & 3u) {
        case 0: return test(std::integral_constant<int, 0>{});
        case 1: return test(std::integral_constant<int, 1>{});
        default: return test(std::integral_constant<int, 2>{});
    }
}
#endif  // __SSE2__

}  // namespace
}  // namespace sensorsim
