// trace_packet.h — a packet of coherent rays (a tile or a run of a sweep or a frame) walked
// through the tree together: one frustum test a node, each leaf child checked ray by ray, and a
// leaf's records tested for every ray of the packet at once. Part of trace.h (included there
// only, inside its instruction-set region).
#pragma once

#if !defined(SENSORSIM_TRACE_BEGIN)
#error "trace_packet.h is included by trace.h only"
#endif

namespace sensorsim {
namespace {

#if defined(__SSE2__)
/// Closest hits of V::kLanes rays that share direction signs, traced as one packet in the lanes
/// of V; setup holds the same rays in lanes and their frustum (trace_rays.h). found[l] says
/// whether ray l hit; the results equal trace<false> ray by ray.
template <typename Simd, typename V, typename Setup>
void trace_packet(const SceneView& sv, const Ray* rays, const Setup& setup, Hit* hits, bool* found) {
    constexpr int W = V::kLanes;
    for (int l = 0; l < W; ++l) found[l] = false;
    if (sv.empty) return;
    const TriRecord* recs = sv.records;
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

    // Same stack discipline as trace(); a child's entry distance is the frustum's lower bound.
    Stack stack;
    uint64_t ref = 0;
    for (;;) {
        const uint32_t child = ref_index(ref), count = ref_count(ref);
        if (count == 0) {
            const WideNode& n = sv.nodes[child];
            alignas(32) float t_enter[kWidth];
            int mask = frustum_test<Simd>(n, setup.frustum, best_max, t_enter);
            // Leaves the frustum enters are checked ray by ray: testing a leaf's records
            // for the whole packet costs far more than this test of one box.
            for (int leaves = mask & leaf_mask(n); leaves; leaves &= leaves - 1) {
                const int j = __builtin_ctz(static_cast<unsigned>(leaves));
                if (!any_enters(n, j, p, best_v)) mask &= ~(1 << j);
            }
            if (mask != 0) {
                ref = descend(n, mask, t_enter, sv.nodes, recs, stack);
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
                    if ((ambiguous & (1 << l)) &&  // (rare)
                        decide_edge(sv, r, setup.whole(rays, l), shear[l], shear_ready[l], ll, mm) != Verdict::Hit)
                        continue;
                    double t_user;
                    if (beats(tt, r.prim, best[l], best_prim[l]) && accept<Kernel::Record>(r, rays[l], tt, t_user)) {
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

}  // namespace
}  // namespace sensorsim
