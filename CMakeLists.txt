cmake_minimum_required(VERSION 3.18)
project(sensorsim_core LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(Python 3.10 COMPONENTS Interpreter Development.Module REQUIRED)
execute_process(
  COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
  OUTPUT_STRIP_TRAILING_WHITESPACE OUTPUT_VARIABLE nanobind_ROOT)
find_package(nanobind CONFIG REQUIRED)
find_package(Threads REQUIRED)

# A nanobind domain of its own lets two builds of the module load into one process, so that
# they can be timed side by side (development only; empty by default).
set(SENSORSIM_NB_DOMAIN "" CACHE STRING "nanobind domain of the _core module (A/B timing of two builds)")
if(SENSORSIM_NB_DOMAIN)
  set(_domain NB_DOMAIN ${SENSORSIM_NB_DOMAIN})
endif()
nanobind_add_module(_core NB_STATIC NOSTRIP ${_domain}
  src/bindings/core_module.cpp
  src/core/scene.cpp
  src/core/instances.cpp
  src/core/trace_sse2.cpp
  src/core/trace_avx2.cpp
  src/core/trace_avx512.cpp
  src/core/bvh_build.cpp
  src/core/measure.cpp
  src/core/ray_rows.cpp)
target_link_libraries(_core PRIVATE Threads::Threads)
# Numerics are part of the contract: IEEE semantics (NaN, inf, signed zero) and no fused
# multiply-add contraction, so that the watertight test's shared-edge values are bit-identical
# at every call site and results do not change with the instruction set. Never -ffast-math.
#
# SENSORSIM_WERROR turns the core's warnings into errors (CI builds with it on).
# SENSORSIM_SANITIZE builds the core under AddressSanitizer and UndefinedBehaviorSanitizer, at -O1
# with debug info, for CI's sanitizer run of the core tests: the interpreter is not instrumented,
# so that run preloads libasan (see .ci/run). Any UB report aborts the process, so a test run
# cannot pass with one. The numerics flags stay the same in both builds.
option(SENSORSIM_WERROR "compile the native core with -Werror" OFF)
option(SENSORSIM_SANITIZE "build the native core with ASan and UBSan (-O1 -g)" OFF)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  if(SENSORSIM_SANITIZE)
    set(_opt -O1 -g -fno-omit-frame-pointer)
  else()
    set(_opt -O3)
  endif()
  target_compile_options(_core PRIVATE ${_opt} -ffp-contract=off -fno-fast-math -Wall -Wextra)
  if(SENSORSIM_WERROR)
    target_compile_options(_core PRIVATE -Werror)
  endif()
  if(SENSORSIM_SANITIZE)
    set(_sanitize -fsanitize=address,undefined -fno-sanitize-recover=undefined)
    target_compile_options(_core PRIVATE ${_sanitize})
    target_link_options(_core PRIVATE ${_sanitize})
  endif()
elseif(SENSORSIM_WERROR OR SENSORSIM_SANITIZE)
  message(FATAL_ERROR "SENSORSIM_WERROR and SENSORSIM_SANITIZE need GCC or Clang")
endif()

if(SKBUILD)
  install(TARGETS _core LIBRARY DESTINATION sensorsim)
  # The sensor presets ship inside the package (sensorsim/configs/sensors in the wheel).
  install(DIRECTORY configs/ DESTINATION sensorsim/configs FILES_MATCHING PATTERN "*.yaml")
else()
  # Development build (cmake -S . -B build/dev): put the module beside the package sources.
  set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/sensorsim")
endif()
