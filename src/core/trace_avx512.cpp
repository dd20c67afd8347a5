// trace_avx512.cpp — the traversal compiled for AVX-512 (F, DQ, VL, BW, with AVX2, BMI1/2,
// LZCNT, POPCNT), used when the CPU has them (isa_available in scene.cpp). The same source as
// trace_avx2.cpp, except that a packet of sixteen coherent rays is one AVX-512 register (F16 in
// lanes.h, its comparisons in mask registers) instead of two AVX ones. The results are the same
// bits. On CPUs other than x86 this file compiles to nothing and the dispatch never asks for it.
#if defined(__x86_64__) || defined(__i386__)
#if defined(__clang__)
#define SENSORSIM_TRACE_BEGIN \
    _Pragma("clang attribute push(__attribute__((target(\"avx2,bmi,bmi2,lzcnt,popcnt,avx512f,avx512dq,avx512vl,avx512bw\"))), apply_to = function)")
#define SENSORSIM_TRACE_END _Pragma("clang attribute pop")
#elif defined(__GNUC__)
#define SENSORSIM_TRACE_BEGIN \
    _Pragma("GCC push_options") _Pragma("GCC target(\"avx2,bmi,bmi2,lzcnt,popcnt,avx512f,avx512dq,avx512vl,avx512bw\")")
#define SENSORSIM_TRACE_END _Pragma("GCC pop_options")
#else
#error "an AVX-512 variant needs GCC or Clang target pragmas"
#endif
#define SENSORSIM_TRACE_AVX2 1    // lanes.h: the eight-lane types
#define SENSORSIM_TRACE_AVX512 1  // lanes.h: the sixteen-lane packet type
#include "trace.h"

namespace sensorsim {
namespace simd {
struct Avx512 {};
}  // namespace simd

SENSORSIM_INSTANTIATE_TRACE(simd::Avx512)
}  // namespace sensorsim
#endif
