// bvh.h — the traversal BVH: plain data, a flat array of 32-byte nodes.
#pragma once

#include <cstdint>
#include <vector>

#include "bbox.h"

namespace sensorsim {

/// A node of the flattened binary BVH, 32 bytes; two siblings share one 64-byte cache line.
/// Internal node: count == 0, children at first and first + 1 (always an even index).
/// Leaf: records [first, first + count) in the scene's leaf-ordered record array.
struct alignas(32) BvhNode {
    float lo[3];     // 12 B  bounds, local float frame
    uint32_t first;  //  4 B
    float hi[3];     // 12 B
    uint32_t count;  //  4 B
};
static_assert(sizeof(BvhNode) == 32, "a BVH node is 32 bytes");

/// The built hierarchy. nodes[0] is the root (nodes[1] is padding so that sibling pairs start
/// at even indices); order[i] is the input index of the primitive placed at leaf position i.
struct Bvh {
    std::vector<BvhNode> nodes;
    std::vector<uint32_t> order;
    uint32_t leaves = 0;
    uint32_t max_depth = 0;
};

/// Binned SAH build parameters. Costs are relative: a leaf of n primitives costs
/// n * intersect_cost, a split traversal_cost plus the children's costs weighted by the ratio
/// of their surface areas to the parent's.
struct BuildOptions {
    int bins = 16;
    uint32_t max_leaf = 8;
    float traversal_cost = 1.0f;
    float intersect_cost = 1.0f;
    int threads = 1;
};

/// Builds a BVH over n primitives given only their bounds and centroids (the builder never
/// sees triangles). Deterministic: the same input gives the same tree at any thread count.
/// Depth is bounded (past depth 48 splits are by index, balanced), so a traversal stack of 128
/// entries can never overflow. Requires finite, non-empty bounds.
Bvh build_bvh(const std::vector<Bounds3f>& bounds, const std::vector<Vec3f>& centers, const BuildOptions& options);

}  // namespace sensorsim
