// measure.cpp — the measurement model of measure.h, ray by ray, on the thread pool.
//
// Each expression below mirrors one NumPy expression of sensorsim/sensors/measure.py, with its
// evaluation order written out (NumPy evaluates a * b * c as (a * b) * c); a change to either
// side must be made to both, and tests/test_measure_native.py compares them bit for bit.
#include "measure.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "bounded_cosine.h"
#include "parallel_for.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace sensorsim {
namespace {

// Rays per work item: enough work to amortise handing it out, small enough to balance two cores.
constexpr size_t kChunk = 8192;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTwoPi = 2.0 * 3.141592653589793;  // Python's 2.0 * np.pi, exactly

// NumPy's minimum, maximum and clip for floats: NaN in, NaN out (std::min and std::max return
// their first argument when a comparison fails, which is not symmetric).
inline double np_minimum(double a, double b) { return (std::isnan(a) || a < b) ? a : b; }
inline double np_maximum(double a, double b) { return (std::isnan(a) || a > b) ? a : b; }
inline double np_clip(double x, double lo, double hi) {
    if (std::isnan(x)) return x;
    x = x > lo ? x : lo;
    return x < hi ? x : hi;
}

// The sign of cos(a) for a double a in [0, 2 pi), as libm's cos gives it: negative exactly when
// pi/2 < a < 3 pi/2. No double equals either bound (pi is irrational); the constants are the
// largest doubles below pi/2 and 3 pi/2 (0x3FF921FB54442D18, 0x4012D97C7F3321D2), and near them
// |cos a| is about 1e-16, far above cos's error of less than one unit in its last place, so
// libm's rounding cannot flip the sign.
inline bool cosine_is_negative(double a) {
    constexpr double kBelowHalfPi = 0x1.921fb54442d18p+0;
    constexpr double kBelowThreeHalvesPi = 0x1.2d97c7f3321d2p+2;
    return a > kBelowHalfPi && a <= kBelowThreeHalvesPi;
}

// |x| below which round_half_even is exact.
constexpr double kRoundLimit = 0x1p51;

// rint(x) for |x| < 2^51 in the default rounding mode, without a library call: adding 1.5 * 2^52
// leaves no fraction bits and rounds half to even as rint does; taking it away again is exact.
// (IEEE arithmetic, no fast-math, so the compiler does not simplify (x + c) - c to x.)
inline double round_half_even(double x) {
    constexpr double kShift = 0x1.8p52;
    const double shifted = x + kShift;
    return shifted - kShift;
}

// A noisy, quantised LiDAR range without libm's cosine: rint((hit + sigma * radius * cos a) / step)
// * step depends on the cosine only through which integer is nearest, so when the quotient made
// with bounded_cosine is farther from a half-integer than that quotient can be from the one made
// with libm's cos, both round to the same integer and `out` is the reference's range, bit for
// bit. The distance allowed, propagated through each rounded operation (u = 2^-53, each |x|
// at most 1 + 4u times its counterpart): the normal radius * c differs by radius * (E + 2.3e-16)
// (E = kBoundedCosineError; libm's cos is within one ulp, 2.3e-16) plus u per rounding of each,
// the sum by that times sigma plus u |r| twice, the quotient by that over step plus u |q| twice.
// Doubling the whole covers the second-order terms. False (nothing decided) when too close, or
// for NaN, which the caller then measures with libm's cos.
constexpr double kU = 1.1102230246251565e-16;  // 2^-53

inline bool quantised_range(const ReturnModel& m, double hit, double radius, double angle, double& out) {
    const double r = hit + m.sigma_m * (radius * bounded_cosine(angle));
    const double q = r / m.step_m;
    const double slack =
        2.0 * ((m.sigma_m * radius * (kBoundedCosineError + 4.0 * kU) + 4.0 * kU * std::fabs(r)) / m.step_m +
               4.0 * kU * std::fabs(q));
    if (!(std::fabs(q) < kRoundLimit)) return false;
    const double nearest = round_half_even(q);
    if (!(0.5 - std::fabs(q - nearest) > slack)) return false;
    out = nearest * m.step_m;
    return true;
}

#if defined(__SSE2__)
// quantised_range for two rays in the lanes of an SSE2 register: the same operations lane by
// lane (bounded_cosine_pd is bounded_cosine's), written out because the compiler does not
// vectorise the scalar loop (std::sqrt keeps a branch for errno, the quadrant is a select).
// Bit 0 and 1 of the result say which lanes are decided.
inline int quantised_range_pd(const ReturnModel& m, __m128d hit, __m128d radius, __m128d angle, double* out) {
    const __m128d sign = _mm_set1_pd(-0.0);
    const __m128d sigma = _mm_set1_pd(m.sigma_m), step = _mm_set1_pd(m.step_m), u4 = _mm_set1_pd(4.0 * kU);
    const __m128d r = _mm_add_pd(hit, _mm_mul_pd(sigma, _mm_mul_pd(radius, bounded_cosine_pd(angle))));
    const __m128d q = _mm_div_pd(r, step);
    const __m128d spread = _mm_mul_pd(_mm_mul_pd(sigma, radius), _mm_set1_pd(kBoundedCosineError + 4.0 * kU));
    const __m128d slack = _mm_mul_pd(
        _mm_set1_pd(2.0), _mm_add_pd(_mm_div_pd(_mm_add_pd(spread, _mm_mul_pd(u4, _mm_andnot_pd(sign, r))), step),
                                     _mm_mul_pd(u4, _mm_andnot_pd(sign, q))));
    const __m128d shift = _mm_set1_pd(0x1.8p52);
    const __m128d nearest = _mm_sub_pd(_mm_add_pd(q, shift), shift);  // round_half_even
    const __m128d margin = _mm_sub_pd(_mm_set1_pd(0.5), _mm_andnot_pd(sign, _mm_sub_pd(q, nearest)));
    const __m128d decided = _mm_and_pd(_mm_cmplt_pd(_mm_andnot_pd(sign, q), _mm_set1_pd(kRoundLimit)),
                                       _mm_cmpgt_pd(margin, slack));
    _mm_storeu_pd(out, _mm_mul_pd(nearest, step));
    return _mm_movemask_pd(decided);
}
#endif

// Decides the quantised ranges of a chunk of `count` rays ahead of the per-ray loop, two at a
// time where SSE2 is there: flag[i] = 1 with out[i] the range, or 0 (libm's cos decides it).
// uniform is the chunk's draws, `columns` per ray, the angle's second.
void decide_quantised(const ReturnModel& m, size_t count, const float* t, const double* log_term,
                      const double* uniform, size_t columns, double* out, uint8_t* flag) {
    size_t i = 0;
#if defined(__SSE2__)
    const __m128d two_pi = _mm_set1_pd(kTwoPi), minus_two = _mm_set1_pd(-2.0);
    for (; i + 2 <= count; i += 2) {
        const __m128d hit = _mm_cvtps_pd(_mm_castsi128_ps(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(t + i))));
        const __m128d radius = _mm_sqrt_pd(_mm_mul_pd(minus_two, _mm_loadu_pd(log_term + i)));
        const __m128d angle = _mm_mul_pd(_mm_set_pd(uniform[(i + 1) * columns + 1], uniform[i * columns + 1]), two_pi);
        const int decided = quantised_range_pd(m, hit, radius, angle, out + i);
        flag[i] = static_cast<uint8_t>(decided & 1);
        flag[i + 1] = static_cast<uint8_t>((decided >> 1) & 1);
    }
#endif
    for (; i < count; ++i) {
        const double hit = static_cast<double>(t[i]);
        flag[i] = quantised_range(m, hit, std::sqrt(-2.0 * log_term[i]), uniform[i * columns + 1] * kTwoPi, out[i]);
    }
}

template <typename T>
inline void put(const RecordOutputs& out, int field, size_t position, T value) {
    std::memcpy(out.fields[field] + position * out.strides[field], &value, sizeof(T));
}

inline const double* row(const double* base, RowSource source, size_t k, int64_t index) {
    switch (source) {
        case RowSource::ByIndex: return base + 3 * static_cast<size_t>(index);
        case RowSource::One: return base;
        default: return base + 3 * k;
    }
}

// rotate_rows (sensorsim/sensors/pose.py): out_j = v0 m[0, j] + v1 m[1, j] + v2 m[2, j], summed
// left to right; with m = R this turns a world vector into the body frame (R^T v).
inline void rotate_row(const double v[3], const double m[9], double out[3]) {
    for (int j = 0; j < 3; ++j) out[j] = (v[0] * m[j] + v[1] * m[3 + j]) + v[2] * m[6 + j];
}

// Rays ahead whose BeamSet rows are fetched early: a spinning head's firing order reads those
// rows a whole image row apart, where the hardware prefetchers do not follow.
constexpr size_t kPrefetchAhead = 64;

// Which groups of fields a call writes, and which BeamSet rows it reads, decided once per call.
struct RecordPlan {
    bool xyz = false, normals = false, surface = false;  // surface: the normal and its cosine are read
    bool sensor_rows = false, direction_rows = false, ring = false, time = false;  // read at index[k]

    RecordPlan(const RecordInputs& in, const RecordOutputs& out) {
        xyz = out.fields[kX] || out.fields[kY] || out.fields[kZ];
        normals = out.fields[kNormalX] || out.fields[kNormalY] || out.fields[kNormalZ];
        surface = normals || out.fields[kIntensity];
        sensor_rows = xyz && in.still_sensor && !in.body_by_record;
        direction_rows = (xyz || surface) && in.directions && in.direction_source == RowSource::ByIndex;
        ring = out.fields[kRing] != nullptr && !in.body_by_record;
        time = out.fields[kTime] != nullptr && !in.body_by_record;
    }
};

// Asks for the BeamSet rows record k will read.
inline void prefetch_rows(const RecordInputs& in, const RecordPlan& plan, size_t k) {
    if (k >= in.n) return;
    const size_t index = static_cast<size_t>(in.index[k]);
    if (plan.sensor_rows) __builtin_prefetch(in.directions_sensor + 3 * index);
    if (plan.time) __builtin_prefetch(in.time_s + index);
    if (plan.ring) __builtin_prefetch(in.ring + index);
    if (plan.direction_rows) __builtin_prefetch(in.directions + 3 * index);
}

// One record. `in` and `out` are taken by value into this inlined function: the compiler can then
// keep their fields in registers, where through a reference it would load them again after every
// byte store (a byte store may alias anything whose address has been taken).
__attribute__((always_inline)) inline void write_record(const RecordInputs in, const RecordOutputs out,
                                                        const RecordPlan plan, size_t k, size_t position,
                                                        bool organized) {
    prefetch_rows(in, plan, k + kPrefetchAhead);
    const int64_t index = in.index[k];
    const size_t body = in.body_by_record ? k : static_cast<size_t>(index);  // row of the body-frame arrays
    const bool kept = in.valid[k] != 0;
    const bool missing = organized && !kept;
    const double distance = missing ? kNaN : in.range[k];

    const bool want_xyz = plan.xyz;
    const bool want_normals = plan.normals;
    const double* d = (want_xyz || plan.surface) && in.directions ? row(in.directions, in.direction_source, k, index)
                                                                  : nullptr;

    if (want_xyz) {
        double p[3];
        if (in.still_sensor) {
            const double* s = in.directions_sensor + 3 * body;
            for (int i = 0; i < 3; ++i) p[i] = s[i] * distance;
        } else {
            const double* o = row(in.origins, in.origin_source, k, index);
            for (int i = 0; i < 3; ++i) p[i] = o[i] + d[i] * distance;
            if (in.to_sensor) {
                double local[3];
                for (int i = 0; i < 3; ++i) local[i] = p[i] - in.position[i];
                rotate_row(local, in.rotation, p);
            }
        }
        for (int i = 0; i < 3; ++i) {
            if (!out.fields[kX + i]) continue;
            if (out.xyz64) put<double>(out, kX + i, position, p[i]);
            else put<float>(out, kX + i, position, static_cast<float>(p[i]));
        }
    }

    double n[3] = {0.0, 0.0, 0.0}, dot = 0.0;
    if (plan.surface && in.normal) {
        const float* nf = in.normal + 3 * k;
        for (int i = 0; i < 3; ++i) n[i] = static_cast<double>(nf[i]);
        dot = (n[0] * d[0] + n[1] * d[1]) + n[2] * d[2];
    }
    if (out.fields[kIntensity]) {
        float value = 0.0f;
        if (!missing) {
            double rho = in.default_reflectivity;
            if (in.reflectivity) {
                const int32_t g = in.geometry[k];
                if (g >= 0 && static_cast<size_t>(g) < in.reflectivity_count) rho = in.reflectivity[g];
            }
            const double cosine = np_minimum(std::fabs(dot), 1.0);
            const double reach = in.reference_range_m / np_maximum(in.range[k], in.reference_range_m);
            value = static_cast<float>(np_clip(((rho * cosine) * reach) * reach, 0.0, 1.0));
        }
        put<float>(out, kIntensity, position, value);
    }
    if (out.fields[kRing]) put<uint16_t>(out, kRing, position, in.ring[body]);
    if (out.fields[kTime]) put<float>(out, kTime, position, static_cast<float>(in.time_s[body]));
    if (out.fields[kRange]) put<float>(out, kRange, position, static_cast<float>(distance));
    if (out.fields[kPrimitiveId]) put<int32_t>(out, kPrimitiveId, position, missing ? -1 : in.primitive[k]);
    if (out.fields[kGeometryId]) put<int32_t>(out, kGeometryId, position, missing ? -1 : in.geometry[k]);
    const uint8_t returns = missing ? 0 : 1;  // single return: 1 of 1
    if (out.fields[kReturnNumber]) put<uint8_t>(out, kReturnNumber, position, returns);
    if (out.fields[kNumberOfReturns]) put<uint8_t>(out, kNumberOfReturns, position, returns);
    if (want_normals) {
        double facing[3];
        // np.where(dot > 0, -n, n): negated in double, so a zero component becomes -0.0 there too.
        for (int i = 0; i < 3; ++i) facing[i] = dot > 0.0 ? -n[i] : n[i];
        double turned[3];
        if (in.rotate_normals) rotate_row(facing, in.rotation, turned);
        else std::memcpy(turned, facing, sizeof(turned));
        for (int i = 0; i < 3; ++i) {
            if (out.fields[kNormalX + i])
                put<float>(out, kNormalX + i, position, missing ? NAN : static_cast<float>(turned[i]));
        }
    }
    if (out.fields[kValue]) put<float>(out, kValue, position, static_cast<float>(kept ? in.value[k] : kNaN));
}

}  // namespace

void measure_returns(const ReturnModel& model, size_t n, const float* t_in, const int64_t* index_in,
                     const double* axial_in, const Draws& draws, uint8_t* valid_out, double* range_out,
                     double* depth_out, float* value_out, int threads) {
    parallel_for(n, threads, kChunk, [&](size_t begin, size_t end) {
        // Local copies: the byte stores to valid could alias anything the lambda refers to, so the
        // compiler would load every captured value again after each one.
        const ReturnModel m = model;
        const size_t columns = draws.columns;
        const float* const t = t_in;
        const int64_t* const index = index_in;
        const double* const axial = axial_in;
        const double* const log_term = draws.log_term;
        uint8_t* const valid = valid_out;
        double* const range = range_out;
        double* const depth = depth_out;
        float* const value = value_out;
        const double* const uniform = draws.uniform ? draws.uniform + begin * columns : nullptr;
        // A noisy, quantised LiDAR's ranges are mostly decided ahead, for the whole chunk.
        const bool quantised = m.noise && m.quantise && !m.depth_camera;
        std::vector<double> decided_range;
        std::vector<uint8_t> decided;
        if (quantised) {
            decided_range.resize(end - begin);
            decided.resize(end - begin);
            decide_quantised(m, end - begin, t + begin, log_term + begin, uniform, columns, decided_range.data(),
                             decided.data());
        }
        for (size_t k = begin; k < end; ++k) {
            const double* u = uniform + (k - begin) * columns;
            const double hit = static_cast<double>(t[k]);
            double normal = 0.0;
            const bool rounded = quantised && decided[k - begin];  // the LiDAR range is already final
            double r = rounded ? decided_range[k - begin] : 0.0;
            if (m.noise && !rounded) {
                // Box-Muller, as _draws: sqrt(-2 log1p(-u0)) * cos(u1 * 2 pi).
                const double angle = u[1] * kTwoPi;
                if (hit != kInf) {
                    normal = std::sqrt(-2.0 * log_term[k]) * std::cos(angle);
                } else {
                    // A miss only needs the draw's sign and whether it is zero (inf plus or times it
                    // is inf, -inf or NaN), and the cosine is most of a ray's cost here.
                    normal = (log_term[k] == 0.0 ? 0.0 : 1.0) * (cosine_is_negative(angle) ? -1.0 : 1.0);
                }
            }
            bool ok;
            double reported;  // what an image shows
            if (m.depth_camera) {
                const double a = axial[index[k]];
                double z = hit * a;
                if (m.noise) {
                    const double sigma = m.c0_m + z * (m.c1 + m.c2_per_m * z);
                    z += sigma * normal;
                }
                ok = z >= m.depth_min_m && z <= m.depth_max_m;
                depth[k] = z;
                range[k] = z / a;
                reported = z;
            } else {
                if (!rounded) {
                    r = hit;
                    if (m.noise) r += m.sigma_m * normal;
                    if (m.quantise) r = std::nearbyint(r / m.step_m) * m.step_m;  // np.round: half to even
                }
                ok = r >= m.range_min_m && r <= m.range_max_m;
                range[k] = r;
                reported = r;
            }
            if (m.dropout) ok = ok && u[columns - 1] >= m.dropout_probability;
            valid[k] = ok ? 1 : 0;
            if (value) value[k] = static_cast<float>(ok ? reported : kNaN);
        }
    });
}

void draw_uniforms(const Pcg64& start, size_t count, double* out, int threads) {
    parallel_for(count, threads, 2 * kChunk, [&](size_t begin, size_t end) {
        Pcg64 stream = start;
        stream.advance(static_cast<uint64_t>(begin));
        stream.fill(out + begin, end - begin);
    });
}

size_t write_records(const RecordInputs& in, const RecordOutputs& out, Placement placement, int threads) {
    const size_t n = in.n;
    const RecordPlan plan(in, out);
    if (placement == Placement::Organized) {
        parallel_for(n, threads, kChunk, [&](size_t begin, size_t end) {
            const RecordInputs local_in = in;
            const RecordOutputs local_out = out;
            for (size_t k = begin; k < end; ++k) write_record(local_in, local_out, plan, k, k, true);
        });
        return n;
    }
    // Packed in k order: each chunk's first position is the number of valid rays before it.
    const size_t chunks = (n + kChunk - 1) / kChunk;
    std::vector<size_t> first(chunks + 1, 0);
    parallel_for(chunks, threads, 1, [&](size_t begin, size_t end) {
        for (size_t c = begin; c < end; ++c) {
            size_t count = 0;
            for (size_t k = c * kChunk, stop = std::min(n, k + kChunk); k < stop; ++k) count += in.valid[k];
            first[c + 1] = count;
        }
    });
    for (size_t c = 0; c < chunks; ++c) first[c + 1] += first[c];
    parallel_for(n, threads, kChunk, [&](size_t begin, size_t end) {
        const RecordInputs local_in = in;
        const RecordOutputs local_out = out;
        size_t position = first[begin / kChunk];
        for (size_t k = begin; k < end; ++k) {
            if (!local_in.valid[k]) continue;
            write_record(local_in, local_out, plan, k, position++, false);
        }
    });
    return first[chunks];
}

}  // namespace sensorsim
