// bvh.h — the traversal BVH: plain data, a flat array of wide nodes.
#pragma once

#include <cstdint>
#include <vector>

#include "bbox.h"
#include "huge_pages.h"

namespace sensorsim {

/// Children per node of the traversal BVH. 8: one AVX slab test covers a node (two SSE tests
/// in the baseline variant), and a shallower tree than with 4 costs fewer bytes
/// (docs/decisions.md has the measurements).
constexpr int kWidth = 8;

/// A wide node, 256 bytes for 8 children (four cache lines), its children's boxes stored by
/// axis so that SIMD slab tests cover them together (see slab_test in trace.h).
/// Child j is ref[j] = index | count << 32: count == 0 -> index is an inner node's (or the
/// slot is empty: an empty slot has lo = +inf, hi = -inf and can never be entered); count > 0
/// -> a leaf, records [index, index + count) of the scene's leaf-ordered record array. One
/// 64-bit word is what the traversal stack holds, so a child is pushed without repacking.
struct alignas(64) WideNode {
    float lo_x[kWidth], hi_x[kWidth];  // 64 B
    float lo_y[kWidth], hi_y[kWidth];  // 64 B
    float lo_z[kWidth], hi_z[kWidth];  // 64 B
    uint64_t ref[kWidth];              // 64 B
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
    PageVector<uint32_t> order;
    uint32_t leaves = 0;
    uint32_t max_depth = 0;  ///< of the binary build tree
};

/// Binned SAH build parameters. Costs are relative: a leaf of n primitives costs
/// n * intersect_cost, a split traversal_cost plus the children's costs weighted by the ratio
/// of their surface areas to the parent's.
struct BuildOptions {
    int bins = 16;
    // Small leaves: fewer records tested a leaf, for a few more bytes of nodes a triangle
    // (docs/decisions.md).
    uint32_t max_leaf = 6;
    // High enough that the SAH keeps leaves of several records: with leaf records prefetched,
    // larger leaves cost no speed and save bytes (docs/decisions.md).
    float traversal_cost = 4.0f;
    float intersect_cost = 1.0f;
    int threads = 1;
    // Binary subtrees of at most this many primitives become one leaf of the wide tree
    // (bvh_build.cpp). Small, because packets test a leaf record by record: a large leaf costs
    // them every record (docs/decisions.md).
    uint32_t collapse_leaf = 4;
};

/// Builds a BVH over n >= 1 primitives given only their bounds (finite, non-empty; the builder
/// never sees triangles). Deterministic: the same input gives the same tree at any thread count.
/// The binary build tree's depth is bounded (past depth 48 splits are by index, balanced), so
/// the wide tree is at most 80 levels deep and a traversal stack of 576 entries (7 pending children a level) cannot overflow.
Bvh build_bvh(const PageVector<Bounds3f>& bounds, const BuildOptions& options);

}  // namespace sensorsim
