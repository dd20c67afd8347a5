// scene.cpp — building the native scene and tracing rays through it.
#include "scene.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>

#include "float_error.h"
#include "parallel_for.h"
#include "ray.h"
#include "watertight.h"

namespace sensorsim {
namespace {

constexpr size_t kBuildChunk = 4096;
constexpr size_t kCastChunk = 256;       // consecutive rays stay together: scan order is coherent
constexpr size_t kSerialBelow = 2048;    // fewer rays than this: not worth starting threads
constexpr int kStackSize = 128;          // > the BVH's depth bound (bvh.h)

/// Robust slab test (T. Ize, "Robust BVH Ray Traversal", JCGT 2(2), 2013): near and far planes
/// chosen by the sign of the direction; a NaN from 0 * inf (a ray lying in a slab plane) drops
/// out of the min/max instead of poisoning it; the far distance is padded by 1 + 2 gamma(3) so
/// rounding can never cull a box the ray touches. Returns the entry distance in t_enter.
inline bool slab(const BvhNode& n, const Ray& r, const bool neg[3], float t_far, float& t_enter) {
    float tn = r.t_min;
    float tf_box = std::numeric_limits<float>::infinity();
    for (int a = 0; a < 3; ++a) {
        const float near_plane = neg[a] ? n.hi[a] : n.lo[a];
        const float far_plane = neg[a] ? n.lo[a] : n.hi[a];
        const float t0 = (near_plane - r.o[a]) * r.inv[a];
        const float t1 = (far_plane - r.o[a]) * r.inv[a];
        tn = t0 > tn ? t0 : tn;          // NaN compares false: dropped
        tf_box = t1 < tf_box ? t1 : tf_box;
    }
    constexpr float kPad = 1.0f + 2.0f * gamma_f(3);
    const float tf = std::min(tf_box * kPad, t_far);
    t_enter = tn;
    return tn <= tf;
}

}  // namespace

Scene::Scene(const double* vertices, size_t nv, const int32_t* faces, size_t nf, const int32_t* geometry, int threads) {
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
    if (lo[0] <= hi[0]) anchor = {0.5 * lo[0] + 0.5 * hi[0], 0.5 * lo[1] + 0.5 * hi[1], 0.5 * lo[2] + 0.5 * hi[2]};
    stats_.anchor = anchor;

    vertices_.resize(nv);
    parallel_for(nv, threads, kBuildChunk, [&](size_t b, size_t e) {
        for (size_t i = b; i < e; ++i) {
            const double* v = vertices + 3 * i;
            vertices_[i] = {static_cast<float>(v[0] - anchor.x), static_cast<float>(v[1] - anchor.y),
                            static_cast<float>(v[2] - anchor.z)};
        }
    });
    faces_.assign(faces, faces + 3 * nf);

    // Records in input order, from the same float vertices the fallback reads.
    std::vector<TriRecord> records(nf);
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
    std::vector<uint32_t> kept;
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
        std::vector<Bounds3f> bounds(kept.size());
        std::vector<Vec3f> centers(kept.size());
        parallel_for(kept.size(), threads, kBuildChunk, [&](size_t b, size_t e) {
            for (size_t i = b; i < e; ++i) {
                const int32_t* f = faces + 3 * static_cast<size_t>(kept[i]);
                Bounds3f box;
                box.extend(vertices_[f[0]]);
                box.extend(vertices_[f[1]]);
                box.extend(vertices_[f[2]]);
                bounds[i] = box;
                centers[i] = {0.5f * box.lo.x + 0.5f * box.hi.x, 0.5f * box.lo.y + 0.5f * box.hi.y,
                              0.5f * box.lo.z + 0.5f * box.hi.z};
            }
        });
        BuildOptions options;
        options.threads = threads;
        Bvh bvh = build_bvh(bounds, centers, options);
        nodes_ = std::move(bvh.nodes);
        records_.resize(kept.size());
        parallel_for(kept.size(), threads, kBuildChunk, [&](size_t b, size_t e) {
            for (size_t i = b; i < e; ++i) records_[i] = records[kept[bvh.order[i]]];
        });
        stats_.leaves = bvh.leaves;
        stats_.max_depth = bvh.max_depth;
    }
    stats_.nodes = nodes_.size();
    stats_.bytes_records = records_.size() * sizeof(TriRecord);
    stats_.bytes_nodes = nodes_.size() * sizeof(BvhNode);
    stats_.bytes_fallback = vertices_.size() * sizeof(Vec3f) + faces_.size() * sizeof(int32_t);
}

template <bool AnyHit>
bool Scene::trace(const Ray& ray, Hit& hit) const {
    if (nodes_.empty()) return false;
    const BvhNode* nodes = nodes_.data();
    const TriRecord* recs = records_.data();
    const bool neg[3] = {ray.inv[0] < 0.0f, ray.inv[1] < 0.0f, ray.inv[2] < 0.0f};

    float best = ray.t_max;
    uint32_t best_prim = std::numeric_limits<uint32_t>::max();
    bool found = false;
    bool shear_ready = false;
    RayShear shear{};

    struct Entry {
        uint32_t node;
        float t_enter;
    };
    Entry stack[kStackSize];
    int sp = 0;
    float t_root;
    if (!slab(nodes[0], ray, neg, best, t_root)) return false;
    uint32_t cur = 0;
    for (;;) {
        const BvhNode& n = nodes[cur];
        if (n.count == 0) {
            const uint32_t l = n.first;
            float tl, tr;
            const bool hl = slab(nodes[l], ray, neg, best, tl);
            const bool hr = slab(nodes[l + 1], ray, neg, best, tr);
            if (hl && hr) {
                if (tr < tl) {
                    stack[sp++] = {l, tl};
                    cur = l + 1;
                } else {
                    stack[sp++] = {l + 1, tr};
                    cur = l;
                }
                continue;
            }
            if (hl || hr) {
                cur = hl ? l : l + 1;
                continue;
            }
        } else {
            const uint32_t end = n.first + n.count;
            for (uint32_t i = n.first; i < end; ++i) {
                const TriRecord& r = recs[i];
                float t, lam, mu;
                Verdict v = intersect_record(r, ray, best, t, lam, mu);
                if (v == Verdict::Ambiguous) {
                    if (!shear_ready) {
                        shear = make_shear(ray);
                        shear_ready = true;
                    }
                    const int32_t* f = faces_.data() + 3 * static_cast<size_t>(r.prim);
                    v = intersect_watertight(vertices_[f[0]], vertices_[f[1]], vertices_[f[2]], ray, shear, best, t,
                                             lam, mu);
                }
                if (v == Verdict::Hit && (t < best || r.prim < best_prim)) {
                    best = t;
                    best_prim = r.prim;
                    hit = {t, i, lam, mu};
                    found = true;
                    if (AnyHit) return true;
                }
            }
        }
        // Pop the next node still in reach (inclusive: a tie at `best` may still win on id).
        for (;;) {
            if (sp == 0) return found;
            const Entry e = stack[--sp];
            if (e.t_enter <= best) {
                cur = e.node;
                break;
            }
        }
    }
}

template <typename T>
void Scene::cast(const T* origins, const T* directions, size_t n, double t_min, double t_max, const HitOutputs& out,
                 int threads) const {
    const Vec3d anchor = stats_.anchor;
    parallel_for(n, n < kSerialBelow ? 1 : threads, kCastChunk, [&](size_t b, size_t e) {
        for (size_t i = b; i < e; ++i) {
            const double o[3] = {static_cast<double>(origins[3 * i]) - anchor.x,
                                 static_cast<double>(origins[3 * i + 1]) - anchor.y,
                                 static_cast<double>(origins[3 * i + 2]) - anchor.z};
            const double d[3] = {static_cast<double>(directions[3 * i]), static_cast<double>(directions[3 * i + 1]),
                                 static_cast<double>(directions[3 * i + 2])};
            Ray ray;
            double scale = 1.0;
            Hit hit{};
            const bool found = make_ray(o, d, t_min, t_max, ray, scale) && trace<false>(ray, hit);
            if (!found) {
                if (out.t) out.t[i] = std::numeric_limits<float>::infinity();
                if (out.prim) out.prim[i] = -1;
                if (out.geom) out.geom[i] = -1;
                if (out.uv) out.uv[2 * i] = out.uv[2 * i + 1] = 0.0f;
                if (out.normal) out.normal[3 * i] = out.normal[3 * i + 1] = out.normal[3 * i + 2] = 0.0f;
                continue;
            }
            const TriRecord& r = records_[hit.record];
            if (out.t) out.t[i] = static_cast<float>(static_cast<double>(hit.t) / scale);
            if (out.prim) out.prim[i] = static_cast<int32_t>(r.prim);
            if (out.geom) out.geom[i] = static_cast<int32_t>(r.geom);
            if (out.uv) {
                out.uv[2 * i] = hit.lam + 0.0f;  // + 0.0f: no -0.0 in results
                out.uv[2 * i + 1] = hit.mu + 0.0f;
            }
            if (out.normal) {
                const Vec3f nrm = record_normal(r);
                out.normal[3 * i] = nrm.x;
                out.normal[3 * i + 1] = nrm.y;
                out.normal[3 * i + 2] = nrm.z;
            }
        }
    });
}

template <typename T>
void Scene::occluded(const T* origins, const T* directions, size_t n, double t_min, double t_max, uint8_t* out,
                     int threads) const {
    const Vec3d anchor = stats_.anchor;
    parallel_for(n, n < kSerialBelow ? 1 : threads, kCastChunk, [&](size_t b, size_t e) {
        for (size_t i = b; i < e; ++i) {
            const double o[3] = {static_cast<double>(origins[3 * i]) - anchor.x,
                                 static_cast<double>(origins[3 * i + 1]) - anchor.y,
                                 static_cast<double>(origins[3 * i + 2]) - anchor.z};
            const double d[3] = {static_cast<double>(directions[3 * i]), static_cast<double>(directions[3 * i + 1]),
                                 static_cast<double>(directions[3 * i + 2])};
            Ray ray;
            double scale = 1.0;
            Hit hit{};
            out[i] = (make_ray(o, d, t_min, t_max, ray, scale) && trace<true>(ray, hit)) ? 1 : 0;
        }
    });
}

template void Scene::cast<float>(const float*, const float*, size_t, double, double, const HitOutputs&, int) const;
template void Scene::cast<double>(const double*, const double*, size_t, double, double, const HitOutputs&, int) const;
template void Scene::occluded<float>(const float*, const float*, size_t, double, double, uint8_t*, int) const;
template void Scene::occluded<double>(const double*, const double*, size_t, double, double, uint8_t*, int) const;

}  // namespace sensorsim
