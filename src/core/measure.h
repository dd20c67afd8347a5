// measure.h — hits to measurements: the native half of sensorsim.sensors.measure.
//
// The model and its contract are that module's docstring; the NumPy code there is the reference.
// Every value here is computed with the same IEEE 754 double operations in the same order as
// the reference (no fused multiply-add: -ffp-contract=off; no fast-math), so both give the same
// bits. Two steps are not done here because NumPy's loops for them are not libm's and round
// differently in a last bit: log1p of the Box-Muller transform (the caller passes
// log1p(-u0) made by NumPy) and the arctangent of the incidence angle (the caller computes it).
// The cosine of the Box-Muller transform is libm's cos, which is what NumPy's float64 cos calls.
//
// NaN and infinity: a miss has t = +inf, which stays inf (or becomes NaN: inf times a zero draw)
// and fails every gate, exactly as in the reference. Comparisons are written so that NaN fails
// them, and the minimum, maximum and clip below propagate NaN as NumPy's do.
#pragma once

#include <cstddef>
#include <cstdint>

#include "pcg64.h"

namespace sensorsim {

/// What a sensor config says about each return (effects 1-3 of the model), in double as the
/// config holds them. Flags are false for an ideal measurement.
struct ReturnModel {  // 88 bytes
    bool depth_camera = false;  // z-depth with axial noise, else range along the beam
    bool noise = false;         // Gaussian noise from draws (LiDAR: sigma; camera: c0, c1, c2)
    bool quantise = false;      // LiDAR: round to a multiple of step_m
    bool dropout = false;       // lose a kept return when its dropout draw < dropout_probability
    double sigma_m = 0.0, step_m = 0.0;
    double range_min_m = 0.0, range_max_m = 0.0;  // LiDAR gate (or the camera's depth gate)
    double c0_m = 0.0, c1 = 0.0, c2_per_m = 0.0;  // camera: sigma(z) = c0 + z (c1 + c2 z)
    double depth_min_m = 0.0, depth_max_m = 0.0;
    double dropout_probability = 0.0;
};
static_assert(sizeof(ReturnModel) == 88, "ReturnModel is 4 flags, padding and 10 doubles");

/// The random numbers of n rays, as the reference draws them: uniform (n, columns) from
/// Generator.random (or draw_uniforms), columns = 2 * noise + dropout; log_term (n) =
/// log1p(-uniform[:, 0]).
struct Draws {  // 24 bytes
    const double* uniform = nullptr;   // (n, columns), or null when columns == 0
    const double* log_term = nullptr;  // (n) or null without noise
    size_t columns = 0;
};
static_assert(sizeof(Draws) == 24, "three words");

/// out[i] = the i-th double `stream` gives for i < count, what Generator.random(count) returns
/// for that PCG64 state; each chunk jumps ahead to its first draw. Deterministic at any thread count.
void draw_uniforms(const Pcg64& stream, size_t count, double* out, int threads);

/// Effects 1-3 for n rays: range (n) and, for a camera, depth (n) in double, valid (n) 0 or 1,
/// and, when value is not null, an image's pixels (n) float32: the depth (camera) or range
/// (LiDAR) where valid, NaN elsewhere. t (n) float32 distances as cast (inf on a miss); axial
/// (R) the camera's axial factors, read at index[k] (null for a LiDAR). Deterministic at any
/// thread count.
void measure_returns(const ReturnModel& model, size_t n, const float* t, const int64_t* index, const double* axial,
                     const Draws& draws, uint8_t* valid, double* range, double* depth, float* value, int threads);

/// The fields a record can have, in the order of RecordOutputs::fields.
enum RecordField : int {
    kX, kY, kZ, kIntensity, kRing, kTime, kRange, kPrimitiveId, kGeometryId, kReturnNumber, kNumberOfReturns,
    kNormalX, kNormalY, kNormalZ, kValue, kRecordFields
};

/// Where each field of a record is written: record p's field f at fields[f] + p * strides[f]
/// bytes (null: not asked for). Types: x, y, z float32 (float64 with xyz64), intensity, time,
/// range, normals, value float32; ring uint16; ids int32; return numbers uint8.
struct RecordOutputs {  // 248 bytes
    uint8_t* fields[kRecordFields] = {};
    size_t strides[kRecordFields] = {};
    bool xyz64 = false;
};
static_assert(sizeof(RecordOutputs) == 2 * 8 * kRecordFields + 8, "15 pointers, 15 strides, a flag and padding");

/// How records are placed: only the valid rays, packed in k order (a cloud), or one per ray at
/// k (an organized cloud, an image's pixels).
enum class Placement : int { Compact = 0, Organized = 1 };

/// Where a ray's origin or direction comes from: row k of the array (the rays as cast), row
/// index[k] (the BeamSet's), or row 0 for every ray (a still sensor's one origin).
enum class RowSource : int { ByRecord = 0, ByIndex = 1, One = 2 };

/// Everything the second half of a measurement reads, for n rays in k order.
struct RecordInputs {  // 248 bytes: pointers and constants, copied once per chunk
    size_t n = 0;
    const int64_t* index = nullptr;  // (n) BeamSet ray of each k
    const uint8_t* valid = nullptr;  // (n) from measure_returns
    const double* range = nullptr;   // (n) reported range
    const double* value = nullptr;   // (n) an image's value (depth or range), with kValue
    const float* normal = nullptr;   // (n, 3) hits' unit normals, as cast
    const int32_t* primitive = nullptr;
    const int32_t* geometry = nullptr;  // (n) hits' ids, as cast
    const double* origins = nullptr;    // rows per origin_source
    const double* directions = nullptr; // world unit directions, rows per direction_source
    RowSource origin_source = RowSource::ByRecord;
    RowSource direction_source = RowSource::ByRecord;
    const double* directions_sensor = nullptr;  // (R, 3) read at index[k], for still_sensor
    const uint16_t* ring = nullptr;             // (R) read at index[k]
    const double* time_s = nullptr;             // (R) read at index[k]
    bool body_by_record = false; // those three are given in k order instead: read at k
    bool still_sensor = false;   // points are range * directions_sensor (a still sensor's frame)
    bool to_sensor = false;      // world points are turned into the sensor frame at scan start
    bool rotate_normals = false; // normals are turned into that frame too
    double position[3] = {0.0, 0.0, 0.0};  // pose at scan start
    double rotation[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};  // its matrix R, row-major (body to world)
    double default_reflectivity = 0.5;
    const double* reflectivity = nullptr;  // (count) per geometry id, or null
    size_t reflectivity_count = 0;
    double reference_range_m = 10.0;
};
static_assert(sizeof(RecordInputs) == 248, "15 pointers and sizes, 2 sources, 4 flags padded to a word, 14 doubles");

/// Writes the records of the n rays as placement says and returns how many were written
/// (Compact: the valid rays; else n). Rays without a return in an organized cloud or an image
/// get NaN coordinates, range, normals and value, intensity 0, ids -1, return numbers 0.
/// Deterministic at any thread count.
size_t write_records(const RecordInputs& in, const RecordOutputs& out, Placement placement, int threads);

}  // namespace sensorsim
