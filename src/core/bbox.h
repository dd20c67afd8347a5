// bbox.h — axis-aligned bounds in the scene's local float32 frame.
#pragma once

#include <algorithm>
#include <limits>

#include "vec.h"

namespace sensorsim {

/// Axis-aligned box [lo, hi]. The empty box has lo = +inf, hi = -inf, so that extending it by
/// anything gives that thing. Only finite points are ever added (non-finite triangles are left
/// out before bounds are taken), so no NaN can reach a box.
struct Bounds3f {
    Vec3f lo{std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity(),
             std::numeric_limits<float>::infinity()};
    Vec3f hi{-std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
             -std::numeric_limits<float>::infinity()};

    void extend(Vec3f p) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    void extend(const Bounds3f& b) {
        lo = {std::min(lo.x, b.lo.x), std::min(lo.y, b.lo.y), std::min(lo.z, b.lo.z)};
        hi = {std::max(hi.x, b.hi.x), std::max(hi.y, b.hi.y), std::max(hi.z, b.hi.z)};
    }
    bool empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
    /// Half the surface area (what SAH ratios need); 0 for an empty or flat box.
    float half_area() const {
        if (empty()) return 0.0f;
        const Vec3f e = hi - lo;
        return e.x * e.y + e.y * e.z + e.z * e.x;
    }
    Vec3f extent() const { return hi - lo; }
};

}  // namespace sensorsim
