#include "python/arrays.hpp"

#include <climits>

namespace fa::python {

void input_error(const std::string& message) { throw fa::InputError(message); }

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
  if (py::isinstance<py::dict>(overrides)) {
    for (const auto& [key, value] : py::cast<py::dict>(overrides))
      source.overrides.push_back(py::str(key).cast<std::string>() + "=" +
                                 py::module_::import("json").attr("dumps")(value).cast<std::string>());
  } else if (!overrides.is_none()) {
    for (const py::handle& item : overrides) source.overrides.push_back(py::str(item).cast<std::string>());
  }
  return source;
}

LayoutArrays layout_of(const py::object& v, const py::object& f, const py::object& uv, const py::object& uv_faces,
                       const py::object& chart, const std::string& caller) {
  LayoutArrays arrays;
  arrays.positions = positions_of(v);
  int corners = 3, uv_corners = 3;
  arrays.faces = indices_of(f, "F", corners);
  const auto uv_values = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(uv);
  if (!uv_values || uv_values.ndim() != 2 || uv_values.shape(1) != 2) input_error("uv must have shape (k, 2)");
  arrays.uv.assign(uv_values.data(), uv_values.data() + uv_values.size());
  arrays.uv_faces = indices_of(uv_faces, "uv_faces", uv_corners);
  if (corners != 3 || uv_corners != 3) input_error(caller + ": F and uv_faces must be triangles, shape (m, 3)");
  if (!chart.is_none()) {
    const auto values = py::array_t<int, py::array::c_style | py::array::forcecast>::ensure(chart);
    if (!values || values.ndim() != 1) input_error("chart must have shape (m,)");
    arrays.chart.assign(values.data(), values.data() + values.size());
  }
  return arrays;
}

}  // namespace fa::python
