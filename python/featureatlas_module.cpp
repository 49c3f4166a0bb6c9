// The Python module `featureatlas` (import featureatlas as fa): the façade of
// include/featureatlas/featureatlas.hpp with numpy arrays in and out; the stages one by one
// (include/featureatlas/stages.hpp) are bound in python/stages.cpp.
//
// The arrays are checked and copied while the GIL is held; the pipeline then runs without it, so
// other Python threads go on (and several unwraps may run at once). The progress callback, Python's
// own signal check (Ctrl-C) and any exception the callback raises are taken with the GIL again:
// a callback that returns False, raises, or a pending KeyboardInterrupt cancels the run, and the
// callback's exception (or the KeyboardInterrupt) is what the caller then sees.

#include <optional>

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "featureatlas/featureatlas.hpp"
#include "python/arrays.hpp"
#include "python/stages.hpp"

namespace {

using namespace fa::python;

// Raised as fa.InputError and so on; every one is an fa.Error. InputError and ConfigError are
// ValueErrors too, as a Python user expects of bad arguments.
struct PythonErrors {
  py::object error, input, config, topology, solver, cancelled;
};

// Never destroyed: the objects would be released after the interpreter is gone.
PythonErrors& errors() {
  static PythonErrors* instance = new PythonErrors;
  return *instance;
}

py::object new_exception(py::module_& m, const char* name, py::object bases, const char* doc) {
  const std::string full_name = "featureatlas." + std::string(name);
  py::object type = py::reinterpret_steal<py::object>(
      PyErr_NewExceptionWithDoc(full_name.c_str(), doc, bases.ptr(), nullptr));
  if (!type) throw py::error_already_set();
  m.attr(name) = type;
  return type;
}

fa::UnwrapResult run_unwrap(const py::object& v, const py::object& f, const py::object& config,
                            const py::object& overrides, std::optional<std::uint64_t> seed, int threads,
                            const py::object& progress, bool strict, const std::string& name) {
  const std::vector<double> positions = positions_of(v);
  int corners = 3;
  const std::vector<int> indices = indices_of(f, "F", corners);
  const std::vector<int> sizes(corners == 3 ? 0 : indices.size() / corners, corners);
  fa::UnwrapSettings settings;
  settings.config = config_of(config, overrides);
  settings.seed = seed;
  settings.threads = threads;
  settings.strict = strict;
  return with_progress(progress, [&](const fa::ProgressCallback& callback) {
    settings.progress = callback;
    return fa::unwrap(fa::MeshInput{positions, indices, sizes, name}, settings);
  });
}

}  // namespace

PYBIND11_MODULE(featureatlas, m) {
  m.doc() = "featureatlas: texture atlases for triangle meshes by feature-based segmentation "
            "(Zhang, Mischaikow & Turk, ACM TOG 2005).";
  PythonErrors& e = errors();
  e.error = new_exception(m, "Error", py::reinterpret_borrow<py::object>(PyExc_RuntimeError), "Any featureatlas error.");
  e.input = new_exception(m, "InputError", py::make_tuple(e.error, py::reinterpret_borrow<py::object>(PyExc_ValueError)),
                          "A bad mesh: file, shape, index out of range, NaN, no faces.");
  e.config = new_exception(m, "ConfigError", py::make_tuple(e.error, py::reinterpret_borrow<py::object>(PyExc_ValueError)),
                           "A bad configuration key, value or plug-in name.");
  e.topology = new_exception(m, "TopologyError", e.error, "A surface without the topology a stage needs.");
  e.solver = new_exception(m, "SolverError", e.error, "A numerical solve failed.");
  e.cancelled = new_exception(m, "CancelledError", e.error, "The progress callback returned False.");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const fa::InputError& x) {
      PyErr_SetString(errors().input.ptr(), x.what());
    } catch (const fa::ConfigError& x) {
      PyErr_SetString(errors().config.ptr(), x.what());
    } catch (const fa::TopologyError& x) {
      PyErr_SetString(errors().topology.ptr(), x.what());
    } catch (const fa::SolverError& x) {
      PyErr_SetString(errors().solver.ptr(), x.what());
    } catch (const fa::CancelledError& x) {
      PyErr_SetString(errors().cancelled.ptr(), x.what());
    } catch (const fa::Error& x) {
      PyErr_SetString(errors().error.ptr(), x.what());
    }
  });

  py::class_<fa::UnwrapResult>(m, "Atlas", "The atlas of a mesh: the surface as repaired, with per-corner UVs.")
      .def_property_readonly("uv", [](const fa::UnwrapResult& a) { return array_of(a.uv, 2); },
                             "(#UV, 2) float64 texture coordinates in [0,1]^2")
      .def_property_readonly("uv_faces", [](const fa::UnwrapResult& a) { return array_of(a.uv_faces, 3); },
                             "(#T, 3) int32: row t holds the uv index of each corner of triangle t")
      .def_property_readonly("chart", [](const fa::UnwrapResult& a) { return array_of(a.chart, 0); },
                             "(#T,) int32 chart of each triangle")
      .def_property_readonly("V", [](const fa::UnwrapResult& a) { return array_of(a.positions, 3); },
                             "(#V, 3) float64 vertex positions (the input's, as given; repairs may copy some)")
      .def_property_readonly("F", [](const fa::UnwrapResult& a) { return array_of(a.faces, 3); },
                             "(#T, 3) int32 triangles (polygons triangulated)")
      .def_property_readonly("input_face", [](const fa::UnwrapResult& a) { return array_of(a.input_face, 0); },
                             "(#T,) int32 input face each triangle comes from")
      .def_property_readonly("input_vertex", [](const fa::UnwrapResult& a) { return array_of(a.input_vertex, 0); },
                             "(#V,) int32 input vertex each vertex copies")
      .def_property_readonly("report", [](const fa::UnwrapResult& a) {
        return py::module_::import("json").attr("loads")(a.report);
      }, "the JSON report as a dict")
      .def("__repr__", [](const fa::UnwrapResult& a) {
        return "<featureatlas.Atlas: " + std::to_string(a.faces.size() / 3) + " triangles, " +
               std::to_string(a.uv.size() / 2) + " uvs>";
      });

  m.def("unwrap", &run_unwrap, py::arg("V"), py::arg("F"), py::kw_only(), py::arg("config") = py::none(),
        py::arg("overrides") = py::none(), py::arg("seed") = py::none(), py::arg("threads") = 0,
        py::arg("progress") = py::none(), py::arg("strict") = false, py::arg("name") = "arrays",
        R"doc(Builds the texture atlas of a mesh.

V: (n, 3) real array of vertex positions; F: (m, 3) integer array of triangles (or (m, k), k >= 3,
of polygons). config: None (the built-in configs/paper.yaml), a dict, a YAML file's path or YAML
text; overrides: {"packer.gutter": 4} or ["packer.gutter=4"], as the CLI's --set. seed: default the
configuration's. threads: 0 = all cores. progress(stage, fraction) -> False cancels (CancelledError);
Ctrl-C cancels too. Returns an Atlas (uv, uv_faces, chart, report, ...).)doc");

  m.def("load", [](const std::string& path, bool strict) {
    fa::LoadedMesh mesh;
    {
      py::gil_scoped_release released;
      mesh = fa::load_mesh_file(path, strict);
    }
    return py::make_tuple(array_of(mesh.positions, 3), array_of(mesh.faces, 3));
  }, py::arg("path"), py::arg("strict") = false,
        "Reads a mesh file (OBJ, OFF, PLY, STL, glTF), checked and repaired as unwrap does: returns (V, F).");

  m.def("save", [](const std::string& path, const fa::UnwrapResult& atlas) {
    py::gil_scoped_release released;
    fa::write_atlas(atlas, path);
  }, py::arg("path"), py::arg("atlas"), "Writes the atlas as the CLI's -o does: glTF for .gltf and .glb, else an OBJ with v, vt and f v/vt.");

  m.def("stretch", [](const py::object& v, const py::object& f, const py::object& uv, const py::object& uv_faces,
                      const py::object& chart, const std::vector<std::string>& metrics) {
    const LayoutArrays layout = layout_of(v, f, uv, uv_faces, chart, "stretch");
    std::string json;
    {
      py::gil_scoped_release released;
      json = fa::stretch(layout.input(), metrics);
    }
    return py::module_::import("json").attr("loads")(json);
  }, py::arg("V"), py::arg("F"), py::arg("uv"), py::arg("uv_faces"), py::kw_only(), py::arg("chart") = py::none(),
        py::arg("metrics") = std::vector<std::string>{},
        "The stretch figures of a UV layout (the report's `stretch` section) for the named metrics (default: all five).");

  m.def("plugins", [] {
    py::dict kinds;
    for (const fa::PluginInfo& plugin : fa::plugins()) {
      const py::str kind(plugin.kind);
      if (!kinds.contains(kind)) kinds[kind] = py::dict();
      kinds[kind][py::str(plugin.name)] = plugin.description;
    }
    return kinds;
  }, "The registered plug-ins: {kind: {name: description}}.");

  m.def("config", [](const py::object& config, const py::object& overrides) {
    return fa::resolve_config(config_of(config, overrides));
  }, py::arg("config") = py::none(), py::arg("overrides") = py::none(),
        "The whole configuration unwrap would run, as YAML text (checked).");

  define_stages(m);
  m.attr("__version__") = fa::version();
}
