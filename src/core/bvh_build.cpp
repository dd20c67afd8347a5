// bvh_build.cpp — binned SAH builder.
//
// I. Wald, "On fast Construction of SAH-based Bounding Volume Hierarchies", IEEE Symposium
// on Interactive Ray Tracing 2007: centroids binned into a few equal-width bins per axis, the
// surface area heuristic evaluated only at bin boundaries.
//
// The builder writes into a sparse node array whose layout is fixed by primitive counts alone
// (a node of n primitives owns 2n - 2 slots for its descendants), so subtrees can be built on
// different threads with no allocation or locking, and the tree is the same whatever the
// thread count. A final pass compacts it depth-first into the traversal array.
#include <algorithm>
#include <atomic>
#include <cstring>
#include <thread>

#include "bvh.h"

namespace sensorsim {
namespace {

constexpr int kMaxBins = 32;
constexpr uint32_t kBinnedDepthLimit = 48;  // deeper nodes split by index (balanced)
constexpr uint32_t kParallelMinPrims = 32768;

struct Bin {
    Bounds3f box;
    uint32_t count = 0;
};

struct BuildNode {
    Bounds3f box;
    uint32_t begin = 0, count = 0;  // primitive range in the index array
    uint32_t children = 0;          // slot of the left child (the right one follows it)
    bool leaf = true;
};

class Builder {
public:
    Builder(const std::vector<Bounds3f>& bounds, const std::vector<Vec3f>& centers, const BuildOptions& options)
        : bounds_(bounds), centers_(centers), opt_(options), index_(bounds.size()), nodes_(2 * bounds.size()) {
        opt_.bins = std::clamp(opt_.bins, 2, kMaxBins);
        opt_.max_leaf = std::max<uint32_t>(opt_.max_leaf, 1);
        for (size_t i = 0; i < index_.size(); ++i) index_[i] = static_cast<uint32_t>(i);
        spare_threads_ = std::max(opt_.threads, 1) - 1;
    }

    Bvh run() {
        build(0, 0, static_cast<uint32_t>(index_.size()), 2, 0);
        Bvh bvh;
        bvh.nodes.reserve(2 * leaves_.load() + 2);
        bvh.nodes.push_back({});
        bvh.nodes.push_back({});  // padding: sibling pairs start at even indices
        flatten(0, 0, bvh.nodes);
        bvh.order = std::move(index_);
        bvh.leaves = leaves_.load();
        bvh.max_depth = max_depth_.load();
        return bvh;
    }

private:
    // Builds the node in `slot` over index_[begin, end); its descendants go to slots from `region`.
    void build(uint32_t slot, uint32_t begin, uint32_t end, uint32_t region, uint32_t depth) {
        const uint32_t n = end - begin;
        Bounds3f box, cbox;
        for (uint32_t i = begin; i < end; ++i) {
            box.extend(bounds_[index_[i]]);
            cbox.extend(centers_[index_[i]]);
        }
        BuildNode& node = nodes_[slot];
        node.box = box;
        node.begin = begin;
        node.count = n;
        node.leaf = true;
        update_max(max_depth_, depth);
        if (n == 1) return make_leaf();

        uint32_t mid = begin;
        bool split = false;
        if (depth < kBinnedDepthLimit) split = sah_split(begin, end, box, cbox, mid);
        if (!split && n <= opt_.max_leaf) return make_leaf();
        if (!split || mid == begin || mid == end) mid = index_split(begin, end, cbox);
        node.leaf = false;
        node.children = region;

        const uint32_t left_n = mid - begin;
        const uint32_t left_region = region + 2, right_region = region + 2 * left_n;
        if (n >= kParallelMinPrims && take_thread()) {
            std::thread right([&] { build(region + 1, mid, end, right_region, depth + 1); });
            build(region, begin, mid, left_region, depth + 1);
            right.join();
            spare_threads_.fetch_add(1);
        } else {
            build(region, begin, mid, left_region, depth + 1);
            build(region + 1, mid, end, right_region, depth + 1);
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
    // split separates the centroids). On true, index_[begin, mid) and [mid, end) are the sides.
    bool sah_split(uint32_t begin, uint32_t end, const Bounds3f& box, const Bounds3f& cbox, uint32_t& mid) {
        const int bins = opt_.bins;
        Bin bin[3][kMaxBins];
        float scale[3];
        bool usable[3];
        for (int a = 0; a < 3; ++a) {
            const float extent = cbox.hi[a] - cbox.lo[a];
            usable[a] = extent > 0.0f;
            scale[a] = usable[a] ? static_cast<float>(bins) / extent : 0.0f;
        }
        if (!usable[0] && !usable[1] && !usable[2]) return false;
        for (uint32_t i = begin; i < end; ++i) {
            const uint32_t p = index_[i];
            const Vec3f c = centers_[p];
            for (int a = 0; a < 3; ++a) {
                if (!usable[a]) continue;
                Bin& b = bin[a][bin_of(c[a], cbox.lo[a], scale[a], bins)];
                b.box.extend(bounds_[p]);
                ++b.count;
            }
        }
        // Costs are kept multiplied by the parent's area, so a flat parent (area 0) needs no division.
        const float area = box.half_area();
        const uint32_t n = end - begin;
        float best_cost = opt_.intersect_cost * static_cast<float>(n) * area;  // the leaf
        int best_axis = -1, best_split = 0;
        for (int a = 0; a < 3; ++a) {
            if (!usable[a]) continue;
            float right_cost[kMaxBins];
            Bounds3f acc;
            uint32_t count = 0;
            for (int b = bins - 1; b > 0; --b) {
                acc.extend(bin[a][b].box);
                count += bin[a][b].count;
                right_cost[b] = acc.half_area() * static_cast<float>(count);
            }
            acc = Bounds3f{};
            count = 0;
            for (int b = 1; b < bins; ++b) {
                acc.extend(bin[a][b - 1].box);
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
        const float lo = cbox.lo[a], s = scale[a];
        uint32_t* first = index_.data() + begin;
        uint32_t* m = std::partition(first, index_.data() + end, [&](uint32_t p) {
            return bin_of(centers_[p][a], lo, s, bins) < best_split;
        });
        mid = static_cast<uint32_t>(m - index_.data());
        return true;
    }

    // Balanced split at the median centroid of the widest axis (deterministic: ties by index).
    uint32_t index_split(uint32_t begin, uint32_t end, const Bounds3f& cbox) {
        const Vec3f e = cbox.extent();
        const int a = (e.x >= e.y && e.x >= e.z) ? 0 : (e.y >= e.z ? 1 : 2);
        const uint32_t mid = begin + (end - begin) / 2;
        std::nth_element(index_.data() + begin, index_.data() + mid, index_.data() + end, [&](uint32_t p, uint32_t q) {
            const float cp = centers_[p][a], cq = centers_[q][a];
            return cp < cq || (cp == cq && p < q);
        });
        return mid;
    }

    // Depth-first copy of the sparse tree into `out`, sibling pairs adjacent.
    void flatten(uint32_t slot, uint32_t out_index, std::vector<BvhNode>& out) const {
        const BuildNode& b = nodes_[slot];
        BvhNode node;
        std::memcpy(node.lo, &b.box.lo, sizeof node.lo);
        std::memcpy(node.hi, &b.box.hi, sizeof node.hi);
        if (b.leaf) {
            node.first = b.begin;
            node.count = b.count;
            out[out_index] = node;
            return;
        }
        const uint32_t pair = static_cast<uint32_t>(out.size());
        node.first = pair;
        node.count = 0;
        out[out_index] = node;
        out.push_back({});
        out.push_back({});
        flatten(b.children, pair, out);
        flatten(b.children + 1, pair + 1, out);
    }

    const std::vector<Bounds3f>& bounds_;
    const std::vector<Vec3f>& centers_;
    BuildOptions opt_;
    std::vector<uint32_t> index_;
    std::vector<BuildNode> nodes_;
    std::atomic<int> spare_threads_{0};
    std::atomic<uint32_t> leaves_{0};
    std::atomic<uint32_t> max_depth_{0};
};

}  // namespace

Bvh build_bvh(const std::vector<Bounds3f>& bounds, const std::vector<Vec3f>& centers, const BuildOptions& options) {
    Builder builder(bounds, centers, options);
    return builder.run();
}

}  // namespace sensorsim
