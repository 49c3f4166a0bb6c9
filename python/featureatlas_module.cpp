// The Python module `featureatlas` (import featureatlas as fa): the façade of
// include/featureatlas/featureatlas.hpp with numpy arrays in and out.
//
// The arrays are checked and copied while the GIL is held; the pipeline then runs without it, so
// other Python threads go on (and several unwraps may run at once). The progress callback, Python's
// own signal check (Ctrl-C) and any exception the callback raises are taken with the GIL again:
// a callback that returns False, raises, or a pending KeyboardInterrupt cancels the run, and the
// callback's exception (or the KeyboardInterrupt) is what the caller then sees.

#include <climits>
#include <memory>
#include <mutex>
#include <optional>

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "featureatlas/featureatlas.hpp"

namespace py = pybind11;

namespace {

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

[[noreturn]] void input_error(const std::string& message) { throw fa::InputError(message); }

// V as #V·3 doubles: any real dtype, shape (n, 3).
std::vector<double> positions_of(const py::handle& v) {
  const py::array array = py::array::ensure(v);
  if (!array) input_error("V must be an array of shape (n, 3)");
  if (array.dtype().kind() != 'f' && array.dtype().kind() != 'i' && array.dtype().kind() != 'u')
    input_error("V must hold real numbers, not dtype " + py::str(array.dtype()).cast<std::string>());
  if (array.ndim() != 2 || array.shape(1) != 3)
    input_error("V must have shape (n, 3), not " + py::str(array.attr("shape")).cast<std::string>());
  const auto values = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(array);
  return {values.data(), values.data() + values.size()};
}

// F as #F·k ints: an integer dtype, shape (m, k) with k ≥ 3 (k = 3: triangles, otherwise polygons
// of k corners). Indices that do not fit an int are out of range whatever #V is.
std::vector<int> indices_of(const py::handle& f, const char* what, int& corners) {
  const py::array array = py::array::ensure(f);
  if (!array) input_error(std::string(what) + " must be an integer array of shape (m, 3)");
  if (array.dtype().kind() != 'i' && array.dtype().kind() != 'u')
    input_error(std::string(what) + " must hold integers, not dtype " + py::str(array.dtype()).cast<std::string>());
  if (array.ndim() != 2 || array.shape(1) < 3)
    input_error(std::string(what) + " must have shape (m, 3) (or (m, k), k >= 3, for polygons), not " +
                py::str(array.attr("shape")).cast<std::string>());
  corners = static_cast<int>(array.shape(1));
  const auto values = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(array);
  std::vector<int> indices(values.size());
  for (py::ssize_t i = 0; i < values.size(); ++i) {
    const long long index = values.data()[i];
    if (index < INT_MIN || index > INT_MAX)
      input_error(std::string(what) + ": index " + std::to_string(index) + " (face " +
                  std::to_string(i / corners) + ") is out of range");
    indices[i] = static_cast<int>(index);
  }
  return indices;
}

template <class T>
py::array_t<T> array_of(const std::vector<T>& values, py::ssize_t columns) {
  py::array_t<T> array = columns > 0 ? py::array_t<T>({static_cast<py::ssize_t>(values.size()) / columns, columns})
                                     : py::array_t<T>(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), array.mutable_data());
  return array;
}

// config= as a ConfigSource: None (the built-in configs/paper.yaml), a dict (a whole
// configuration, given as JSON, which is YAML), a path to a YAML file, or YAML text.
fa::ConfigSource config_of(const py::object& config, const py::object& overrides) {
  fa::ConfigSource source;
  if (py::isinstance<py::dict>(config)) {
    source.yaml = py::module_::import("json").attr("dumps")(config).cast<std::string>();
  } else if (py::isinstance<py::str>(config) || py::hasattr(config, "__fspath__")) {
    const std::string text = py::str(py::module_::import("os").attr("fspath")(config)).cast<std::string>();
    const bool is_file = text.find('\n') == std::string::npos &&
                         py::module_::import("os.path").attr("isfile")(text).cast<bool>();
    (is_file ? source.file : source.yaml) = text;
  } else if (!config.is_none()) {
    throw fa::ConfigError("config must be None, a dict, a YAML file's path or YAML text");
  }
  // overrides= {"packer.gutter": 4} or ["packer.gutter=4"], as the CLI's --set.
  if (py::isinstance<py::dict>(overrides)) {
    for (const auto& [key, value] : py::cast<py::dict>(overrides))
      source.overrides.push_back(py::str(key).cast<std::string>() + "=" +
                                 py::module_::import("json").attr("dumps")(value).cast<std::string>());
  } else if (!overrides.is_none()) {
    for (const py::handle& item : overrides) source.overrides.push_back(py::str(item).cast<std::string>());
  }
  return source;
}

// The callback the façade calls from its threads: takes the GIL, asks Python.
class PythonProgress {
 public:
  explicit PythonProgress(py::object callback) : callback_(std::move(callback)) {}

  bool operator()(std::string_view stage, double fraction) {
    py::gil_scoped_acquire gil;
    try {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (callback_.is_none()) return true;
      const py::object answer = callback_(py::str(std::string(stage)), fraction);
      return answer.is_none() || answer.cast<bool>();
    } catch (py::error_already_set& e) {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (!raised_) raised_ = std::make_unique<py::error_already_set>(std::move(e));
      return false;
    }
  }

  //! Re-raises what the callback raised, if it did (called with the GIL held).
  void rethrow() {
    if (raised_) {
      std::unique_ptr<py::error_already_set> raised = std::move(raised_);
      raised->restore();
      throw py::error_already_set();
    }
  }

  //! The Python object must be released with the GIL held.
  ~PythonProgress() {
    py::gil_scoped_acquire gil;
    callback_ = py::object();
    raised_.reset();
  }

 private:
  py::object callback_;
  std::mutex mutex_;
  std::unique_ptr<py::error_already_set> raised_;
};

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
  PythonProgress python_progress(progress);
  settings.progress = [&](std::string_view stage, double fraction) { return python_progress(stage, fraction); };
  fa::UnwrapResult result;
  try {
    py::gil_scoped_release released;
    result = fa::unwrap(fa::MeshInput{positions, indices, sizes, name}, settings);
  } catch (const fa::CancelledError&) {
    python_progress.rethrow();  // the callback's exception or the KeyboardInterrupt, if any
    throw;
  }
  return result;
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
    const std::vector<double> positions = positions_of(v);
    int corners = 3, uv_corners = 3;
    const std::vector<int> faces = indices_of(f, "F", corners);
    const auto uv_values = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(uv);
    if (!uv_values || uv_values.ndim() != 2 || uv_values.shape(1) != 2) input_error("uv must have shape (k, 2)");
    const std::vector<double> uvs(uv_values.data(), uv_values.data() + uv_values.size());
    const std::vector<int> uv_indices = indices_of(uv_faces, "uv_faces", uv_corners);
    if (corners != 3 || uv_corners != 3) input_error("stretch: F and uv_faces must be triangles, shape (m, 3)");
    std::vector<int> charts;
    if (!chart.is_none()) {
      const auto values = py::array_t<int, py::array::c_style | py::array::forcecast>::ensure(chart);
      if (!values || values.ndim() != 1) input_error("chart must have shape (m,)");
      charts.assign(values.data(), values.data() + values.size());
    }
    std::string json;
    {
      py::gil_scoped_release released;
      json = fa::stretch({positions, faces, uvs, uv_indices, charts}, metrics);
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

  m.attr("__version__") = fa::version();
}
