// trace_sse2.cpp — the traversal for the build's baseline instruction set: SSE2 on x86-64, plain
// scalar code on other CPUs. Every CPU can run it.
#define SENSORSIM_TRACE_BEGIN
#define SENSORSIM_TRACE_END
#include "trace.h"

namespace sensorsim {
namespace simd {
struct Sse2 {};
}  // namespace simd

SENSORSIM_INSTANTIATE_TRACE(simd::Sse2)
}  // namespace sensorsim
