// trace_nodes.h — the node side of the traversal: the ray-box (slab) tests of a wide node's
// children, one ray's or a packet's (its frustum), and the stack of children still to visit.
// Part of trace.h (included there only, inside its instruction-set region).
#pragma once

#if !defined(SENSORSIM_TRACE_BEGIN)
#error "trace_nodes.h is included by trace.h only"
#endif

namespace sensorsim {
namespace {

constexpr int kStackSize = 576;  // > (kWidth - 1) pending children x the tree's depth bound (bvh.h)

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

/// The byte offsets in a WideNode of the near and far planes of axis a for a direction of
/// sign neg: the lo planes are near when the direction is positive, the hi planes when negative.
inline void plane_offsets(int a, bool neg, uint32_t& near_off, uint32_t& far_off) {
    const uint32_t lo_off[3] = {offsetof(WideNode, lo_x), offsetof(WideNode, lo_y), offsetof(WideNode, lo_z)};
    const uint32_t hi_off[3] = {offsetof(WideNode, hi_x), offsetof(WideNode, hi_y), offsetof(WideNode, hi_z)};
    near_off = neg ? hi_off[a] : lo_off[a];
    far_off = neg ? lo_off[a] : hi_off[a];
}

/// The far distance's padding (1 + 2 gamma(3)), so that rounding never culls a box the ray touches.
constexpr float kBoxPad = 1.0f + 2.0f * gamma_f(3);

/// The scalar vmax and vmin, with the lane types' semantics (SSE's maxps / minps): the second
/// operand when either is NaN.
SENSORSIM_INLINE float vmax(float a, float b) { return a > b ? a : b; }
SENSORSIM_INLINE float vmin(float a, float b) { return a < b ? a : b; }

/// One axis of the slab test, in lanes of V or in a float: the entry and exit distances so far,
/// narrowed by the two planes of the axis (vmax / vmin drop a NaN from 0 * inf, see above).
template <typename V>
SENSORSIM_INLINE void slab_axis(V near_plane, V far_plane, V o, V inv, V& tn, V& tf) {
    tn = vmax((near_plane - o) * inv, tn);
    tf = vmin((far_plane - o) * inv, tf);
}

inline NodeRay make_node_ray(const Ray& ray) {
    NodeRay nr;
    for (int a = 0; a < 3; ++a) {
        nr.neg[a] = ray.inv[a] < 0.0f;
        nr.o[a] = ray.o[a];
        nr.inv[a] = ray.inv[a];
        plane_offsets(a, nr.neg[a], nr.near_off[a], nr.far_off[a]);
    }
    nr.t_min = ray.t_min;
    return nr;
}

#if !defined(__SSE2__)
SENSORSIM_INLINE int slab_test(const WideNode& n, const NodeRay& r, float t_far, float t_enter[kWidth]) {
    const char* base = reinterpret_cast<const char*>(&n);
    int mask = 0;
    for (int j = 0; j < kWidth; ++j) {
        float tn = r.t_min, tf = std::numeric_limits<float>::infinity();
        for (int a = 0; a < 3; ++a)
            slab_axis(reinterpret_cast<const float*>(base + r.near_off[a])[j],
                      reinterpret_cast<const float*>(base + r.far_off[a])[j], r.o[a], r.inv[a], tn, tf);
        t_enter[j] = tn;
        if (tn <= vmin(tf * kBoxPad, t_far)) mask |= 1 << j;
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
    using Packet = Pair<F8>;  // sixteen rays: wider packets waste lanes (docs/decisions.md)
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
    const char* base = reinterpret_cast<const char*>(&n);
    int mask = 0;
    for (int g = 0; g < kWidth; g += V::kLanes) {
        V tn = V::splat(r.t_min);
        V tf = V::splat(std::numeric_limits<float>::infinity());
        for (int a = 0; a < 3; ++a)
            slab_axis(V::load(reinterpret_cast<const float*>(base + r.near_off[a]) + g),
                      V::load(reinterpret_cast<const float*>(base + r.far_off[a]) + g), V::splat(r.o[a]),
                      V::splat(r.inv[a]), tn, tf);
        store(t_enter + g, tn);
        mask |= movemask(le(tn, vmin(tf * V::splat(kBoxPad), V::splat(t_far)))) << g;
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
        plane_offsets(a, r[0].inv[a] < 0.0f, f.near_off[a], f.far_off[a]);  // one sign a packet (coherent())
    }
    return f;
}

template <typename V>
SENSORSIM_INLINE int frustum_test_lanes(const WideNode& n, const Frustum& f, float t_far, float t_enter[kWidth]) {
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
        store(t_enter + g, tn);
        mask |= movemask(le(tn, vmin(tf * V::splat(kBoxPad), V::splat(t_far)))) << g;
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
/// The slab test of child j of n for every ray of a packet (lanes of V): whether any ray enters
/// it before its own closest hit so far (best). The packets check a leaf child with it, ray by
/// ray, before testing its records for the whole packet.
template <typename V>
SENSORSIM_INLINE bool any_enters(const WideNode& n, int j, const Packet<V>& p, V best) {
    const float* lo[3] = {n.lo_x, n.lo_y, n.lo_z};
    const float* hi[3] = {n.hi_x, n.hi_y, n.hi_z};
    V tn = p.t_min, tf = V::splat(std::numeric_limits<float>::infinity());
    for (int a = 0; a < 3; ++a)
        slab_axis(V::splat((p.neg[a] ? hi[a] : lo[a])[j]), V::splat((p.neg[a] ? lo[a] : hi[a])[j]), p.o[a], p.inv[a],
                  tn, tf);
    return movemask(le(tn, vmin(tf * V::splat(kBoxPad), best))) != 0;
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
}  // namespace sensorsim
