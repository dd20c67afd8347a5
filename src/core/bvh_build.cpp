// bvh_build.cpp — binned SAH builder, then a collapse of the binary tree into wide nodes.
//
// I. Wald, "On fast Construction of SAH-based Bounding Volume Hierarchies", IEEE Symposium
// on Interactive Ray Tracing 2007: centroids binned into a few equal-width bins per axis, the
// surface area heuristic evaluated only at bin boundaries. The primitive references themselves
// (bounds + id, 32 bytes) are partitioned in place, so every pass reads memory in order.
//
// The binary tree goes into a sparse array whose layout is fixed by primitive counts alone (a
// node of n primitives owns 2n - 2 slots for its descendants), so subtrees are built on
// different threads with no allocation or locking, and the tree is the same whatever the
// thread count. The collapse then pulls, for each wide node, the up to kWidth descendants that
// cover the binary tree best: repeatedly open the inner child of largest surface area
// (as in Embree's and tinybvh's wide BVHs).
#include <algorithm>
#include <atomic>
#include <cstring>
#include <memory>
#include <thread>
#include <limits>
#include <type_traits>

#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

#include "bvh.h"

namespace sensorsim {
namespace {

constexpr int kMaxBins = 16;
constexpr uint32_t kBinnedDepthLimit = 48;  // deeper nodes split by index (balanced)
constexpr uint32_t kParallelMinPrims = 16384;
constexpr uint32_t kAllAxesBelow = 4096;  // nodes this small are binned on all three axes

/// A primitive reference: its bounds and its input index, 32 bytes, laid out so that lo and
/// hi each fill one 16-byte SIMD register (the id and the padding ride along, ignored).
struct alignas(16) PrimRef {
    Vec3f lo;
    uint32_t id;
    Vec3f hi;
    uint32_t pad;
    /// Twice the centroid (the factor 1/2 is irrelevant to binning and costs a multiply).
    float center2(int a) const { return lo[a] + hi[a]; }
};
static_assert(sizeof(PrimRef) == 32, "a primitive reference is 32 bytes");

// A bin is plain data with no initialisers, so an array of them on the stack costs nothing
// until the bins actually used are reset. It holds the bounds of its primitives and of their
// (doubled) centroids, each four floats wide (the fourth lane is junk), so that adding a
// primitive is a few SIMD operations; the chosen split's bins then give both children their
// bounds, and a child never makes a pass of its own to find them.
struct alignas(16) Bin {
    float lo[4], hi[4], clo[4], chi[4];
    uint32_t count;
    void reset() {
        for (int i = 0; i < 4; ++i) {
            lo[i] = clo[i] = std::numeric_limits<float>::infinity();
            hi[i] = chi[i] = -std::numeric_limits<float>::infinity();
        }
        count = 0;
    }
    void add(const PrimRef& p) {
#if defined(__SSE2__)
        const __m128 l = _mm_load_ps(&p.lo.x);
        const __m128 h = _mm_load_ps(&p.hi.x);
        const __m128 c = _mm_add_ps(l, h);  // lanes 0-2: center2(0..2)
        _mm_store_ps(lo, _mm_min_ps(_mm_load_ps(lo), l));
        _mm_store_ps(hi, _mm_max_ps(_mm_load_ps(hi), h));
        _mm_store_ps(clo, _mm_min_ps(_mm_load_ps(clo), c));
        _mm_store_ps(chi, _mm_max_ps(_mm_load_ps(chi), c));
#else
        for (int i = 0; i < 3; ++i) {
            lo[i] = std::min(lo[i], p.lo[i]);
            hi[i] = std::max(hi[i], p.hi[i]);
            clo[i] = std::min(clo[i], p.center2(i));
            chi[i] = std::max(chi[i], p.center2(i));
        }
#endif
        ++count;
    }
    Bounds3f box() const { return bounds(lo, hi); }
    Bounds3f centroids() const { return bounds(clo, chi); }
    static Bounds3f bounds(const float* l, const float* h) {
        Bounds3f b;
        b.lo = {l[0], l[1], l[2]};
        b.hi = {h[0], h[1], h[2]};
        return b;
    }
};

/// The bounds of one side of a split: of its primitives and of their doubled centroids.
struct SideBounds {
    Bounds3f box, centroids;
};
static_assert(std::is_trivially_default_constructible<Bin>::value, "bins live uninitialised on the stack");

// A node of the binary build tree. Plain data without initialisers: the sparse array of 2n
// slots is allocated uninitialised (read only after build() wrote them), on 2 MiB pages like
// every large scratch array of the build: faulting in 4 KiB pages one by one took a quarter of
// a 2M-triangle build's time on the virtual machines this runs on.
struct BuildNode {
    Vec3f lo, hi;
    uint32_t begin, count;  // primitive range
    uint32_t children;      // slot of the left child (the right one follows it)
    bool leaf;
    Bounds3f box() const {
        Bounds3f b;
        b.lo = lo;
        b.hi = hi;
        return b;
    }
};
static_assert(std::is_trivially_default_constructible<BuildNode>::value, "build nodes are allocated uninitialised");

class Builder {
public:
    Builder(const PageVector<Bounds3f>& bounds, const BuildOptions& options)
        : opt_(options), refs_(bounds.size()), nodes_(HugePageAllocator<BuildNode>().allocate(2 * bounds.size())) {
        opt_.bins = std::clamp(opt_.bins, 2, kMaxBins);
        opt_.max_leaf = std::max<uint32_t>(opt_.max_leaf, 1);
        for (size_t i = 0; i < bounds.size(); ++i)
            refs_[i] = {bounds[i].lo, static_cast<uint32_t>(i), bounds[i].hi, 0};
        spare_threads_ = std::max(opt_.threads, 1) - 1;
    }

    Bvh run() {
        build(0, 0, static_cast<uint32_t>(refs_.size()), 2, 0);
        Bvh bvh;
        // At most one wide node a leaf (each has two children or more): no regrowth while
        // collapsing; then the exact size, so that no spare capacity is left resident.
        bvh.nodes.reserve(leaves_.load() + 1);
        collapse(0, bvh.nodes);
        bvh.nodes.shrink_to_fit();
        bvh.order.resize(refs_.size());
        for (size_t i = 0; i < refs_.size(); ++i) bvh.order[i] = refs_[i].id;
        bvh.leaves = wide_leaves_;
        bvh.max_depth = max_depth_.load();
        return bvh;
    }

private:
    // Builds the node in `slot` over refs_[begin, end); its descendants go to slots from `region`.
    // `known`: the range's bounds when the parent's bins gave them (else one pass finds them).
    void build(uint32_t slot, uint32_t begin, uint32_t end, uint32_t region, uint32_t depth,
               const SideBounds* known = nullptr) {
        const uint32_t n = end - begin;
        Bounds3f box, cbox;
        if (known != nullptr) {
            box = known->box;
            cbox = known->centroids;
        } else {
            for (uint32_t i = begin; i < end; ++i) {
                const PrimRef& p = refs_[i];
                box.lo = {std::min(box.lo.x, p.lo.x), std::min(box.lo.y, p.lo.y), std::min(box.lo.z, p.lo.z)};
                box.hi = {std::max(box.hi.x, p.hi.x), std::max(box.hi.y, p.hi.y), std::max(box.hi.z, p.hi.z)};
                cbox.extend(Vec3f{p.center2(0), p.center2(1), p.center2(2)});
            }
        }
        BuildNode& node = nodes_[slot];
        node.lo = box.lo;
        node.hi = box.hi;
        node.begin = begin;
        node.count = n;
        node.leaf = true;
        update_max(max_depth_, depth);
        if (n == 1) return make_leaf();

        uint32_t mid = begin;
        bool split = false;
        SideBounds sides[2];
        if (depth < kBinnedDepthLimit) split = sah_split(begin, end, box, cbox, mid, sides);
        if (!split && n <= opt_.max_leaf) return make_leaf();
        const bool binned = split && mid != begin && mid != end;
        if (!binned) mid = index_split(begin, end, cbox);
        node.leaf = false;
        node.children = region;

        const uint32_t left_n = mid - begin;
        const uint32_t left_region = region + 2, right_region = region + 2 * left_n;
        const SideBounds* left = binned ? &sides[0] : nullptr;
        const SideBounds* right_side = binned ? &sides[1] : nullptr;
        if (n >= kParallelMinPrims && take_thread()) {
            std::thread right([&] { build(region + 1, mid, end, right_region, depth + 1, right_side); });
            build(region, begin, mid, left_region, depth + 1, left);
            right.join();
            spare_threads_.fetch_add(1);
        } else {
            build(region, begin, mid, left_region, depth + 1, left);
            build(region + 1, mid, end, right_region, depth + 1, right_side);
        }
    }

    void make_leaf() { leaves_.fetch_add(1, std::memory_order_relaxed); }

    bool take_thread() {
        int spare = spare_threads_.load();
        while (spare > 0)
            if (spare_threads_.compare_exchange_weak(spare, spare - 1)) return true;
        return false;
    }

    static void update_max(std::atomic<uint32_t>& m, uint32_t v) {
        uint32_t cur = m.load(std::memory_order_relaxed);
        while (v > cur && !m.compare_exchange_weak(cur, v)) {
        }
    }

    static int bin_of(float c, float lo, float scale, int bins) {
        const int b = static_cast<int>((c - lo) * scale);
        return std::min(std::max(b, 0), bins - 1);
    }

    // Chooses the cheapest SAH split over all axes; returns false when a leaf is cheaper (or no
    // split separates the centroids). On true, refs_[begin, mid) and [mid, end) are the sides,
    // and `sides` their bounds (from the bins of the chosen axis).
    bool sah_split(uint32_t begin, uint32_t end, const Bounds3f& box, const Bounds3f& cbox, uint32_t& mid,
                   SideBounds sides[2]) {
        const uint32_t n = end - begin;
        // Fewer bins for small nodes: their setup would cost more than the binning itself.
        const int bins = std::min<int>(opt_.bins, std::max<int>(2, static_cast<int>(n)));
        Bin bin[3][kMaxBins];  // only the first `bins` of each axis are used (and reset here)
        float scale[3];
        bool usable[3];
        // Large nodes are binned along the widest centroid axis only (as pbrt-v4 does): a third
        // of the binning work where it is most of the build; small nodes try all three axes.
        const Vec3f ce = cbox.extent();
        const int widest = (ce.x >= ce.y && ce.x >= ce.z) ? 0 : (ce.y >= ce.z ? 1 : 2);
        const bool all_axes = n <= kAllAxesBelow;
        for (int a = 0; a < 3; ++a) {
            const float extent = cbox.hi[a] - cbox.lo[a];
            usable[a] = extent > 0.0f && (all_axes || a == widest);
            scale[a] = usable[a] ? static_cast<float>(bins) / extent : 0.0f;
            for (int b = 0; b < bins; ++b) bin[a][b].reset();
        }
        if (!usable[0] && !usable[1] && !usable[2]) return false;
        for (uint32_t i = begin; i < end; ++i) {
            const PrimRef& p = refs_[i];
            for (int a = 0; a < 3; ++a)
                if (usable[a]) bin[a][bin_of(p.center2(a), cbox.lo[a], scale[a], bins)].add(p);
        }
        // Costs are kept multiplied by the parent's area, so a flat parent (area 0) needs no division.
        const float area = box.half_area();
        float best_cost = opt_.intersect_cost * static_cast<float>(n) * area;  // the leaf
        int best_axis = -1, best_split = 0;
        for (int a = 0; a < 3; ++a) {
            if (!usable[a]) continue;
            float right_cost[kMaxBins];
            Bounds3f acc;
            uint32_t count = 0;
            for (int b = bins - 1; b > 0; --b) {
                acc.extend(bin[a][b].box());
                count += bin[a][b].count;
                right_cost[b] = acc.half_area() * static_cast<float>(count);
            }
            acc = Bounds3f{};
            count = 0;
            for (int b = 1; b < bins; ++b) {
                acc.extend(bin[a][b - 1].box());
                count += bin[a][b - 1].count;
                if (count == 0 || count == n) continue;
                const float cost = opt_.traversal_cost * area +
                                   opt_.intersect_cost * (acc.half_area() * static_cast<float>(count) + right_cost[b]);
                if (cost < best_cost || (best_axis < 0 && n > opt_.max_leaf)) {
                    best_cost = cost;
                    best_axis = a;
                    best_split = b;
                }
            }
        }
        if (best_axis < 0) return false;
        const int a = best_axis;
        sides[0] = sides[1] = SideBounds{};
        for (int b = 0; b < bins; ++b) {
            SideBounds& side = sides[b < best_split ? 0 : 1];
            side.box.extend(bin[a][b].box());
            side.centroids.extend(bin[a][b].centroids());
        }
        const float lo = cbox.lo[a], s = scale[a];
        PrimRef* m = std::partition(refs_.data() + begin, refs_.data() + end, [&](const PrimRef& p) {
            return bin_of(p.center2(a), lo, s, bins) < best_split;
        });
        mid = static_cast<uint32_t>(m - refs_.data());
        return true;
    }

    // Balanced split at the median centroid of the widest axis (deterministic: ties by id).
    uint32_t index_split(uint32_t begin, uint32_t end, const Bounds3f& cbox) {
        const Vec3f e = cbox.extent();
        const int a = (e.x >= e.y && e.x >= e.z) ? 0 : (e.y >= e.z ? 1 : 2);
        const uint32_t mid = begin + (end - begin) / 2;
        std::nth_element(refs_.data() + begin, refs_.data() + mid, refs_.data() + end,
                         [&](const PrimRef& p, const PrimRef& q) {
                             const float cp = p.center2(a), cq = q.center2(a);
                             return cp < cq || (cp == cq && p.id < q.id);
                         });
        return mid;
    }

    // Emits the wide node standing for the binary subtree at `slot`; returns its index.
    // A binary subtree of at most opt_.collapse_leaf primitives becomes one leaf of the wide
    // tree (its primitives are one contiguous range): the SIMD leaf test covers that many
    // records in one or two groups, and the small wide nodes it would otherwise make are
    // mostly empty slots.
    bool wide_leaf(const BuildNode& k) const { return k.leaf || k.count <= opt_.collapse_leaf; }

    uint32_t collapse(uint32_t slot, PageVector<WideNode>& out) {
        uint32_t kids[kWidth];
        int n = 0;
        const BuildNode& root = nodes_[slot];
        if (wide_leaf(root)) {
            kids[n++] = slot;  // a whole scene in one leaf: a root with a single child
        } else {
            kids[n++] = root.children;
            kids[n++] = root.children + 1;
            while (n < kWidth) {
                int open = -1;
                float open_area = -1.0f;
                for (int j = 0; j < n; ++j) {
                    const BuildNode& k = nodes_[kids[j]];
                    if (!wide_leaf(k) && k.box().half_area() > open_area) {
                        open = j;
                        open_area = k.box().half_area();
                    }
                }
                if (open < 0) break;
                const uint32_t c = nodes_[kids[open]].children;
                kids[open] = c;
                kids[n++] = c + 1;
            }
        }
        const uint32_t index = static_cast<uint32_t>(out.size());
        out.push_back(empty_node());
        for (int j = 0; j < n; ++j) {
            const BuildNode& k = nodes_[kids[j]];
            const bool leaf = wide_leaf(k);
            if (leaf) ++wide_leaves_;
            const uint32_t child = leaf ? k.begin : collapse(kids[j], out);
            WideNode& w = out[index];  // re-fetched: collapse() may have grown `out`
            w.lo_x[j] = k.lo.x;
            w.lo_y[j] = k.lo.y;
            w.lo_z[j] = k.lo.z;
            w.hi_x[j] = k.hi.x;
            w.hi_y[j] = k.hi.y;
            w.hi_z[j] = k.hi.z;
            w.ref[j] = make_ref(child, leaf ? k.count : 0);
        }
        return index;
    }

    static WideNode empty_node() {
        WideNode w;
        const Bounds3f empty;
        for (int j = 0; j < kWidth; ++j) {
            w.lo_x[j] = empty.lo.x;
            w.lo_y[j] = empty.lo.y;
            w.lo_z[j] = empty.lo.z;
            w.hi_x[j] = empty.hi.x;
            w.hi_y[j] = empty.hi.y;
            w.hi_z[j] = empty.hi.z;
            w.ref[j] = 0;
        }
        return w;
    }

    struct FreeNodes {
        void operator()(BuildNode* p) const { HugePageAllocator<BuildNode>().deallocate(p, 0); }
    };

    BuildOptions opt_;
    PageVector<PrimRef> refs_;
    std::unique_ptr<BuildNode[], FreeNodes> nodes_;
    std::atomic<int> spare_threads_{0};
    std::atomic<uint32_t> leaves_{0};  // of the binary build tree
    uint32_t wide_leaves_ = 0;         // of the wide tree
    std::atomic<uint32_t> max_depth_{0};
};

}  // namespace

Bvh build_bvh(const PageVector<Bounds3f>& bounds, const BuildOptions& options) {
    Builder builder(bounds, options);
    return builder.run();
}

}  // namespace sensorsim
