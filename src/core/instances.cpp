// instances.cpp — the top level of a two-level scene: the meshes' local bounds, each cast's
// motions prepared and their top-level tree built, and the dispatch to the traversal of the
// scene's instruction set (trace_instances.h).
#include "instances.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace sensorsim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void rotation_matrix(const double q[4], double r[3][3]) {
    const double x = q[0], y = q[1], z = q[2], w = q[3];
    r[0][0] = 1 - 2 * (y * y + z * z), r[0][1] = 2 * (x * y - z * w), r[0][2] = 2 * (x * z + y * w);
    r[1][0] = 2 * (x * y + z * w), r[1][1] = 1 - 2 * (x * x + z * z), r[1][2] = 2 * (y * z - x * w);
    r[2][0] = 2 * (x * z - y * w), r[2][1] = 2 * (y * z + x * w), r[2][2] = 1 - 2 * (x * x + y * y);
}

bool unit(const double in[4], double out[4]) {
    const double n = std::sqrt(in[0] * in[0] + in[1] * in[1] + in[2] * in[2] + in[3] * in[3]);
    if (!(n > 1e-9) || !std::isfinite(n)) return false;
    for (int i = 0; i < 4; ++i) out[i] = in[i] / n;
    return true;
}

bool finite_pose(const RigidPose& pose) {
    for (double v : pose.q)
        if (!std::isfinite(v)) return false;
    for (double v : pose.p)
        if (!std::isfinite(v)) return false;
    return true;
}

/// World bounds of the local box [lo, hi] at pose (q, p), grown into [wlo, whi].
void extend_posed(const double lo[3], const double hi[3], const double q[4], const double p[3], double wlo[3],
                  double whi[3]) {
    double r[3][3];
    rotation_matrix(q, r);
    for (int a = 0; a < 3; ++a) {
        double centre = p[a], half = 0.0;
        for (int b = 0; b < 3; ++b) {
            centre += r[a][b] * (0.5 * lo[b] + 0.5 * hi[b]);
            half += std::fabs(r[a][b]) * (0.5 * hi[b] - 0.5 * lo[b]);
        }
        wlo[a] = std::min(wlo[a], centre - half);
        whi[a] = std::max(whi[a], centre + half);
    }
}

double centroid(const PreparedMotion& m, int a) { return 0.5 * m.lo[a] + 0.5 * m.hi[a]; }

void build_range(const std::vector<PreparedMotion>& prepared, std::vector<uint32_t>& order, uint32_t begin,
                 uint32_t end, uint32_t node, std::vector<TopNode>& nodes) {
    TopNode box{{kInf, kInf, kInf}, {-kInf, -kInf, -kInf}, begin, end - begin};
    double clo[3] = {kInf, kInf, kInf}, chi[3] = {-kInf, -kInf, -kInf};
    for (uint32_t i = begin; i < end; ++i) {
        const PreparedMotion& m = prepared[order[i]];
        for (int a = 0; a < 3; ++a) {
            box.lo[a] = std::min(box.lo[a], m.lo[a]);
            box.hi[a] = std::max(box.hi[a], m.hi[a]);
            clo[a] = std::min(clo[a], centroid(m, a));
            chi[a] = std::max(chi[a], centroid(m, a));
        }
    }
    if (end - begin <= 2) {
        nodes[node] = box;
        return;
    }
    int axis = 0;
    for (int a = 1; a < 3; ++a)
        if (chi[a] - clo[a] > chi[axis] - clo[axis]) axis = a;
    const uint32_t mid = begin + (end - begin) / 2;
    // Median by centroid, ties by instance index: the same tree for the same instances.
    std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end, [&](uint32_t x, uint32_t y) {
        const double cx = centroid(prepared[x], axis), cy = centroid(prepared[y], axis);
        return cx < cy || (cx == cy && x < y);
    });
    const uint32_t left = static_cast<uint32_t>(nodes.size());
    nodes.emplace_back();
    nodes.emplace_back();
    box.first = left;
    box.count = 0;
    nodes[node] = box;
    build_range(prepared, order, begin, mid, left, nodes);
    build_range(prepared, order, mid, end, left + 1, nodes);
}

}  // namespace

Instances::Instances(std::vector<const Scene*> meshes) : meshes_(std::move(meshes)) {
    isa_ = meshes_.empty() ? best_isa() : meshes_[0]->isa();
    bounds_.resize(meshes_.size());
    for (size_t i = 0; i < meshes_.size(); ++i) {
        const Scene& s = *meshes_[i];
        std::array<double, 6> b = {kInf, kInf, kInf, -kInf, -kInf, -kInf};
        if (!s.nodes_.empty()) {
            const WideNode& root = s.nodes_[0];
            const Vec3d anchor = s.stats_.anchor;
            for (int j = 0; j < kWidth; ++j) {
                if (!(root.lo_x[j] <= root.hi_x[j])) continue;  // an empty slot
                const double lo[3] = {root.lo_x[j] + anchor.x, root.lo_y[j] + anchor.y, root.lo_z[j] + anchor.z};
                const double hi[3] = {root.hi_x[j] + anchor.x, root.hi_y[j] + anchor.y, root.hi_z[j] + anchor.z};
                for (int a = 0; a < 3; ++a) {
                    b[a] = std::min(b[a], lo[a]);
                    b[3 + a] = std::max(b[3 + a], hi[a]);
                }
            }
            // The boxes are float; adding the anchor in double rounds: grow by a few units of
            // the result's last place so the bounds stay conservative.
            for (int a = 0; a < 3; ++a) {
                const double pad = 4.0 * std::numeric_limits<double>::epsilon() *
                                   (std::fabs(b[a]) + std::fabs(b[3 + a]) + std::fabs(anchor[a]));
                b[a] -= pad;
                b[3 + a] += pad;
            }
        }
        bounds_[i] = b;
    }
}

void Instances::mesh_bounds(size_t i, double lo[3], double hi[3]) const {
    for (int a = 0; a < 3; ++a) lo[a] = bounds_[i][a], hi[a] = bounds_[i][3 + a];
}

void motion_rotation(const PreparedMotion& m, double s, double q[4]) {
    double a, b;
    if (m.near) {
        a = 1.0 - s;
        b = s;
    } else {
        a = std::sin((1.0 - s) * m.theta) / m.sin_theta;
        b = std::sin(s * m.theta) / m.sin_theta;
    }
    double raw[4];
    for (int i = 0; i < 4; ++i) raw[i] = a * m.q0[i] + b * m.q1[i];
    const double n = std::sqrt(raw[0] * raw[0] + raw[1] * raw[1] + raw[2] * raw[2] + raw[3] * raw[3]);
    for (int i = 0; i < 4; ++i) q[i] = raw[i] / n;
}

void build_top_level(const std::vector<PreparedMotion>& prepared, std::vector<TopNode>& nodes,
                     std::vector<uint32_t>& order) {
    nodes.clear();
    order.clear();
    for (uint32_t j = 0; j < prepared.size(); ++j)
        if (prepared[j].lo[0] <= prepared[j].hi[0]) order.push_back(j);  // instances of empty meshes never hit
    if (order.empty()) return;
    nodes.reserve(2 * order.size());
    nodes.emplace_back();
    build_range(prepared, order, 0, static_cast<uint32_t>(order.size()), 0, nodes);
}

void Instances::cast(const double* origins, const double* directions, const double* times, size_t n,
                     const int64_t* rows, size_t k, double t_min, double t_max, const InstanceMotion* motions,
                     size_t m, double t0, double t1, const HitOutputs& out, const InstanceOutputs& inst,
                     int threads) const {
    if (!out.t) throw std::invalid_argument("a two-level cast needs the distances output");
    if (rows)
        for (size_t r = 0; r < k; ++r)
            if (rows[r] < 0 || static_cast<size_t>(rows[r]) >= n) throw std::invalid_argument("a row is not a ray");
    if (!rows) k = n;
    if (k >= (size_t{1} << 32)) throw std::invalid_argument("at most 2**32 - 1 rays a two-level cast");
    if (!(t1 >= t0) || !std::isfinite(t0) || !std::isfinite(t1))
        throw std::invalid_argument("the instances' time span must be finite with t1 >= t0");
    std::vector<PreparedMotion> prepared(m);
    for (size_t j = 0; j < m; ++j) {
        const InstanceMotion& motion = motions[j];
        if (motion.mesh >= meshes_.size()) throw std::invalid_argument("an instance names a mesh that is not there");
        if (!finite_pose(motion.start) || !finite_pose(motion.end))
            throw std::invalid_argument("an instance pose is not finite");
        PreparedMotion& p = prepared[j];
        p.mesh = motion.mesh;
        if (!unit(motion.start.q, p.q0) || !unit(motion.end.q, p.q1))
            throw std::invalid_argument("an instance orientation is a zero quaternion");
        double d = 0.0;
        for (int i = 0; i < 4; ++i) d += p.q0[i] * p.q1[i];
        if (d < 0.0) {
            for (double& c : p.q1) c = -c;
            d = -d;
        }
        d = std::min(d, 1.0);
        p.theta = std::acos(d);
        p.sin_theta = std::sin(p.theta);
        p.near = p.sin_theta < 1e-3;
        for (int a = 0; a < 3; ++a) {
            p.p0[a] = motion.start.p[a];
            p.dp[a] = motion.end.p[a] - motion.start.p[a];
        }
        p.turns = false;
        for (int i = 0; i < 4; ++i) p.turns = p.turns || p.q0[i] != p.q1[i];
        rotation_matrix(p.q0, p.r0);

        const std::array<double, 6>& b = bounds_[p.mesh];
        for (int a = 0; a < 3; ++a) p.lo[a] = kInf, p.hi[a] = -kInf;
        if (!(b[0] <= b[3])) continue;  // no triangles: never hit (left out of the top level)
        extend_posed(b.data(), b.data() + 3, p.q0, motion.start.p, p.lo, p.hi);
        extend_posed(b.data(), b.data() + 3, p.q1, motion.end.p, p.lo, p.hi);
        // The slerp between the ends leaves the chord by at most r * phi (instances.h).
        double r2 = 0.0;
        for (int a = 0; a < 3; ++a) {
            const double far = std::max(std::fabs(b[a]), std::fabs(b[3 + a]));
            r2 += far * far;
        }
        const double phi = std::min(2.0 * p.theta, 2.0);
        double pad = std::sqrt(r2) * phi;
        double scale = 1.0;
        for (int a = 0; a < 3; ++a) scale = std::max(scale, std::max(std::fabs(p.lo[a]), std::fabs(p.hi[a])));
        pad += 1e-9 * scale;  // the transforms' rounding, with a wide margin
        for (int a = 0; a < 3; ++a) p.lo[a] -= pad, p.hi[a] += pad;
    }
    std::vector<TopNode> top;
    std::vector<uint32_t> order;
    build_top_level(prepared, top, order);

    if (inst.instance) {
        if (rows) {
            for (size_t r = 0; r < k; ++r) inst.instance[rows[r]] = -1;
        } else {
            for (size_t i = 0; i < n; ++i) inst.instance[i] = -1;
        }
    }
    if (top.empty()) return;
#if defined(__x86_64__) || defined(__i386__)
    if (isa_ == Isa::Avx512)
        return cast_isa<simd::Avx512>(prepared, top, order, origins, directions, times, rows, k, t_min, t_max, t0, t1, out,
                                      inst, threads);
    if (isa_ == Isa::Avx2)
        return cast_isa<simd::Avx2>(prepared, top, order, origins, directions, times, rows, k, t_min, t_max, t0, t1, out,
                                    inst, threads);
#endif
    cast_isa<simd::Sse2>(prepared, top, order, origins, directions, times, rows, k, t_min, t_max, t0, t1, out, inst,
                         threads);
}

}  // namespace sensorsim
