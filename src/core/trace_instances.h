// trace_instances.h — the instance pass of a two-level cast (instances.h): each ray, with its
// static hit as the far end, walks the top level in double; every instance box it enters within
// that far end maps the ray into the instance's pose at the ray's time and then into the mesh's
// anchored frame, and traces the mesh's own tree with the mesh's own kernel (trace() of
// trace_walk.h, the one-ray walk of a static scene). Part of trace.h (included there only, inside
// its instruction-set region).
#pragma once

#if !defined(SENSORSIM_TRACE_BEGIN)
#error "trace_instances.h is included by trace.h only"
#endif

namespace sensorsim {
namespace {

constexpr int kTopStack = 128;  // > the top level's depth (median splits: log2 of the instances + 1)

/// Whether the world ray (o, inv: 1 / d, inf where d is 0) enters the box within [t_lo, t_far].
/// In double; the boxes are padded (instances.h), and the far distance is padded once more so
/// that rounding of the slab distances never culls a box the ray touches.
SENSORSIM_INLINE bool enters_box(const TopNode& node, const double o[3], const double d[3], const double inv[3],
                                 double t_lo, double t_far) {
    double near = t_lo, far = t_far;
    for (int a = 0; a < 3; ++a) {
        if (d[a] == 0.0) {  // parallel to the slabs: inside them or not at all
            if (o[a] < node.lo[a] || o[a] > node.hi[a]) return false;
            continue;
        }
        double t_a = (node.lo[a] - o[a]) * inv[a], t_b = (node.hi[a] - o[a]) * inv[a];
        if (t_a > t_b) std::swap(t_a, t_b);
        near = t_a > near ? t_a : near;
        t_b *= 1.0 + 1e-12;
        far = t_b < far ? t_b : far;
    }
    return near <= far;
}

/// A ray's pose of instance m at span fraction s: rotation matrix (columns: the instance axes in
/// the world) and position.
struct PoseAt {
    double r[3][3];
    double p[3];
    bool identity;  // no turn: normals are the mesh's own floats, as a static scene reports them
};

SENSORSIM_INLINE void pose_at(const PreparedMotion& m, double s, PoseAt& pose) {
    double q[4];
    if (m.still) {
        for (int i = 0; i < 4; ++i) q[i] = m.q0[i];
    } else {
        motion_rotation(m, s, q);
    }
    const double x = q[0], y = q[1], z = q[2], w = q[3];
    pose.identity = x == 0.0 && y == 0.0 && z == 0.0;
    pose.r[0][0] = 1 - 2 * (y * y + z * z), pose.r[0][1] = 2 * (x * y - z * w), pose.r[0][2] = 2 * (x * z + y * w);
    pose.r[1][0] = 2 * (x * y + z * w), pose.r[1][1] = 1 - 2 * (x * x + z * z), pose.r[1][2] = 2 * (y * z - x * w);
    pose.r[2][0] = 2 * (x * z - y * w), pose.r[2][1] = 2 * (y * z + x * w), pose.r[2][2] = 1 - 2 * (x * x + y * y);
    for (int a = 0; a < 3; ++a) pose.p[a] = m.p0[a] + s * m.dp[a];
}

}  // namespace

template <typename Simd>
void Instances::cast_isa(const std::vector<PreparedMotion>& prepared, const std::vector<TopNode>& top,
                         const std::vector<uint32_t>& order, const double* origins, const double* directions,
                         const double* times, size_t n, double t_min, double t_max, double t0, double t1,
                         const HitOutputs& out, const InstanceOutputs& inst, int threads) const {
    std::vector<SceneView> views;
    views.reserve(meshes_.size());
    for (const Scene* s : meshes_)
        views.push_back({s->nodes_.data(), s->nodes_.empty(), s->records_.data(), s->vertices_.data(), &s->faces_,
                         s->stats_.anchor});
    const double span = t1 - t0;
    parallel_for(n, threads, 1024, [&](size_t b, size_t e) {
        for (size_t i = b; i < e; ++i) {
            const double o[3] = {origins[3 * i], origins[3 * i + 1], origins[3 * i + 2]};
            const double d[3] = {directions[3 * i], directions[3 * i + 1], directions[3 * i + 2]};
            if (!(std::isfinite(o[0]) && std::isfinite(o[1]) && std::isfinite(o[2]) && std::isfinite(d[0]) &&
                  std::isfinite(d[1]) && std::isfinite(d[2])))
                continue;  // misses everything, as make_ray decides for a static scene
            const double inv[3] = {1.0 / d[0], 1.0 / d[1], 1.0 / d[2]};
            double s = 0.0;
            if (span > 0.0) {
                s = (times[i] - t0) / span;
                if (!(s > 0.0)) s = 0.0;  // (NaN too)
                if (s > 1.0) s = 1.0;
            }
            // The best so far, in the caller's units: the static hit's distance, or the far end.
            const double t_static = static_cast<double>(out.t[i]);
            double best = t_static < t_max ? t_static : t_max;
            int32_t best_instance = -1;
            Hit best_hit{};
            PoseAt best_pose{};
            uint32_t stack[kTopStack];
            int top_of = 0;
            uint32_t node = 0;
            for (;;) {
                const TopNode& nd = top[node];
                if (enters_box(nd, o, d, inv, t_min, best)) {
                    if (nd.count == 0) {
                        stack[top_of++] = nd.first + 1;
                        node = nd.first;
                        continue;
                    }
                    for (uint32_t k = nd.first; k < nd.first + nd.count; ++k) {
                        const uint32_t j = order[k];
                        const PreparedMotion& m = prepared[j];
                        PoseAt pose;
                        pose_at(m, s, pose);
                        // world -> instance frame (R^T), then -> the mesh's anchored frame, in double
                        const Vec3d anchor = views[m.mesh].anchor;
                        const double rel[3] = {o[0] - pose.p[0], o[1] - pose.p[1], o[2] - pose.p[2]};
                        double ol[3], dl[3];
                        for (int a = 0; a < 3; ++a) {
                            ol[a] = pose.r[0][a] * rel[0] + pose.r[1][a] * rel[1] + pose.r[2][a] * rel[2] - anchor[a];
                            dl[a] = pose.r[0][a] * d[0] + pose.r[1][a] * d[1] + pose.r[2][a] * d[2];
                        }
                        Ray ray;
                        if (!make_ray(ol, dl, t_min, best, ray)) continue;
                        Hit hit;
                        bool found = false;
                        with_kernel(meshes_[m.mesh]->kernel_, [&](auto kernel) {
                            found = trace<Simd, false, decltype(kernel)::value>(views[m.mesh], ray, hit);
                        });
                        if (!found) continue;
                        const bool closer = hit.t_user < best;
                        const bool tie_won = hit.t_user == best && best_instance >= 0 &&
                                             j < static_cast<uint32_t>(best_instance);
                        if (!(closer || tie_won)) continue;
                        best = hit.t_user;
                        best_instance = static_cast<int32_t>(j);
                        best_hit = hit;
                        best_pose = pose;
                    }
                }
                if (top_of == 0) break;
                node = stack[--top_of];
            }
            if (best_instance < 0) continue;
            const Scene& mesh = *meshes_[prepared[static_cast<uint32_t>(best_instance)].mesh];
            const TriRecord& r = mesh.records_[best_hit.record];
            out.t[i] = static_cast<float>(best_hit.t_user);
            if (out.prim) out.prim[i] = static_cast<int32_t>(r.prim);
            if (out.geom) out.geom[i] = static_cast<int32_t>(r.geom);
            if (out.uv) {
                out.uv[2 * i] = best_hit.lam + 0.0f;
                out.uv[2 * i + 1] = best_hit.mu + 0.0f;
            }
            if (out.normal && best_pose.identity) {
                const Vec3f nl = record_normal(r);
                out.normal[3 * i] = nl.x;
                out.normal[3 * i + 1] = nl.y;
                out.normal[3 * i + 2] = nl.z;
            } else if (out.normal) {
                const Vec3f nl = record_normal(r);
                const double local[3] = {nl.x, nl.y, nl.z};
                for (int a = 0; a < 3; ++a) {
                    const double w = best_pose.r[a][0] * local[0] + best_pose.r[a][1] * local[1] +
                                     best_pose.r[a][2] * local[2];
                    out.normal[3 * i + a] = static_cast<float>(w) + 0.0f;
                }
            }
            if (inst.instance) inst.instance[i] = best_instance;
        }
    });
}

}  // namespace sensorsim
