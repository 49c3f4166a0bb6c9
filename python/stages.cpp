#include "python/stages.hpp"

#include <optional>

#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include "featureatlas/stages.hpp"
#include "python/arrays.hpp"

namespace fa::python {
namespace {

py::object json_loads(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

// V and F as a MeshInput over `positions` and `indices`, which must outlive it.
fa::MeshInput mesh_of(const py::object& v, const py::object& f, std::vector<double>& positions,
                      std::vector<int>& indices, std::vector<int>& sizes) {
  positions = positions_of(v);
  int corners = 3;
  indices = indices_of(f, "F", corners);
  sizes.assign(corners == 3 ? 0 : indices.size() / corners, corners);
  return {positions, indices, sizes, "arrays"};
}

}  // namespace

void define_stages(py::module_& m) {
  m.def("agd", [](const py::object& v, const py::object& f, int n, int sources, const std::string& solver,
                  int threads, const py::object& progress) {
    std::vector<double> positions;
    std::vector<int> indices, sizes;
    const fa::MeshInput mesh = mesh_of(v, f, positions, indices, sizes);
    fa::AgdSettings settings;
    settings.n = n;
    settings.sources = sources;
    settings.solver = solver;
    settings.threads = threads;
    const std::vector<double> field = with_progress(progress, [&](const fa::ProgressCallback& callback) {
      settings.progress = callback;
      return fa::agd(mesh, settings);
    });
    return array_of(field, 0);
  }, py::arg("V"), py::arg("F"), py::kw_only(), py::arg("n") = 2, py::arg("sources") = 128,
        py::arg("solver") = "fast-marching", py::arg("threads") = 0, py::arg("progress") = py::none(),
        R"doc(The average geodesic distance AGD_n of every vertex, shape (n,) float64 (paper §3.1).

Normalized so that each connected component's minimum is 1; a vertex in no face is NaN. n: 1, 2 or
0 (infinity); sources: per component, 0 = every vertex (exact); solver: "fast-marching" or "heat".)doc");

  py::class_<fa::SegmentResult>(m, "Segmentation", "The charts of a mesh before flattening.")
      .def_property_readonly("V", [](const fa::SegmentResult& s) { return array_of(s.positions, 3); },
                             "(#V, 3) float64 vertex positions (as repaired)")
      .def_property_readonly("F", [](const fa::SegmentResult& s) { return array_of(s.faces, 3); },
                             "(#T, 3) int32 triangles (polygons triangulated)")
      .def_property_readonly("input_face", [](const fa::SegmentResult& s) { return array_of(s.input_face, 0); },
                             "(#T,) int32 input face each triangle comes from")
      .def_property_readonly("chart", [](const fa::SegmentResult& s) { return array_of(s.chart, 0); },
                             "(#T,) int32 chart of each triangle, numbered as unwrap numbers them")
      .def_property_readonly("region", [](const fa::SegmentResult& s) { return array_of(s.region, 0); },
                             "(#T,) int32 feature region of each triangle, -1 for none")
      .def_property_readonly("report", [](const fa::SegmentResult& s) { return json_loads(s.report); },
                             "segmenter, charts, regions, components (diagnostics), repairs")
      .def("__repr__", [](const fa::SegmentResult& s) {
        return "<featureatlas.Segmentation: " + std::to_string(s.chart.size()) + " triangles>";
      });

  m.def("segment", [](const py::object& v, const py::object& f, const py::object& config, const py::object& overrides,
                      int threads, const py::object& progress, bool strict) {
    std::vector<double> positions;
    std::vector<int> indices, sizes;
    const fa::MeshInput mesh = mesh_of(v, f, positions, indices, sizes);
    fa::UnwrapSettings settings;
    settings.config = config_of(config, overrides);
    settings.threads = threads;
    settings.strict = strict;
    return with_progress(progress, [&](const fa::ProgressCallback& callback) {
      settings.progress = callback;
      return fa::segment(mesh, settings);
    });
  }, py::arg("V"), py::arg("F"), py::kw_only(), py::arg("config") = py::none(), py::arg("overrides") = py::none(),
        py::arg("threads") = 0, py::arg("progress") = py::none(), py::arg("strict") = false,
        "Segments the mesh with the configuration's segmenter (config and overrides as for unwrap): a Segmentation.");

  m.def("image_error", [](const py::object& v, const py::object& f, const py::object& uv, const py::object& uv_faces,
                          const py::object& config, const py::object& overrides, std::optional<std::uint64_t> seed,
                          int threads, const py::object& progress) {
    const LayoutArrays layout = layout_of(v, f, uv, uv_faces, py::none(), "image_error");
    fa::ImageErrorSettings settings;
    settings.config = config_of(config, overrides);
    settings.seed = seed;
    settings.threads = threads;
    return json_loads(with_progress(progress, [&](const fa::ProgressCallback& callback) {
      settings.progress = callback;
      return fa::image_error(layout.input(), settings);
    }));
  }, py::arg("V"), py::arg("F"), py::arg("uv"), py::arg("uv_faces"), py::kw_only(), py::arg("config") = py::none(),
        py::arg("overrides") = py::none(), py::arg("seed") = py::none(), py::arg("threads") = 0,
        py::arg("progress") = py::none(),
        R"doc(The image-based error (paper §6.1) of a UV layout: the report's `image_error` section, a dict.

Its parameters come from the configuration's quality.image_error section (config and overrides as for
unwrap); with an atlas's run's configuration and seed, the figures of its report.)doc");

  m.def("run_experiment", [](const std::string& path, int shard, int shards, int threads, const py::object& progress) {
    fa::ExperimentSettings settings;
    settings.shard = shard;
    settings.shards = shards;
    settings.threads = threads;
    return json_loads(with_progress(progress, [&](const fa::ProgressCallback& callback) {
      settings.progress = callback;
      return fa::run_experiment(path, settings);
    }));
  }, py::arg("path"), py::kw_only(), py::arg("shard") = 0, py::arg("shards") = 1, py::arg("threads") = 0,
        py::arg("progress") = py::none(),
        R"doc(Runs an experiment YAML (as `featureatlas bench`, but in this process, one run after the other).

Returns the records bench writes, a list of dicts: run, mesh, variant, seed, ..., status ("ok" or
"failed"), wall_seconds, and report or error. progress(stage, fraction) hears "<run id>: <stage>".)doc");
}

}  // namespace fa::python
