// A compile-only check, run by .ci/run: the traversal's portable scalar path (what trace_sse2.cpp
// builds on a CPU without SSE2, e.g. ARM) compiles, warning-free, although no machine of CI's
// runs it. SSE2 is switched off for trace.h by undefining the compiler's macro after the system
// headers are in; the instantiations below are those of SENSORSIM_INSTANTIATE_TRACE.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#include <utility>

#undef __SSE2__
#define SENSORSIM_TRACE_BEGIN
#define SENSORSIM_TRACE_END
#include "trace.h"

namespace sensorsim {
namespace simd {
struct Scalar {};
}  // namespace simd

SENSORSIM_INSTANTIATE_TRACE(simd::Scalar)
}  // namespace sensorsim
