// scene.h — the native scene: triangle records in leaf order, the BVH over them, and the
// side arrays the watertight fallback reads. Built once, then read-only (casts from many
// threads at once are safe).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "bvh.h"
#include "face_table.h"
#include "huge_pages.h"
#include "kernel.h"
#include "tri_record.h"
#include "watertight.h"
#include "vec.h"

namespace sensorsim {

/// The instruction sets the traversal is compiled for (trace.h, one trace_<isa>.cpp each). One
/// build carries them all; a scene uses the best the CPU has unless asked for another, and every
/// one returns the same bits.
enum class Isa : int { Sse2 = 0, Avx2 = 1, Avx512 = 2 };
/// Sse2 always (the portable baseline); Avx2 when the CPU has AVX2, BMI1/2 and POPCNT; Avx512
/// when it also has AVX-512 F, DQ, VL and BW (and the OS saves their registers).
bool isa_available(Isa isa);
Isa best_isa();
const char* isa_name(Isa isa);

/// Tag types that instantiate the traversal once per instruction set.
namespace simd {
struct Sse2;
struct Avx2;
struct Avx512;
}  // namespace simd

/// What the build kept and left out, and what the scene costs.
struct SceneStats {
    size_t triangles_in = 0;
    size_t triangles_kept = 0;
    size_t left_out_nonfinite = 0;  ///< a vertex had a NaN or an infinity
    size_t left_out_zero_area = 0;  ///< exactly zero area, or singular in float (see make_record)
    size_t nodes = 0, leaves = 0, max_depth = 0;
    size_t bytes_records = 0, bytes_nodes = 0, bytes_fallback = 0;
    Vec3d anchor{0.0, 0.0, 0.0};
    double seconds_records = 0, seconds_bvh = 0, seconds_permute = 0;  ///< build phases
};

/// Output arrays of a closest-hit cast; any pointer may be null (that output is not computed).
/// Miss values: t = +inf, ids = -1, uv = 0, normal = 0.
struct HitOutputs {
    float* t = nullptr;          // (n)
    int32_t* prim = nullptr;     // (n) global primitive id
    int32_t* geom = nullptr;     // (n)
    float* uv = nullptr;         // (n, 2)
    float* normal = nullptr;     // (n, 3)
};

class Scene {
public:
    /// vertices (nv, 3) double; faces (nf, 3) int32, every index in [0, nv) (checked by the
    /// caller); geometry (nf) int32 geometry id of each face. The anchor is the centre of the
    /// bounds of the finite vertices, in double; everything is stored relative to it in float.
    /// kernel: the ray/triangle test (kernel.h); RecordAbsolute puts the anchor at the origin.
    /// isa: the instruction set to trace with; one the CPU lacks falls back to best_isa().
    Scene(const double* vertices, size_t nv, const int32_t* faces, size_t nf, const int32_t* geometry, int threads,
          Kernel kernel = Kernel::Record, Isa isa = best_isa());

    /// Closest hit for n rays (origins, directions: (n, 3) of T in world coordinates) with
    /// t_min <= t <= t_max in units of |direction|. Deterministic at any thread count.
    /// columns > 0 says the rays are a row-major grid of that many columns (a sweep's beams x
    /// columns, a frame's rows x pixels), traced then in tiles of neighbours; 0: no grid. The
    /// results are the same either way.
    template <typename T>
    void cast(const T* origins, const T* directions, size_t n, size_t columns, double t_min, double t_max,
              const HitOutputs& out, int threads) const;

    /// Any hit within [t_min, t_max] for n rays; writes 1 or 0 per ray.
    template <typename T>
    void occluded(const T* origins, const T* directions, size_t n, double t_min, double t_max, uint8_t* out,
                  int threads) const;

    const SceneStats& stats() const { return stats_; }
    Kernel kernel() const { return kernel_; }
    Isa isa() const { return isa_; }

private:
    friend class Instances;  // a two-level scene traces its meshes' trees (instances.h)

    /// The traversal of one instruction set (trace.h; instantiated in its trace_<isa>.cpp).
    template <typename Simd, typename T>
    void cast_isa(const T* origins, const T* directions, size_t n, size_t columns, double t_min, double t_max,
                  const HitOutputs& out, int threads) const;
    template <typename Simd, typename T>
    void occluded_isa(const T* origins, const T* directions, size_t n, double t_min, double t_max, uint8_t* out,
                      int threads) const;

    PageVector<TriRecord> records_;  // leaf order
    PageVector<WideNode> nodes_;
    std::vector<Vec3f> vertices_;     // local float frame, for the watertight fallback
    FaceTable faces_;                 // the faces as given, for the watertight fallback
    SceneStats stats_;
    Kernel kernel_ = Kernel::Record;
    Isa isa_ = Isa::Sse2;
};

}  // namespace sensorsim
