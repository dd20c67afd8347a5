// instances.h — the top level of a two-level scene: rigid instances of bottom-level meshes (each
// a Scene with its own BVH and its own anchor, stored once however many instances use it), moving
// over the span of one cast. The static geometry is a Scene of its own, cast first on its own fast
// path (a scene without instances never comes here); the instance pass then refines those hits.
//
// Motion. Instance j moves over the cast's time span [t0, t1] from pose start_j to pose end_j:
// its position linearly, its orientation by slerp along the shorter arc (the ego trajectory's
// rule, sensorsim/sensors/pose.py, whose formulas this follows: the same near-equal fallback to
// normalised linear interpolation). Ray i sees each instance where it is at the ray's own time
// times[i] (clamped to the span): the transform is made per ray, so a span that lies within one
// segment of a piecewise-linear trajectory reproduces that trajectory exactly (up to rounding).
//
// Numerics. A world ray is mapped into the instance's frame in double (o' = R^T (o - p),
// d' = R^T d), then into the mesh's anchored frame (o' - anchor, in double) and rounded once, as
// a ray of a static scene is: each bottom tree keeps its own anchor and its record test, error
// bounds and watertight fallback see exactly the kind of ray they were written for. So each
// instance of a closed mesh is as watertight as the mesh in a scene of its own, and an instance
// far from the world origin keeps the precision of one near it. (Two different instances are
// separate meshes: an edge they share only in the world is not one edge of either mesh, and no
// watertightness is claimed across it.) Rotations preserve |d| up to rounding, so a distance is
// in the caller's units of |direction| in either frame.
//
// The top level is a binary BVH over the instances' swept world bounds in double, built per cast
// (instances move between casts; a few hundred boxes build in microseconds). A swept bound is the
// union of the mesh's bounds at the span's two ends, padded by r * phi (r: the largest distance of
// the mesh's bounds from its frame's origin, phi: the rotation angle over the span), which covers
// every intermediate pose (a point's slerped position is within r * phi of the chord between its
// end positions, and the chord lies in the union).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "scene.h"
#include "vec.h"

namespace sensorsim {

/// A rigid pose: position (metres, world) and unit quaternion (x, y, z, w) of the instance frame.
struct RigidPose {
    double q[4];
    double p[3];
};

/// One instance of a cast: which mesh, where it is at the span's start and end.
struct InstanceMotion {
    uint32_t mesh;
    RigidPose start, end;
};

/// An instance's motion prepared for per-ray poses (made once per cast).
struct PreparedMotion {
    uint32_t mesh;
    double q0[4], q1[4];  // q1 on q0's side (the shorter arc)
    double p0[3], dp[3];  // p(s) = p0 + s dp
    double theta, sin_theta;
    bool near;       // sin(theta) < 1e-3: normalised linear interpolation (pose.py's slerp)
    bool turns;      // the orientation changes over the span (else r0 serves every ray)
    double r0[3][3];  // the rotation at the span's start
    double lo[3], hi[3];  // swept world bounds
};

/// A node of the top level: a box, and either two children (count == 0) or a leaf of `count`
/// instances starting at `first` in the leaf-ordered instance list.
struct TopNode {
    double lo[3], hi[3];
    uint32_t first;  // leaf: first instance; inner: left child (right child is first + 1)
    uint32_t count;
};

/// Where a cast's instance hits go beyond HitOutputs: which instance (-1: none).
struct InstanceOutputs {
    int32_t* instance = nullptr;  // (n)
};

/// The bottom-level meshes of a two-level scene (not owned; the caller keeps them alive). Casting
/// takes the static hits and the instances' motion of that cast.
class Instances {
public:
    explicit Instances(std::vector<const Scene*> meshes);

    /// Refines closest hits with the instances: out holds each ray's hit on the static geometry
    /// already (a static Scene's cast, or misses); each of the rays `rows` (k indices into the n
    /// rays; null: all n) walks the top level within its static hit, and an instance hit closer
    /// than the best so far replaces it (ties: the static hit, then the lower instance index).
    /// An instance hit's primitive and geometry ids are those of its mesh, its normal is turned
    /// into the world; inst.instance (n) gets the instance index, -1 elsewhere (only the rows are
    /// written). times (n): each ray's time; the instances move over [t0, t1] (t1 >= t0).
    /// Deterministic at any thread count.
    void cast(const double* origins, const double* directions, const double* times, size_t n, const int64_t* rows,
              size_t k, double t_min, double t_max, const InstanceMotion* motions, size_t m, double t0, double t1,
              const HitOutputs& out, const InstanceOutputs& inst, int threads) const;

    size_t meshes() const { return meshes_.size(); }
    /// The local bounds of mesh i (its frame, double), empty (lo > hi) for a mesh without triangles.
    void mesh_bounds(size_t i, double lo[3], double hi[3]) const;

private:
    template <typename Simd>
    void cast_isa(const std::vector<PreparedMotion>& prepared, const std::vector<TopNode>& top,
                  const std::vector<uint32_t>& order, const double* origins, const double* directions,
                  const double* times, const int64_t* rows, size_t k, double t_min, double t_max, double t0,
                  double t1, const HitOutputs& out, const InstanceOutputs& inst, int threads) const;

    std::vector<const Scene*> meshes_;
    std::vector<std::array<double, 6>> bounds_;  // per mesh: lo xyz, hi xyz in its frame
    Isa isa_ = Isa::Sse2;
};

/// The top level over prepared instances (their swept bounds): nodes (root first) and the
/// instance order of its leaves. Deterministic.
void build_top_level(const std::vector<PreparedMotion>& prepared, std::vector<TopNode>& nodes,
                     std::vector<uint32_t>& order);

/// The quaternion of instance motion `m` at span fraction s in [0, 1], unit, (x, y, z, w).
void motion_rotation(const PreparedMotion& m, double s, double q[4]);

}  // namespace sensorsim
