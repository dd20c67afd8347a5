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
/// The double part of N Rays from the lanes the vector setup stored (load_rays);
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

/// The vector types of the setup below: N double lanes and N float lanes (four in AVX, eight in
/// AVX-512), used through GCC's vector operators, which are the lanes' IEEE operations; and
/// component a of the N rays at p + 3 (quads[l / 4] + l % 4), built in registers (scalar stores
/// and a wide load would wait for store forwarding).
template <int N>
struct SetupLanes;
template <>
struct SetupLanes<4> {
    using D = __m256d;
    using F = __m128;
    using FI = __v4si;  // a float lane's bits
    static D sqrt(D x) { return _mm256_sqrt_pd(x); }
    template <typename T>
    static D gather(const T* p, const size_t* quads, int a) {
        p += 3 * quads[0] + a;
        if constexpr (std::is_same_v<T, float>) return __builtin_convertvector(F{p[0], p[3], p[6], p[9]}, D);
        else return D{p[0], p[3], p[6], p[9]};
    }
};
#if defined(SENSORSIM_TRACE_AVX512)
template <>
struct SetupLanes<8> {
    using D = __m512d;
    using F = __m256;
    using FI = __v8si;
    static D sqrt(D x) { return _mm512_maskz_sqrt_pd(0xFF, x); }  // (GCC 12 warns inside the unmasked form)
    template <typename T>
    static D gather(const T* p, const size_t* quads, int a) {
        const T* p0 = p + 3 * quads[0] + a;
        const T* p1 = p + 3 * quads[1] + a;
        if constexpr (std::is_same_v<T, float>)
            return __builtin_convertvector(F{p0[0], p0[3], p0[6], p0[9], p1[0], p1[3], p1[6], p1[9]}, D);
        else return D{p0[0], p0[3], p0[6], p0[9], p1[0], p1[3], p1[6], p1[9]};
    }
};
#endif

/// |x| lane by lane, for the setup's finiteness tests and largest component (where the sign of a
/// zero never matters).
template <typename V>
SENSORSIM_INLINE V vabs(V x) {
    return x < 0 ? -x : x;
}

/// load_ray for N rays at once, four consecutive ones from each of quads[0 .. N / 4), in N
/// double lanes: make_ray's operations in make_ray's order (each IEEE operation rounds the same
/// in a lane as in a scalar register), so the same Rays, bit for bit; the long dependency chains
/// of a ray's setup (two divisions and a square root in double, one float division) run side by
/// side instead of one after another, for N rays at a time.
/// The float part goes into lanes q .. q + N of block (RayBlock) only, for the packet setup; the
/// caller copies it into the Rays (RayBlock::get) where they are traced otherwise.
/// Returns false, writing nothing, when any of the N needs one of make_ray's refusals (a NaN or
/// infinity, a zero direction, a local origin beyond float range) or the interval is not the
/// plain case 0 <= t_min <= t_max: the caller then takes load_ray ray by ray.
template <int N, typename T, typename Block>
SENSORSIM_INLINE bool load_rays(const T* origins, const T* directions, const size_t* quads, Vec3d anchor, double t_min,
                                double t_max, Ray* rays, Block& block, int q) {
    using L = SetupLanes<N>;
    using D = typename L::D;
    using F = typename L::F;
    using FI = typename L::FI;
    constexpr double kFar = std::numeric_limits<float>::max();
    const double t_hi = t_max < kFar ? t_max : kFar;  // as make_ray
    if (!(t_min >= 0.0 && t_min <= t_hi)) return false;
    auto all = [](auto mask) {  // every lane of a comparison true
        for (int l = 0; l < N; ++l)
            if (!mask[l]) return false;
        return true;
    };
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const double anchor_a[3] = {anchor.x, anchor.y, anchor.z};
    D o[3], d[3], ad[3];
    for (int a = 0; a < 3; ++a) {
        o[a] = L::gather(origins, quads, a) - anchor_a[a];
        d[a] = L::gather(directions, quads, a);
        ad[a] = vabs(d[a]);
        if (!all(vabs(o[a]) < kInf) || !all(ad[a] < kInf)) return false;
    }
    const D m01 = ad[0] > ad[1] ? ad[0] : ad[1];
    const D m = m01 > ad[2] ? m01 : ad[2];
    if (!all(m > 0.0)) return false;
    const D inv_m = 1.0 / m;
    const D s0 = d[0] * inv_m, s1 = d[1] * inv_m, s2 = d[2] * inv_m;
    const D n = L::sqrt(s0 * s0 + s1 * s1 + s2 * s2);
    const D len = m * n;
    const D inv_n = 1.0 / n;
    const D unit[3] = {s0 * inv_n, s1 * inv_n, s2 * inv_n};

    constexpr float kInfF = std::numeric_limits<float>::infinity();
    F fo[3], fd[3], fi[3], fa[3];
    for (int a = 0; a < 3; ++a) {
        fo[a] = __builtin_convertvector(o[a], F) + 0.0f;  // + 0.0f turns -0.0 into +0.0
        fd[a] = __builtin_convertvector(unit[a], F) + 0.0f;
        fi[a] = fd[a] == 0.0f ? F{} + kInfF : 1.0f / fd[a];
        fa[a] = vabs(fo[a]);
        if (!all(fa[a] < kInfF)) return false;
    }
    for (int a = 0; a < 3; ++a) {
        std::memcpy(block.o[a] + q, &fo[a], sizeof(F)), std::memcpy(block.d[a] + q, &fd[a], sizeof(F));
        std::memcpy(block.inv[a] + q, &fi[a], sizeof(F)), std::memcpy(block.abs_o[a] + q, &fa[a], sizeof(F));
    }

    // The interval, as make_ray's float_down / float_up: round to nearest, then one float step
    // towards the bound where the rounding went past it. Both are >= 0 here (t_min >= 0), so a
    // step down is the bit pattern minus one and a step up plus one.
    constexpr double kWiden = 1.0 / 262144.0;
    const D lo = t_min * len * (1.0 - kWiden), hi = t_hi * len * (1.0 + kWiden);
    const F lo_f = __builtin_convertvector(lo, F), hi_f = __builtin_convertvector(hi, F);
    const FI above = __builtin_convertvector(__builtin_convertvector(lo_f, D) > lo, FI);  // -1 where true
    const FI below = __builtin_convertvector(__builtin_convertvector(hi_f, D) < hi, FI);
    const F t_min_f = reinterpret_cast<F>(reinterpret_cast<FI>(lo_f) + above);
    const F t_up = reinterpret_cast<F>(reinterpret_cast<FI>(hi_f) - below);
    constexpr float kMaxF = std::numeric_limits<float>::max();
    const F t_max_f = t_up < kMaxF ? t_up : F{} + kMaxF;
    std::memcpy(block.t_min + q, &t_min_f, sizeof(F)), std::memcpy(block.t_max + q, &t_max_f, sizeof(F));
    alignas(64) double o_l[3][N], unit_l[3][N], len_l[N];
    for (int a = 0; a < 3; ++a) std::memcpy(o_l[a], &o[a], sizeof(D)), std::memcpy(unit_l[a], &unit[a], sizeof(D));
    std::memcpy(len_l, &len, sizeof(D));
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
