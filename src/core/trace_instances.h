// trace_instances.h — the instance pass of a two-level cast (instances.h): each ray, with its
// static hit as the far end, walks the top level in double and lists the instances whose bounds
// it enters; each instance's rays, in ray order, are mapped into the instance's pose at each ray's
// own time and cast through the mesh's own tree with the mesh's own kernel (cast_rays of
// trace_grid.h: a sweep's neighbours go as packets, as in a static scene); the closest hit per ray
// is then merged in a fixed order. Part of trace.h (included there only, inside its
// instruction-set region).
#pragma once

#if !defined(SENSORSIM_TRACE_BEGIN)
#error "trace_instances.h is included by trace.h only"
#endif

namespace sensorsim {
namespace {

constexpr int kTopStack = 128;  // > the top level's depth (median splits: log2 of the instances + 1)

/// The distance at which the world ray (o, d; inv = 1 / d, inf where d is 0) enters the box
/// within [t_lo, t_far], or +inf when it does not. In double; the boxes are padded (instances.h),
/// and the far distance is padded once more so that rounding of the slab distances never culls a
/// box the ray touches.
SENSORSIM_INLINE double box_entry(const TopNode& node, const double o[3], const double d[3], const double inv[3],
                                  double t_lo, double t_far) {
    double near = t_lo, far = t_far;
    for (int a = 0; a < 3; ++a) {
        if (d[a] == 0.0) {  // parallel to the slabs: inside them or not at all
            if (o[a] < node.lo[a] || o[a] > node.hi[a]) return std::numeric_limits<double>::infinity();
            continue;
        }
        double t_a = (node.lo[a] - o[a]) * inv[a], t_b = (node.hi[a] - o[a]) * inv[a];
        if (t_a > t_b) std::swap(t_a, t_b);
        near = t_a > near ? t_a : near;
        t_b *= 1.0 + 1e-12;
        far = t_b < far ? t_b : far;
    }
    return near <= far ? near : std::numeric_limits<double>::infinity();
}

/// A ray's pose of instance m at span fraction s: rotation matrix (columns: the instance axes in
/// the world) and position.
struct PoseAt {
    double r[3][3];
    double p[3];
    bool identity;  // no turn: normals are the mesh's own floats, as a static scene reports them
};

SENSORSIM_INLINE void pose_at(const PreparedMotion& m, double s, PoseAt& pose) {
    for (int a = 0; a < 3; ++a) pose.p[a] = m.p0[a] + s * m.dp[a];
    if (!m.turns) {
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) pose.r[a][b] = m.r0[a][b];
        pose.identity = m.q0[0] == 0.0 && m.q0[1] == 0.0 && m.q0[2] == 0.0;
        return;
    }
    double q[4];
    motion_rotation(m, s, q);
    const double x = q[0], y = q[1], z = q[2], w = q[3];
    pose.identity = x == 0.0 && y == 0.0 && z == 0.0;
    pose.r[0][0] = 1 - 2 * (y * y + z * z), pose.r[0][1] = 2 * (x * y - z * w), pose.r[0][2] = 2 * (x * z + y * w);
    pose.r[1][0] = 2 * (x * y + z * w), pose.r[1][1] = 1 - 2 * (x * x + z * z), pose.r[1][2] = 2 * (y * z - x * w);
    pose.r[2][0] = 2 * (x * z - y * w), pose.r[2][1] = 2 * (y * z + x * w), pose.r[2][2] = 1 - 2 * (x * x + y * y);
}

}  // namespace

template <typename Simd>
void Instances::cast_isa(const std::vector<PreparedMotion>& prepared, const std::vector<TopNode>& top,
                         const std::vector<uint32_t>& order, const double* origins, const double* directions,
                         const double* times, const int64_t* rows, size_t k, double t_min, double t_max, double t0,
                         double t1, const HitOutputs& out, const InstanceOutputs& inst, int threads) const {
    const double span = t1 - t0;
    auto fraction = [&](size_t i) {  // the ray's time as a fraction of the span, clamped
        double s = 0.0;
        if (span > 0.0) {
            s = (times[i] - t0) / span;
            if (!(s > 0.0)) s = 0.0;  // (NaN too)
            if (s > 1.0) s = 1.0;
        }
        return s;
    };

    // 1. Each ray walks the top level (near first) within its static hit and lists the instances
    // whose swept bounds it enters: chunk by chunk, so that the lists come out in ray order.
    const size_t m = prepared.size();
    constexpr size_t kChunk = 4096;
    const size_t chunks = (k + kChunk - 1) / kChunk;
    std::vector<std::vector<uint64_t>> entered(chunks);  // (instance << 32) | row, per chunk
    parallel_for(chunks, threads, 1, [&](size_t cb, size_t ce) {
        for (size_t chunk = cb; chunk < ce; ++chunk) {
            std::vector<uint64_t>& list = entered[chunk];
            for (size_t row = chunk * kChunk; row < std::min(k, (chunk + 1) * kChunk); ++row) {
                const size_t i = rows ? static_cast<size_t>(rows[row]) : row;
                const double o[3] = {origins[3 * i], origins[3 * i + 1], origins[3 * i + 2]};
                const double d[3] = {directions[3 * i], directions[3 * i + 1], directions[3 * i + 2]};
                if (!(std::isfinite(o[0]) && std::isfinite(o[1]) && std::isfinite(o[2]) && std::isfinite(d[0]) &&
                      std::isfinite(d[1]) && std::isfinite(d[2])))
                    continue;  // misses everything, as make_ray decides for a static scene
                const double inv[3] = {1.0 / d[0], 1.0 / d[1], 1.0 / d[2]};
                const double t_static = static_cast<double>(out.t[i]);
                const double reach = t_static < t_max ? t_static : t_max;
                struct Pending {
                    uint32_t node;
                    double t_enter;
                };
                Pending stack[kTopStack];
                int depth = 0;
                uint32_t node = 0;
                double t_node = box_entry(top[0], o, d, inv, t_min, reach);
                for (;;) {
                    const TopNode& nd = top[node];
                    if (t_node <= reach) {
                        if (nd.count == 0) {
                            const double t_left = box_entry(top[nd.first], o, d, inv, t_min, reach);
                            const double t_right = box_entry(top[nd.first + 1], o, d, inv, t_min, reach);
                            const bool left_first = t_left <= t_right;
                            const double t_other = left_first ? t_right : t_left;
                            if (t_other <= reach) stack[depth++] = {left_first ? nd.first + 1 : nd.first, t_other};
                            node = left_first ? nd.first : nd.first + 1;
                            t_node = left_first ? t_left : t_right;
                            continue;
                        }
                        for (uint32_t e = nd.first; e < nd.first + nd.count; ++e)
                            list.push_back(static_cast<uint64_t>(order[e]) << 32 | static_cast<uint64_t>(row));
                    }
                    if (depth == 0) break;
                    --depth;
                    node = stack[depth].node;
                    t_node = stack[depth].t_enter;
                }
            }
        }
    });

    // 2. The rays of each instance, in ray order (a sweep's neighbours stay neighbours, so the
    // mesh's own cast traces them in packets).
    std::vector<size_t> first(m + 1, 0);
    for (const auto& list : entered)
        for (uint64_t entry : list) ++first[(entry >> 32) + 1];
    for (size_t j = 0; j < m; ++j) first[j + 1] += first[j];
    std::vector<uint32_t> ray_of(first[m]);
    {
        std::vector<size_t> next(first.begin(), first.end() - 1);
        for (const auto& list : entered)
            for (uint64_t entry : list) ray_of[next[entry >> 32]++] = static_cast<uint32_t>(entry);
    }
    entered.clear();
    entered.shrink_to_fit();

    // 3. Each instance's rays mapped into its pose at each ray's own time (world -> instance frame,
    // R^T, in double) and cast through its mesh's own tree and kernel (which subtracts the mesh's
    // anchor in double, as for any ray of a static scene).
    const size_t total = first[m];
    std::vector<double> local_o(3 * total), local_d(3 * total);
    std::vector<float> hit_t(total), hit_uv(2 * total), hit_normal(3 * total);
    std::vector<int32_t> hit_prim(total), hit_geom(total);
    parallel_for(m, threads, 1, [&](size_t jb, size_t je) {
        for (size_t j = jb; j < je; ++j) {
            const size_t begin = first[j], count = first[j + 1] - begin;
            if (count == 0) continue;
            const PreparedMotion& motion = prepared[j];
            for (size_t e = begin; e < begin + count; ++e) {
                const size_t i = rows ? static_cast<size_t>(rows[ray_of[e]]) : ray_of[e];
                PoseAt pose;
                pose_at(motion, fraction(i), pose);
                const double* o = origins + 3 * i;
                const double* d = directions + 3 * i;
                const double rel[3] = {o[0] - pose.p[0], o[1] - pose.p[1], o[2] - pose.p[2]};
                for (int a = 0; a < 3; ++a) {
                    local_o[3 * e + a] = pose.r[0][a] * rel[0] + pose.r[1][a] * rel[1] + pose.r[2][a] * rel[2];
                    local_d[3 * e + a] = pose.r[0][a] * d[0] + pose.r[1][a] * d[1] + pose.r[2][a] * d[2];
                }
            }
            const Scene& mesh = *meshes_[motion.mesh];
            const SceneView sv{mesh.nodes_.data(), mesh.nodes_.empty(), mesh.records_.data(), mesh.vertices_.data(),
                               &mesh.faces_, mesh.stats_.anchor};
            const HitOutputs local{hit_t.data() + begin, hit_prim.data() + begin, hit_geom.data() + begin,
                                   hit_uv.data() + 2 * begin, hit_normal.data() + 3 * begin};
            with_kernel(mesh.kernel_, [&](auto kernel) {
                cast_rays<Simd, decltype(kernel)::value>(sv, local_o.data() + 3 * begin, local_d.data() + 3 * begin,
                                                         count, 0, t_min, t_max, local, 1);
            });
        }
    });

    // 4. The closest hit of each ray: its static hit, then the instances in index order, each
    // taken only when strictly closer (ties: the static hit, then the lower instance index).
    for (size_t j = 0; j < m; ++j) {
        for (size_t e = first[j]; e < first[j + 1]; ++e) {
            if (!(hit_t[e] < out.t[rows ? static_cast<size_t>(rows[ray_of[e]]) : ray_of[e]])) continue;
            const size_t i = rows ? static_cast<size_t>(rows[ray_of[e]]) : ray_of[e];
            out.t[i] = hit_t[e];
            if (out.prim) out.prim[i] = hit_prim[e];
            if (out.geom) out.geom[i] = hit_geom[e];
            if (out.uv) out.uv[2 * i] = hit_uv[2 * e], out.uv[2 * i + 1] = hit_uv[2 * e + 1];
            if (out.normal) {
                PoseAt pose;
                pose_at(prepared[j], fraction(i), pose);
                const float* nl = hit_normal.data() + 3 * e;
                for (int a = 0; a < 3; ++a) {
                    if (pose.identity) {
                        out.normal[3 * i + a] = nl[a];  // the mesh's own floats, as a static scene reports them
                    } else {
                        const double w = pose.r[a][0] * nl[0] + pose.r[a][1] * nl[1] + pose.r[a][2] * nl[2];
                        out.normal[3 * i + a] = static_cast<float>(w) + 0.0f;
                    }
                }
            }
            if (inst.instance) inst.instance[i] = static_cast<int32_t>(j);
        }
    }
}

}  // namespace sensorsim
