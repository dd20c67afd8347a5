// core_module.cpp — nanobind signatures of sensorsim._core. No logic lives here: shapes and
// dtypes are in the types, validation happened in Python (sensorsim/geometry/validation.py),
// and every long call releases the GIL.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/optional.h>

#include <optional>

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

NB_MODULE(_core, m) {
    m.doc() = "sensorsim native ray caster (private; use sensorsim.Scene)";
    m.def("isa_available", [](int isa) {
        return isa >= 0 && isa <= 2 && sensorsim::isa_available(static_cast<sensorsim::Isa>(isa));
    });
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
}
