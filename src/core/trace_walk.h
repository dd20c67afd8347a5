// trace_walk.h — one ray's walk through the tree: the leaf tests (the kernel's triangle test, or
// a leaf's records in lanes), the rules by which a hit is taken, and the depth-first walk itself,
// alone or several walks interleaved. Part of trace.h (included there only, inside its
// instruction-set region).
#pragma once

#if !defined(SENSORSIM_TRACE_BEGIN)
#error "trace_walk.h is included by trace.h only"
#endif

namespace sensorsim {
namespace {

/// What the traversal reads of a built scene (Scene's arrays, read-only).
struct SceneView {
    const WideNode* nodes;
    bool empty;  // no node: every ray misses
    const TriRecord* records;
    const Vec3f* vertices;  // the watertight fallback's side arrays
    const FaceTable* faces;
    Vec3d anchor;  // world coordinates of the local frame's origin
};

/// A ray's closest hit.
struct Hit {
    float t;          // unit-direction distance of the float test (orders the hits)
    uint32_t record;  // index into the records, valid when found
    float lam, mu;
    double t_user;    // the distance reported to the caller (report_distance)
};

/// The state of one ray's closest-hit search.
struct Search {
    float best = 0.0f;  // the far end of the accepted interval: the closest hit so far
    uint32_t best_prim = ~0u;
    bool found = false;
    bool shear_ready = false;  // the watertight test's per-ray setup, made on first use
    RayShear shear{};
    Hit hit{};
};

/// report_distance with the kernel's own distance: the record's plane for the record kernels,
/// the float t for the others.
template <Kernel K>
inline bool accept(const TriRecord& r, const Ray& ray, float t, double& t_user) {
    if constexpr (K == Kernel::MollerTrumbore || K == Kernel::Watertight) return report_distance(t, ray, t_user);
    else return report_distance(r, ray, t_user);
}

/// Whether a hit at t on primitive prim beats the closest so far (best, best_prim). The tests
/// already bound t by best, so this is: closer, or as close with a lower primitive id, which
/// makes the hit independent of the order in which the walk meets the triangles.
SENSORSIM_INLINE bool beats(float t, uint32_t prim, float best, uint32_t best_prim) {
    return t < best || prim < best_prim;
}

/// Offers record `index` hit at (t, lam, mu) to the search: taken when it beats the closest so
/// far and its reported distance lies in the caller's interval. True when taken.
template <Kernel K>
SENSORSIM_INLINE bool offer(Search& s, const TriRecord& r, uint32_t index, const Ray& ray, float t, float lam,
                            float mu) {
    double t_user;
    if (!(beats(t, r.prim, s.best, s.best_prim) && accept<K>(r, ray, t, t_user))) return false;
    s.best = t;
    s.best_prim = r.prim;
    s.hit = {t, index, lam, mu, t_user};
    s.found = true;
    return true;
}

/// The watertight test's per-ray setup, made on a ray's first use of it.
SENSORSIM_INLINE const RayShear& shear_of(const Ray& ray, RayShear& shear, bool& ready) {
    if (!ready) {
        shear = make_shear(ray);
        ready = true;
    }
    return shear;
}

/// The watertight decision, on the triangle's vertices, of a hit the record test left ambiguous
/// at an edge or a vertex (tri_record.h); may clamp lam and mu.
SENSORSIM_INLINE Verdict decide_edge(const SceneView& s, const TriRecord& r, const Ray& ray, RayShear& shear,
                                     bool& shear_ready, float& lam, float& mu) {
    const std::array<uint32_t, 3> f = (*s.faces)[r.prim];
    return decide_ambiguous(s.vertices[f[0]], s.vertices[f[1]], s.vertices[f[2]], ray, shear_of(ray, shear, shear_ready),
                            lam, mu);
}

/// One triangle of a leaf, with kernel K (the record kernel may fall back to the watertight test).
template <Kernel K>
SENSORSIM_INLINE Verdict test_triangle(const SceneView& s, const TriRecord& r, const Ray& ray, RayShear& shear,
                                       bool& shear_ready, float t_far, float& t, float& lam, float& mu) {
    if constexpr (K == Kernel::RecordUnguarded || K == Kernel::RecordAbsolute) {
        return intersect_record_unguarded(r, ray, t_far, t, lam, mu);
    } else if constexpr (K == Kernel::Record) {
        const Verdict v = intersect_record(r, ray, t_far, t, lam, mu);
        if (v != Verdict::Ambiguous) return v;
        return decide_edge(s, r, ray, shear, shear_ready, lam, mu);
    } else {
        const std::array<uint32_t, 3> f = (*s.faces)[r.prim];
        const Vec3f a = s.vertices[f[0]], b = s.vertices[f[1]], c = s.vertices[f[2]];
        if constexpr (K == Kernel::MollerTrumbore) return intersect_moller_trumbore(a, b, c, ray, t_far, t, lam, mu);
        else return intersect_watertight(a, b, c, ray, shear_of(ray, shear, shear_ready), t_far, t, lam, mu);
    }
}

/// Tests the records [first, first + count) of a leaf against one ray; true when AnyHit found one.
template <typename Simd, bool AnyHit, Kernel K, typename Lanes>
bool test_leaf(const SceneView& sv, uint32_t first, uint32_t count, const Ray& ray, const Lanes& lanes, Search& s) {
    const TriRecord* recs = sv.records;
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
                if ((ambiguous & (1 << j)) && decide_edge(sv, r, ray, s.shear, s.shear_ready, lam, mu) != Verdict::Hit)
                    continue;
                if (offer<K>(s, r, g + j, ray, t, lam, mu) && AnyHit) return true;
            }
        }
        return false;
    }
#endif
    (void)lanes;
    for (uint32_t i = first; i < end; ++i) {
        const TriRecord& r = recs[i];
        float t, lam, mu;
        const Verdict v = test_triangle<K>(sv, r, ray, s.shear, s.shear_ready, s.best, t, lam, mu);
        if (v == Verdict::Hit && offer<K>(s, r, i, ray, t, lam, mu) && AnyHit) return true;
    }
    return false;
}

/// The lanes a ray's leaf tests broadcast it in (the scalar build tests records one by one).
#if defined(__SSE2__)
template <typename Simd>
using LeafRay = RayLanes<typename LaneTypes<Simd>::Leaf>;
template <typename Simd>
SENSORSIM_INLINE LeafRay<Simd> leaf_ray(const Ray& ray) {
    return make_ray_lanes<typename LaneTypes<Simd>::Leaf>(ray);
}
#else
template <typename Simd>
using LeafRay = int;
template <typename Simd>
SENSORSIM_INLINE int leaf_ray(const Ray&) {
    return 0;
}
#endif

/// The node test of one ray, in the variant's lanes.
template <typename Simd>
SENSORSIM_INLINE int node_test(const WideNode& n, const NodeRay& r, float t_far, float t_enter[kWidth]) {
#if defined(__SSE2__)
    return slab_test<Simd>(n, r, t_far, t_enter);
#else
    return slab_test(n, r, t_far, t_enter);
#endif
}

/// One ray's walk from the root to its closest hit (AnyHit: to any hit), depth first, nearest
/// child first; true when it hit.
template <typename Simd, bool AnyHit, Kernel K>
bool trace(const SceneView& sv, const Ray& ray, Hit& hit) {
    if (sv.empty) return false;
    const NodeRay nr = make_node_ray(ray);
    const LeafRay<Simd> lanes = leaf_ray<Simd>(ray);
    Search search;
    search.best = ray.t_max;
    Stack stack;
    uint64_t ref = 0;  // the root
    for (;;) {
        const uint32_t child = ref_index(ref), count = ref_count(ref);
        if (count == 0) {
            const WideNode& n = sv.nodes[child];
            alignas(32) float t_enter[kWidth];
            const int mask = node_test<Simd>(n, nr, search.best, t_enter);
            if (mask != 0) {
                ref = descend(n, mask, t_enter, sv.nodes, sv.records, stack);
                continue;
            }
        } else if (test_leaf<Simd, AnyHit, K>(sv, child, count, ray, lanes, search)) {  // any hit: done
            hit = search.hit;
            return true;
        }
        if (!pop_within(stack, search.best, ref)) {
            if (search.found) hit = search.hit;
            return search.found;
        }
    }
}

/// trace<Simd, false, K> for the rays l < N with valid[l] (found[l] and hits[l] of the others
/// are left as they are), one step (a node or a leaf) of each in turn: while one ray works on
/// its node, the prefetches of the others' next nodes are in flight, so the cache misses of
/// incoherent rays overlap instead of queueing. Each ray's own walk is exactly trace()'s, so
/// are its results.
template <typename Simd, Kernel K, int N>
void trace_interleaved(const SceneView& sv, const Ray* rays, const bool* valid, Hit* hits, bool* found) {
    struct Walk {
        NodeRay nr;
        LeafRay<Simd> lanes;
        Search search;
        uint64_t ref;
        Stack stack;
    };
    Walk walks[N];
    int active[N];
    int n_active = 0;
    for (int l = 0; l < N; ++l) {
        if (!valid[l] || sv.empty) continue;
        Walk& w = walks[l];
        w.nr = make_node_ray(rays[l]);
        w.lanes = leaf_ray<Simd>(rays[l]);
        w.search.best = rays[l].t_max;
        w.ref = 0;  // the root
        prefetch(sv.nodes, sv.records, 0);
        active[n_active++] = l;
    }
    while (n_active > 0) {
        for (int a = 0; a < n_active;) {
            const int l = active[a];
            Walk& w = walks[l];
            const uint32_t child = ref_index(w.ref), count = ref_count(w.ref);
            if (count == 0) {
                const WideNode& n = sv.nodes[child];
                alignas(32) float t_enter[kWidth];
                const int mask = node_test<Simd>(n, w.nr, w.search.best, t_enter);
                if (mask != 0) {
                    w.ref = descend(n, mask, t_enter, sv.nodes, sv.records, w.stack);
                    ++a;
                    continue;
                }
            } else {
                test_leaf<Simd, false, K>(sv, child, count, rays[l], w.lanes, w.search);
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

/// Writes ray i's results (or its miss values) into the requested outputs.
SENSORSIM_INLINE void write_hit(const SceneView& sv, size_t i, bool found, const Hit& hit, const HitOutputs& out) {
    if (!found) {
        if (out.t) out.t[i] = std::numeric_limits<float>::infinity();
        if (out.prim) out.prim[i] = -1;
        if (out.geom) out.geom[i] = -1;
        if (out.uv) out.uv[2 * i] = out.uv[2 * i + 1] = 0.0f;
        if (out.normal) out.normal[3 * i] = out.normal[3 * i + 1] = out.normal[3 * i + 2] = 0.0f;
        return;
    }
    const TriRecord& r = sv.records[hit.record];
    if (out.t) out.t[i] = static_cast<float>(hit.t_user);  // already a float32 value (report_distance)
    if (out.prim) out.prim[i] = static_cast<int32_t>(r.prim);
    if (out.geom) out.geom[i] = static_cast<int32_t>(r.geom);
    if (out.uv) {
        out.uv[2 * i] = hit.lam + 0.0f;  // + 0.0f: no -0.0 in results
        out.uv[2 * i + 1] = hit.mu + 0.0f;
    }
    if (out.normal) {
        const Vec3f nrm = record_normal(r);
        out.normal[3 * i] = nrm.x;
        out.normal[3 * i + 1] = nrm.y;
        out.normal[3 * i + 2] = nrm.z;
    }
}

}  // namespace
}  // namespace sensorsim
