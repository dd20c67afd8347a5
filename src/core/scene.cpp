// scene.cpp — building the native scene and tracing rays through it.
#include "scene.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "parallel_for.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace sensorsim {
namespace {

constexpr size_t kBuildChunk = 4096;

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

Scene::Scene(const double* vertices, size_t nv, const int32_t* faces, size_t nf, const int32_t* geometry, int threads,
             Kernel kernel, Isa isa)
    : kernel_(kernel), isa_(isa_available(isa) ? isa : best_isa()) {
    auto clock = std::chrono::steady_clock::now();
    stats_.triangles_in = nf;
    // Anchor: centre of the finite vertices' bounds, in double.
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (size_t i = 0; i < nv; ++i) {
        const double* v = vertices + 3 * i;
        if (!(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]))) continue;
        for (int a = 0; a < 3; ++a) {
            lo[a] = std::min(lo[a], v[a]);
            hi[a] = std::max(hi[a], v[a]);
        }
    }
    Vec3d anchor{0.0, 0.0, 0.0};
    if (lo[0] <= hi[0] && kernel != Kernel::RecordAbsolute)
        anchor = {0.5 * lo[0] + 0.5 * hi[0], 0.5 * lo[1] + 0.5 * hi[1], 0.5 * lo[2] + 0.5 * hi[2]};
    stats_.anchor = anchor;

    vertices_.resize(nv);
    parallel_for(nv, threads, kBuildChunk, [&](size_t b, size_t e) {
        for (size_t i = b; i < e; ++i) {
            const double* v = vertices + 3 * i;
            vertices_[i] = {static_cast<float>(v[0] - anchor.x), static_cast<float>(v[1] - anchor.y),
                            static_cast<float>(v[2] - anchor.z)};
        }
    });
    faces_.assign(faces, nf, nv);

    // Records in input order, from the same float vertices the fallback reads.
    PageVector<TriRecord> records(nf);
    std::vector<uint8_t> status(nf);
    parallel_for(nf, threads, kBuildChunk, [&](size_t b, size_t e) {
        for (size_t i = b; i < e; ++i) {
            const int32_t* f = faces + 3 * i;
            const Vec3d a = static_cast<Vec3d>(vertices_[f[0]]);
            const Vec3d bb = static_cast<Vec3d>(vertices_[f[1]]);
            const Vec3d c = static_cast<Vec3d>(vertices_[f[2]]);
            status[i] = static_cast<uint8_t>(make_record(a, bb, c, static_cast<uint32_t>(i),
                                                         static_cast<uint32_t>(geometry[i]), records[i]));
        }
    });
    PageVector<uint32_t> kept;
    kept.reserve(nf);
    for (size_t i = 0; i < nf; ++i) {
        switch (static_cast<RecordStatus>(status[i])) {
            case RecordStatus::Ok: kept.push_back(static_cast<uint32_t>(i)); break;
            case RecordStatus::NonFinite: ++stats_.left_out_nonfinite; break;
            case RecordStatus::ZeroArea: ++stats_.left_out_zero_area; break;
        }
    }
    stats_.triangles_kept = kept.size();

    if (!kept.empty()) {
        PageVector<Bounds3f> bounds(kept.size());
        parallel_for(kept.size(), threads, kBuildChunk, [&](size_t b, size_t e) {
            for (size_t i = b; i < e; ++i) {
                const int32_t* f = faces + 3 * static_cast<size_t>(kept[i]);
                Bounds3f box;
                box.extend(vertices_[f[0]]);
                box.extend(vertices_[f[1]]);
                box.extend(vertices_[f[2]]);
                bounds[i] = box;
            }
        });
        stats_.seconds_records = seconds_since(clock);
        clock = std::chrono::steady_clock::now();
        BuildOptions options;
        options.threads = threads;
        Bvh bvh = build_bvh(bounds, options);
        stats_.seconds_bvh = seconds_since(clock);
        clock = std::chrono::steady_clock::now();
        nodes_ = std::move(bvh.nodes);
        // Seven zero records of padding: a leaf's last group of eight may read past its end.
        records_.assign(kept.size() + 7, TriRecord{});
        parallel_for(kept.size(), threads, kBuildChunk, [&](size_t b, size_t e) {
            for (size_t i = b; i < e; ++i) records_[i] = records[kept[bvh.order[i]]];
        });
        stats_.seconds_permute = seconds_since(clock);
        stats_.leaves = bvh.leaves;
        stats_.max_depth = bvh.max_depth;
    }
    // The build's scratch (primitive references, the sparse build tree, records in input order)
    // is freed by now, but glibc keeps such freed memory in its arenas: a service that builds
    // many scenes would carry about twice the scene's size. Hand it back to the system.
#if defined(__GLIBC__)
    malloc_trim(0);
#endif
    stats_.nodes = nodes_.size();
    stats_.bytes_records = records_.size() * sizeof(TriRecord);
    stats_.bytes_nodes = nodes_.size() * sizeof(WideNode);
    stats_.bytes_fallback = vertices_.size() * sizeof(Vec3f) + faces_.bytes();
}

bool isa_available(Isa isa) {
    switch (isa) {
        case Isa::Sse2: return true;  // the baseline: SSE2 on x86-64, scalar code elsewhere
        case Isa::Avx2:
#if defined(__x86_64__) || defined(__i386__)
            __builtin_cpu_init();
            return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("bmi") &&
                   __builtin_cpu_supports("bmi2") && __builtin_cpu_supports("popcnt");
#else
            return false;
#endif
        case Isa::Avx512:
#if defined(__x86_64__) || defined(__i386__)
            // (libgcc's and compiler-rt's checks include the OS's saving of the AVX-512 state)
            return isa_available(Isa::Avx2) && __builtin_cpu_supports("avx512f") &&
                   __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl") &&
                   __builtin_cpu_supports("avx512bw");
#else
            return false;
#endif
    }
    return false;
}

Isa best_isa() {
    if (isa_available(Isa::Avx512)) return Isa::Avx512;
    return isa_available(Isa::Avx2) ? Isa::Avx2 : Isa::Sse2;
}

const char* isa_name(Isa isa) {
    switch (isa) {
        case Isa::Sse2: return "sse2";
        case Isa::Avx2: return "avx2";
        case Isa::Avx512: return "avx512";
    }
    return "?";
}

template <typename T>
void Scene::cast(const T* origins, const T* directions, size_t n, size_t columns, double t_min, double t_max,
                 const HitOutputs& out, int threads) const {
#if defined(__x86_64__) || defined(__i386__)  // trace_avx2.cpp and trace_avx512.cpp are empty elsewhere
    if (isa_ == Isa::Avx512) return cast_isa<simd::Avx512>(origins, directions, n, columns, t_min, t_max, out, threads);
    if (isa_ == Isa::Avx2) return cast_isa<simd::Avx2>(origins, directions, n, columns, t_min, t_max, out, threads);
#endif
    cast_isa<simd::Sse2>(origins, directions, n, columns, t_min, t_max, out, threads);
}

template <typename T>
void Scene::occluded(const T* origins, const T* directions, size_t n, double t_min, double t_max, uint8_t* out,
                     int threads) const {
#if defined(__x86_64__) || defined(__i386__)
    if (isa_ == Isa::Avx512) return occluded_isa<simd::Avx512>(origins, directions, n, t_min, t_max, out, threads);
    if (isa_ == Isa::Avx2) return occluded_isa<simd::Avx2>(origins, directions, n, t_min, t_max, out, threads);
#endif
    occluded_isa<simd::Sse2>(origins, directions, n, t_min, t_max, out, threads);
}

template void Scene::cast<float>(const float*, const float*, size_t, size_t, double, double, const HitOutputs&,
                                 int) const;
template void Scene::cast<double>(const double*, const double*, size_t, size_t, double, double, const HitOutputs&,
                                  int) const;
template void Scene::occluded<float>(const float*, const float*, size_t, double, double, uint8_t*, int) const;
template void Scene::occluded<double>(const double*, const double*, size_t, double, double, uint8_t*, int) const;

}  // namespace sensorsim
