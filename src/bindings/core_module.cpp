// core_module.cpp — nanobind signatures of sensorsim._core. No logic lives here: shapes and
// dtypes are in the types, validation happened in Python (sensorsim/geometry/validation.py),
// and every long call releases the GIL.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/vector.h>

#include <algorithm>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <vector>

#include "../core/bounded_cosine.h"
#include "../core/instances.h"
#include "../core/measure.h"
#include "../core/ray_rows.h"
#include "../core/scene.h"

namespace nb = nanobind;
using sensorsim::HitOutputs;
using sensorsim::Scene;


using Rays32 = nb::ndarray<const float, nb::shape<-1, 3>, nb::c_contig, nb::device::cpu>;
using Rays64 = nb::ndarray<const double, nb::shape<-1, 3>, nb::c_contig, nb::device::cpu>;
using OutT = std::optional<nb::ndarray<float, nb::shape<-1>, nb::c_contig, nb::device::cpu>>;
using OutId = std::optional<nb::ndarray<int32_t, nb::shape<-1>, nb::c_contig, nb::device::cpu>>;
using OutUv = std::optional<nb::ndarray<float, nb::shape<-1, 2>, nb::c_contig, nb::device::cpu>>;
using OutN = std::optional<nb::ndarray<float, nb::shape<-1, 3>, nb::c_contig, nb::device::cpu>>;
using OutB = nb::ndarray<bool, nb::shape<-1>, nb::c_contig, nb::device::cpu>;

// The measurement kernel's arrays (measure.h): flat, C-contiguous, on the CPU.
template <typename T>
using Flat = nb::ndarray<T, nb::shape<-1>, nb::c_contig, nb::device::cpu>;
template <typename T>
using Rows3 = nb::ndarray<T, nb::shape<-1, 3>, nb::c_contig, nb::device::cpu>;
using Uniform = nb::ndarray<const double, nb::shape<-1, -1>, nb::c_contig, nb::device::cpu>;
using Matrix3 = nb::ndarray<const double, nb::shape<3, 3>, nb::c_contig, nb::device::cpu>;
using Point3 = nb::ndarray<const double, nb::shape<3>, nb::c_contig, nb::device::cpu>;

template <typename A>
static auto ptr(A& a) -> decltype(a->data()) {
    return a ? a->data() : nullptr;
}

template <typename Rays>
static void cast(const Scene& s, Rays o, Rays d, double t_min, double t_max, OutT t, OutId prim, OutId geom, OutUv uv,
                 OutN normal, int threads, size_t columns) {
    HitOutputs out{ptr(t), ptr(prim), ptr(geom), ptr(uv), ptr(normal)};
    nb::gil_scoped_release release;
    s.cast(o.data(), d.data(), o.shape(0), columns, t_min, t_max, out, threads);
}

template <typename Rays>
static void occluded(const Scene& s, Rays o, Rays d, double t_min, double t_max, OutB out, int threads) {
    static_assert(sizeof(bool) == 1, "bool is one byte");
    uint8_t* p = reinterpret_cast<uint8_t*>(out.data());
    nb::gil_scoped_release release;
    s.occluded(o.data(), d.data(), o.shape(0), t_min, t_max, p, threads);
}

using Poses7 = nb::ndarray<const double, nb::shape<-1, 7>, nb::c_contig, nb::device::cpu>;

// A pose row as sensorsim.sensors.pose writes one: x, y, z, qx, qy, qz, qw.
static sensorsim::RigidPose rigid_pose(const double* row) {
    return {{row[3], row[4], row[5], row[6]}, {row[0], row[1], row[2]}};
}

static void cast_instances(const sensorsim::Instances& self, Rays64 o, Rays64 d,
                           nb::ndarray<const double, nb::shape<-1>, nb::c_contig, nb::device::cpu> times,
                           std::optional<nb::ndarray<const int64_t, nb::shape<-1>, nb::c_contig, nb::device::cpu>> rows,
                           double t_min, double t_max,
                           nb::ndarray<const int32_t, nb::shape<-1>, nb::c_contig, nb::device::cpu> mesh,
                           Poses7 start, Poses7 end, double t0, double t1, OutT t, OutId prim, OutId geom, OutUv uv,
                           OutN normal, OutId instance, int threads) {
    const size_t n = o.shape(0), m = mesh.shape(0);
    if (d.shape(0) != n || times.shape(0) != n) throw std::invalid_argument("origins, directions and times differ in length");
    if (start.shape(0) != m || end.shape(0) != m) throw std::invalid_argument("mesh, start and end differ in length");
    if (!t || t->shape(0) != n) throw std::invalid_argument("t must be given, one per ray");
    if ((prim && prim->shape(0) != n) || (geom && geom->shape(0) != n) || (uv && uv->shape(0) != n) ||
        (normal && normal->shape(0) != n) || (instance && instance->shape(0) != n))
        throw std::invalid_argument("an output differs in length from the rays");
    std::vector<sensorsim::InstanceMotion> motions(m);
    for (size_t j = 0; j < m; ++j) {
        if (mesh.data()[j] < 0 || static_cast<size_t>(mesh.data()[j]) >= self.meshes())
            throw std::invalid_argument("an instance names a mesh that is not there");
        motions[j] = {static_cast<uint32_t>(mesh.data()[j]), rigid_pose(start.data() + 7 * j),
                      rigid_pose(end.data() + 7 * j)};
    }
    HitOutputs out{ptr(t), ptr(prim), ptr(geom), ptr(uv), ptr(normal)};
    sensorsim::InstanceOutputs inst{ptr(instance)};
    const int64_t* row_data = rows ? rows->data() : nullptr;
    const size_t k = rows ? rows->shape(0) : n;
    nb::gil_scoped_release release;
    self.cast(o.data(), d.data(), times.data(), n, row_data, k, t_min, t_max, motions.data(), m, t0, t1, out, inst,
              threads);
}

template <typename A>
static auto cptr(const std::optional<A>& a) -> decltype(a->data()) {
    return a ? a->data() : nullptr;
}

// A PCG64 state as NumPy's bit_generator.state holds it: two 128-bit integers, in 64-bit halves.
static sensorsim::Pcg64 pcg64(uint64_t state_hi, uint64_t state_lo, uint64_t inc_hi, uint64_t inc_lo) {
    sensorsim::Pcg64 stream;
    stream.state = (static_cast<unsigned __int128>(state_hi) << 64) | state_lo;
    stream.inc = (static_cast<unsigned __int128>(inc_hi) << 64) | inc_lo;
    return stream;
}

static void measure_returns(const sensorsim::ReturnModel& model, Flat<const float> t, Flat<const int64_t> index,
                            std::optional<Flat<const double>> axial, std::optional<Uniform> uniform,
                            std::optional<Flat<const double>> log_term, Flat<uint8_t> valid, Flat<double> range,
                            std::optional<Flat<double>> depth, std::optional<Flat<float>> value, int threads) {
    sensorsim::Draws draws;
    draws.uniform = cptr(uniform);
    draws.log_term = cptr(log_term);
    draws.columns = uniform ? uniform->shape(1) : 0;
    double* depth_out = depth ? depth->data() : nullptr;
    float* value_out = value ? value->data() : nullptr;
    nb::gil_scoped_release release;
    sensorsim::measure_returns(model, t.shape(0), t.data(), index.data(), cptr(axial), draws, valid.data(),
                               range.data(), depth_out, value_out, threads);
}

static void draw_uniforms(uint64_t state_hi, uint64_t state_lo, uint64_t inc_hi, uint64_t inc_lo, Flat<double> out,
                          int threads) {
    const sensorsim::Pcg64 stream = pcg64(state_hi, state_lo, inc_hi, inc_lo);
    nb::gil_scoped_release release;
    sensorsim::draw_uniforms(stream, out.shape(0), out.data(), threads);
}

static size_t write_records(Flat<const int64_t> index, Flat<const uint8_t> valid, Flat<const double> range,
                            std::optional<Flat<const double>> value, std::optional<Rows3<const float>> normal,
                            std::optional<Flat<const int32_t>> primitive, std::optional<Flat<const int32_t>> geometry,
                            std::optional<Rows3<const double>> origins, int origin_source,
                            std::optional<Rows3<const double>> directions, int direction_source,
                            std::optional<Rows3<const double>> directions_sensor,
                            std::optional<Flat<const uint16_t>> ring, std::optional<Flat<const double>> time_s,
                            bool body_by_record, bool still_sensor, bool to_sensor, bool rotate_normals, Point3 position, Matrix3 rotation,
                            double default_reflectivity, std::optional<Flat<const double>> reflectivity,
                            double reference_range_m, std::vector<std::optional<Flat<uint8_t>>> fields,
                            std::vector<size_t> strides, bool xyz64, int placement, int threads) {
    sensorsim::RecordInputs in;
    in.n = index.shape(0);
    in.index = index.data();
    in.valid = valid.data();
    in.range = range.data();
    in.value = cptr(value);
    in.normal = cptr(normal);
    in.primitive = cptr(primitive);
    in.geometry = cptr(geometry);
    in.origins = cptr(origins);
    in.origin_source = static_cast<sensorsim::RowSource>(origin_source);
    in.directions = cptr(directions);
    in.direction_source = static_cast<sensorsim::RowSource>(direction_source);
    in.directions_sensor = cptr(directions_sensor);
    in.ring = cptr(ring);
    in.time_s = cptr(time_s);
    in.body_by_record = body_by_record;
    in.still_sensor = still_sensor;
    in.to_sensor = to_sensor;
    in.rotate_normals = rotate_normals;
    std::memcpy(in.position, position.data(), sizeof(in.position));
    std::memcpy(in.rotation, rotation.data(), sizeof(in.rotation));
    in.default_reflectivity = default_reflectivity;
    in.reflectivity = cptr(reflectivity);
    in.reflectivity_count = reflectivity ? reflectivity->shape(0) : 0;
    in.reference_range_m = reference_range_m;
    sensorsim::RecordOutputs out;
    const size_t count = std::min<size_t>(std::min(fields.size(), strides.size()), sensorsim::kRecordFields);
    for (size_t f = 0; f < count; ++f) {
        out.fields[f] = cptr(fields[f]);
        out.strides[f] = strides[f];
    }
    out.xyz64 = xyz64;
    nb::gil_scoped_release release;
    return sensorsim::write_records(in, out, static_cast<sensorsim::Placement>(placement), threads);
}

static void bounded_cosine(Flat<const double> angles, Flat<double> out) {
    sensorsim::bounded_cosines(angles.data(), angles.shape(0), out.data());
}

static void rotate_rows(Rows3<const double> rows, Matrix3 m, Rows3<double> out, int threads) {
    nb::gil_scoped_release release;
    sensorsim::rotate_rows(rows.data(), rows.shape(0), m.data(), out.data(), threads);
}

static void take_rows(Rows3<const double> rows, Flat<const int64_t> index, Rows3<double> out, int threads) {
    nb::gil_scoped_release release;
    sensorsim::take_rows(rows.data(), index.data(), index.shape(0), out.data(), threads);
}

static void repeat_row(Point3 row, Rows3<double> out, int threads) {
    nb::gil_scoped_release release;
    sensorsim::repeat_row(row.data(), out.shape(0), out.data(), threads);
}

NB_MODULE(_core, m) {
    m.doc() = "sensorsim native ray caster (private; use sensorsim.Scene)";
    m.def("isa_available", [](int isa) {
        return isa >= 0 && isa <= 2 && sensorsim::isa_available(static_cast<sensorsim::Isa>(isa));
    });
    nb::class_<sensorsim::ReturnModel>(m, "ReturnModel")
        .def(nb::init<>())
        .def_rw("depth_camera", &sensorsim::ReturnModel::depth_camera)
        .def_rw("noise", &sensorsim::ReturnModel::noise)
        .def_rw("quantise", &sensorsim::ReturnModel::quantise)
        .def_rw("dropout", &sensorsim::ReturnModel::dropout)
        .def_rw("sigma_m", &sensorsim::ReturnModel::sigma_m)
        .def_rw("step_m", &sensorsim::ReturnModel::step_m)
        .def_rw("range_min_m", &sensorsim::ReturnModel::range_min_m)
        .def_rw("range_max_m", &sensorsim::ReturnModel::range_max_m)
        .def_rw("c0_m", &sensorsim::ReturnModel::c0_m)
        .def_rw("c1", &sensorsim::ReturnModel::c1)
        .def_rw("c2_per_m", &sensorsim::ReturnModel::c2_per_m)
        .def_rw("depth_min_m", &sensorsim::ReturnModel::depth_min_m)
        .def_rw("depth_max_m", &sensorsim::ReturnModel::depth_max_m)
        .def_rw("dropout_probability", &sensorsim::ReturnModel::dropout_probability);
    // measure.h: effects 1-3 of n rays into valid (n), range (n), depth (n) and an image's values (n).
    m.def("measure_returns", &measure_returns, nb::arg("model"), nb::arg("t"), nb::arg("index"),
          nb::arg("axial").none(), nb::arg("uniform").none(), nb::arg("log_term").none(), nb::arg("valid"),
          nb::arg("range"), nb::arg("depth").none(), nb::arg("value").none(), nb::arg("threads"));
    // measure.h: out = what Generator.random(len(out)) gives for the PCG64 state (state, inc).
    m.def("draw_uniforms", &draw_uniforms, nb::arg("state_hi"), nb::arg("state_lo"), nb::arg("inc_hi"),
          nb::arg("inc_lo"), nb::arg("out"), nb::arg("threads"));
    // measure.h: the records of n rays into the field arrays; returns how many were written.
    m.def("write_records", &write_records, nb::arg("index"), nb::arg("valid"), nb::arg("range"),
          nb::arg("value").none(), nb::arg("normal").none(), nb::arg("primitive").none(), nb::arg("geometry").none(),
          nb::arg("origins").none(), nb::arg("origin_source"), nb::arg("directions").none(),
          nb::arg("direction_source"), nb::arg("directions_sensor").none(), nb::arg("ring").none(),
          nb::arg("time_s").none(), nb::arg("body_by_record"), nb::arg("still_sensor"), nb::arg("to_sensor"), nb::arg("rotate_normals"),
          nb::arg("position"), nb::arg("rotation"), nb::arg("default_reflectivity"), nb::arg("reflectivity").none(),
          nb::arg("reference_range_m"), nb::arg("fields"), nb::arg("strides"), nb::arg("xyz64"),
          nb::arg("placement"), nb::arg("threads"));
    // bounded_cosine.h: out = cos(angles) within kBoundedCosineError (for the tests that check it).
    m.def("bounded_cosine", &bounded_cosine, nb::arg("angles"), nb::arg("out"));
    m.attr("bounded_cosine_error") = sensorsim::kBoundedCosineError;
    // ray_rows.h: out = rows @ m; out = rows[index]; out[:] = row.
    m.def("rotate_rows", &rotate_rows, nb::arg("rows"), nb::arg("m"), nb::arg("out"), nb::arg("threads"));
    m.def("take_rows", &take_rows, nb::arg("rows"), nb::arg("index"), nb::arg("out"), nb::arg("threads"));
    m.def("repeat_row", &repeat_row, nb::arg("row"), nb::arg("out"), nb::arg("threads"));
    nb::class_<Scene>(m, "Scene")
        .def(
            "__init__",
            [](Scene* self, nb::ndarray<const double, nb::shape<-1, 3>, nb::c_contig, nb::device::cpu> vertices,
               nb::ndarray<const int32_t, nb::shape<-1, 3>, nb::c_contig, nb::device::cpu> faces,
               nb::ndarray<const int32_t, nb::shape<-1>, nb::c_contig, nb::device::cpu> geometry, int threads,
               int kernel, int isa) {
                nb::gil_scoped_release release;
                new (self) Scene(vertices.data(), vertices.shape(0), faces.data(), faces.shape(0), geometry.data(),
                                 threads, static_cast<sensorsim::Kernel>(kernel), static_cast<sensorsim::Isa>(isa));
            },
            nb::arg("vertices"), nb::arg("faces"), nb::arg("geometry"), nb::arg("threads"), nb::arg("kernel"),
            nb::arg("isa"))
        .def("cast", &cast<Rays32>, nb::arg("origins"), nb::arg("directions"), nb::arg("t_min"), nb::arg("t_max"),
             nb::arg("t").none(), nb::arg("prim").none(), nb::arg("geom").none(), nb::arg("uv").none(),
             nb::arg("normal").none(), nb::arg("threads"), nb::arg("columns") = 0)
        .def("cast", &cast<Rays64>, nb::arg("origins"), nb::arg("directions"), nb::arg("t_min"), nb::arg("t_max"),
             nb::arg("t").none(), nb::arg("prim").none(), nb::arg("geom").none(), nb::arg("uv").none(),
             nb::arg("normal").none(), nb::arg("threads"), nb::arg("columns") = 0)
        .def("occluded", &occluded<Rays32>, nb::arg("origins"), nb::arg("directions"), nb::arg("t_min"),
             nb::arg("t_max"), nb::arg("out"), nb::arg("threads"))
        .def("occluded", &occluded<Rays64>, nb::arg("origins"), nb::arg("directions"), nb::arg("t_min"),
             nb::arg("t_max"), nb::arg("out"), nb::arg("threads"))
        .def("stats", [](const Scene& s) {
            const auto& st = s.stats();
            nb::dict d;
            d["triangles_in"] = st.triangles_in;
            d["triangles_kept"] = st.triangles_kept;
            d["left_out_nonfinite"] = st.left_out_nonfinite;
            d["left_out_zero_area"] = st.left_out_zero_area;
            d["nodes"] = st.nodes;
            d["leaves"] = st.leaves;
            d["max_depth"] = st.max_depth;
            d["bytes_records"] = st.bytes_records;
            d["bytes_nodes"] = st.bytes_nodes;
            d["bytes_fallback"] = st.bytes_fallback;
            d["bytes"] = st.bytes_records + st.bytes_nodes + st.bytes_fallback;
            d["anchor"] = nb::make_tuple(st.anchor.x, st.anchor.y, st.anchor.z);
            d["seconds_records"] = st.seconds_records;
            d["seconds_bvh"] = st.seconds_bvh;
            d["seconds_permute"] = st.seconds_permute;
            d["kernel_id"] = static_cast<int>(s.kernel());
            d["simd"] = sensorsim::isa_name(s.isa());
            return d;
        });
    nb::class_<sensorsim::Instances>(m, "Instances")
        .def(nb::init<std::vector<const Scene*>>(), nb::arg("meshes"), nb::keep_alive<1, 2>())
        .def("cast", &cast_instances, nb::arg("origins"), nb::arg("directions"), nb::arg("times"),
             nb::arg("rows").none(), nb::arg("t_min"), nb::arg("t_max"), nb::arg("mesh"), nb::arg("start"),
             nb::arg("end"), nb::arg("t0"), nb::arg("t1"), nb::arg("t").none(), nb::arg("prim").none(),
             nb::arg("geom").none(), nb::arg("uv").none(), nb::arg("normal").none(), nb::arg("instance").none(),
             nb::arg("threads"))
        .def("mesh_bounds", [](const sensorsim::Instances& self, size_t i) {
            if (i >= self.meshes()) throw std::out_of_range("no such mesh");
            double lo[3], hi[3];
            self.mesh_bounds(i, lo, hi);
            return nb::make_tuple(nb::make_tuple(lo[0], lo[1], lo[2]), nb::make_tuple(hi[0], hi[1], hi[2]));
        }, nb::arg("mesh"));
}
