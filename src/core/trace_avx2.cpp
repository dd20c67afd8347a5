// trace_avx2.cpp — the traversal compiled for AVX2 (with BMI1/2, LZCNT, POPCNT), used when the
// CPU has them (isa_available in scene.cpp). The same source as trace_sse2.cpp, with eight-lane
// AVX types (lanes.h) for the node tests, the leaf test (one ray against up to eight records)
// and packets of up to sixteen coherent rays; everything else is the SSE code encoded with VEX. The results are
// the same bits. On CPUs other than x86 this file compiles to nothing and the dispatch never
// asks for it.
#if defined(__x86_64__) || defined(__i386__)
#if defined(__clang__)
#define SENSORSIM_TRACE_BEGIN \
    _Pragma("clang attribute push(__attribute__((target(\"avx2,bmi,bmi2,lzcnt,popcnt\"))), apply_to = function)")
#define SENSORSIM_TRACE_END _Pragma("clang attribute pop")
#elif defined(__GNUC__)
#define SENSORSIM_TRACE_BEGIN _Pragma("GCC push_options") _Pragma("GCC target(\"avx2,bmi,bmi2,lzcnt,popcnt\")")
#define SENSORSIM_TRACE_END _Pragma("GCC pop_options")
#else
#error "an AVX2 variant needs GCC or Clang target pragmas"
#endif
#define SENSORSIM_TRACE_AVX2 1  // lanes.h: the eight-lane types
#include "trace.h"

namespace sensorsim {
namespace simd {
struct Avx2 {};
}  // namespace simd

SENSORSIM_INSTANTIATE_TRACE(simd::Avx2)
}  // namespace sensorsim
#endif
