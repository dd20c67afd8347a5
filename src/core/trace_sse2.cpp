// trace_sse2.cpp — the traversal for the build's baseline instruction set: SSE2 on x86-64, plain
// scalar code on other CPUs. Every CPU can run it.
#define SENSORSIM_TRACE_BEGIN
#define SENSORSIM_TRACE_END
#include "trace.h"

namespace sensorsim {
namespace simd {
struct Sse2 {};
}  // namespace simd

template void Scene::cast_isa<simd::Sse2, float>(const float*, const float*, size_t, double, double,
                                                 const HitOutputs&, int) const;
template void Scene::cast_isa<simd::Sse2, double>(const double*, const double*, size_t, double, double,
                                                  const HitOutputs&, int) const;
template void Scene::occluded_isa<simd::Sse2, float>(const float*, const float*, size_t, double, double, uint8_t*,
                                                     int) const;
template void Scene::occluded_isa<simd::Sse2, double>(const double*, const double*, size_t, double, double,
                                                      uint8_t*, int) const;
}  // namespace sensorsim
