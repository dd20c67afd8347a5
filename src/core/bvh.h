// bvh.h — the traversal BVH: plain data, a flat array of wide nodes.
#pragma once

#include <cstdint>
#include <vector>

#include "bbox.h"
#include "huge_pages.h"

namespace sensorsim {

/// Children per node of the traversal BVH.
constexpr int kWidth = 4;  // 8 (two SSE halves) measured no faster on 2M triangles, with 16% more bytes

/// A wide node, 128 bytes for 4 children (two cache lines), its children's boxes stored by
/// axis so that SIMD slab tests cover them four at a time (see slab_test in trace.h).
/// Child j is ref[j] = index | count << 32: count == 0 -> index is an inner node's (or the
/// slot is empty: an empty slot has lo = +inf, hi = -inf and can never be entered); count > 0
/// -> a leaf, records [index, index + count) of the scene's leaf-ordered record array. One
/// 64-bit word is what the traversal stack holds, so a child is pushed without repacking.
struct alignas(64) WideNode {
    float lo_x[kWidth], hi_x[kWidth];  // 32 B
    float lo_y[kWidth], hi_y[kWidth];  // 32 B
    float lo_z[kWidth], hi_z[kWidth];  // 32 B
    uint64_t ref[kWidth];              // 32 B
};
constexpr uint64_t make_ref(uint32_t index, uint32_t count) {
    return static_cast<uint64_t>(index) | (static_cast<uint64_t>(count) << 32);
}
constexpr uint32_t ref_index(uint64_t ref) { return static_cast<uint32_t>(ref); }
constexpr uint32_t ref_count(uint64_t ref) { return static_cast<uint32_t>(ref >> 32); }
static_assert(sizeof(WideNode) == 32 * kWidth, "a wide BVH node is 32 bytes per child");

/// The built hierarchy. nodes[0] is the root; order[i] is the input index of the primitive
/// placed at leaf position i (records are permuted into this order after the build).
struct Bvh {
    PageVector<WideNode> nodes;
    std::vector<uint32_t> order;
    uint32_t leaves = 0;
    uint32_t max_depth = 0;  ///< of the binary build tree
};

/// Binned SAH build parameters. Costs are relative: a leaf of n primitives costs
/// n * intersect_cost, a split traversal_cost plus the children's costs weighted by the ratio
/// of their surface areas to the parent's.
struct BuildOptions {
    int bins = 16;
    uint32_t max_leaf = 8;
    // 4: with leaf records prefetched, as fast as 2 on the 2M-triangle terrain and the street
    // (within the machine's noise, 1 thread, interleaved runs), with leaves of 6.6 instead of
    // 3.2 triangles on average: 74 instead of 87 bytes per triangle in all.
    float traversal_cost = 4.0f;
    float intersect_cost = 1.0f;
    int threads = 1;
};

/// Builds a BVH over n >= 1 primitives given only their bounds (finite, non-empty; the builder
/// never sees triangles). Deterministic: the same input gives the same tree at any thread count.
/// The binary build tree's depth is bounded (past depth 48 splits are by index, balanced), so
/// the wide tree is at most 80 levels deep and a traversal stack of 256 entries cannot overflow.
Bvh build_bvh(const std::vector<Bounds3f>& bounds, const BuildOptions& options);

}  // namespace sensorsim
