// trace.h — tracing rays through a built scene. Included only by the per-instruction-set files (trace_sse2.cpp,
// trace_avx2.cpp, trace_avx512.cpp), each of which compiles this same code for its own
// instruction set and instantiates it under its own tag type (scene.h, `simd`), so that one
// build carries every variant and the scene picks one at run time.
//
// How one source serves several instruction sets without mixing them up: every header this file
// needs is included first, with the build's baseline flags; then SENSORSIM_TRACE_BEGIN (defined
// by the including file) switches the target for the definitions that follow. Everything in the
// parts lives in an unnamed namespace and the Scene members are templates on the tag, so no function
// compiled for one instruction set can stand in for another's at link time. The lane operations
// are the same IEEE operations in every variant and nothing is contracted into fused
// multiply-adds (-ffp-contract=off), so every variant returns the same bits (tested).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>

#include "float_error.h"
#include "face_table.h"
#include "instances.h"
#include "kernel.h"
#include "parallel_for.h"
#include "ray.h"
#include "scene.h"
#include "tri_record.h"
#include "watertight.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

#if !defined(SENSORSIM_TRACE_BEGIN) || !defined(SENSORSIM_TRACE_END)
#error "trace.h is included by trace_<isa>.cpp, which defines SENSORSIM_TRACE_BEGIN and SENSORSIM_TRACE_END"
#endif

SENSORSIM_TRACE_BEGIN

#include "lanes.h"

#include "trace_nodes.h"   // the slab and frustum tests of a node's children; the stack
#include "trace_rays.h"    // a caller's rays prepared, alone or in lanes; coherence; packet setup
#include "trace_walk.h"    // one ray's walk: leaf tests, taking a hit, the walk, interleaved walks
#include "trace_packet.h"  // a packet's walk
#include "trace_grid.h"    // groups, scan order, a grid's bands and blocks: the cast's schedule

namespace sensorsim {
namespace {
/// Calls f with the kernel as a compile-time constant (std::integral_constant<Kernel, k>).
template <typename F>
SENSORSIM_INLINE void with_kernel(Kernel kernel, F&& f) {
    switch (kernel) {
        case Kernel::Record: return f(std::integral_constant<Kernel, Kernel::Record>{});
        case Kernel::RecordUnguarded: return f(std::integral_constant<Kernel, Kernel::RecordUnguarded>{});
        case Kernel::RecordAbsolute: return f(std::integral_constant<Kernel, Kernel::RecordAbsolute>{});
        case Kernel::MollerTrumbore: return f(std::integral_constant<Kernel, Kernel::MollerTrumbore>{});
        case Kernel::Watertight: return f(std::integral_constant<Kernel, Kernel::Watertight>{});
    }
}
}  // namespace

template <typename Simd, typename T>
void Scene::cast_isa(const T* origins, const T* directions, size_t n, size_t columns, double t_min, double t_max,
                     const HitOutputs& out, int threads) const {
    const SceneView sv{nodes_.data(), nodes_.empty(), records_.data(), vertices_.data(), &faces_, stats_.anchor};
    with_kernel(kernel_, [&](auto k) {
        cast_rays<Simd, decltype(k)::value>(sv, origins, directions, n, columns, t_min, t_max, out, threads);
    });
}

template <typename Simd, typename T>
void Scene::occluded_isa(const T* origins, const T* directions, size_t n, double t_min, double t_max, uint8_t* out,
                         int threads) const {
    const SceneView sv{nodes_.data(), nodes_.empty(), records_.data(), vertices_.data(), &faces_, stats_.anchor};
    with_kernel(kernel_, [&](auto k) {
        occluded_rays<Simd, decltype(k)::value>(sv, origins, directions, n, t_min, t_max, out, threads);
    });
}

}  // namespace sensorsim

#include "trace_instances.h"  // a two-level scene's instance pass (instances.h)

SENSORSIM_TRACE_END

/// The entry points a trace_<isa>.cpp instantiates for its tag (inside namespace sensorsim).
#define SENSORSIM_INSTANTIATE_TRACE(Tag)                                                                     \
    template void Scene::cast_isa<Tag, float>(const float*, const float*, size_t, size_t, double, double,     \
                                              const HitOutputs&, int) const;                                  \
    template void Scene::cast_isa<Tag, double>(const double*, const double*, size_t, size_t, double, double,  \
                                               const HitOutputs&, int) const;                                 \
    template void Scene::occluded_isa<Tag, float>(const float*, const float*, size_t, double, double, uint8_t*, \
                                                  int) const;                                                 \
    template void Scene::occluded_isa<Tag, double>(const double*, const double*, size_t, double, double,      \
                                                   uint8_t*, int) const;                                      \
    template void Instances::cast_isa<Tag>(const std::vector<PreparedMotion>&, const std::vector<TopNode>&,   \
                                           const std::vector<uint32_t>&, const double*, const double*,        \
                                           const double*, const int64_t*, size_t, double, double, double,     \
                                           double, const HitOutputs&, const InstanceOutputs&, int) const;

