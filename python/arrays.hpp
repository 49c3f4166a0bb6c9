#pragma once
// What the Python module's functions share (python/featureatlas_module.cpp, python/stages.cpp):
// numpy arrays checked and copied into the façade's shapes while the GIL is held, configuration
// arguments as a ConfigSource, and the progress callback that takes the GIL to ask Python.

#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "featureatlas/featureatlas.hpp"

namespace fa::python {

namespace py = pybind11;

//! \throw fa::InputError (raised as fa.InputError) with `message`.
[[noreturn]] void input_error(const std::string& message);

//! V as #V·3 doubles: any real dtype, shape (n, 3).
std::vector<double> positions_of(const py::handle& v);

//! F as #F·k ints: an integer dtype, shape (m, k) with k ≥ 3 (k = 3: triangles, otherwise
//! polygons of k corners); `corners` is set to k. `what` names the array in messages. Indices that
//! do not fit an int are out of range whatever #V is.
std::vector<int> indices_of(const py::handle& f, const char* what, int& corners);

//! A UV layout's arrays: V, F (triangles), uv (k, 2), uv_faces (m, 3) and chart (m,) or None.
struct LayoutArrays {
  std::vector<double> positions, uv;
  std::vector<int> faces, uv_faces, chart;
  fa::LayoutInput input() const { return {positions, faces, uv, uv_faces, chart}; }
};
//! \throw fa::InputError starting with `caller` for a wrong shape or dtype.
LayoutArrays layout_of(const py::object& v, const py::object& f, const py::object& uv, const py::object& uv_faces,
                       const py::object& chart, const std::string& caller);

//! A numpy array of `values`, shape (#values / columns, columns), or (#values,) for columns 0.
template <class T>
py::array_t<T> array_of(const std::vector<T>& values, py::ssize_t columns) {
  py::array_t<T> array = columns > 0 ? py::array_t<T>({static_cast<py::ssize_t>(values.size()) / columns, columns})
                                     : py::array_t<T>(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), array.mutable_data());
  return array;
}

//! config= as a ConfigSource: None (the built-in configs/paper.yaml), a dict (a whole
//! configuration, given as JSON, which is YAML), a path to a YAML file, or YAML text; overrides=
//! {"packer.gutter": 4} or ["packer.gutter=4"], as the CLI's --set.
fa::ConfigSource config_of(const py::object& config, const py::object& overrides);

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

//! `call(callback)` with the GIL released, `callback` asking `progress` (a callable or None;
//! Ctrl-C is heard either way). When the call is cancelled, what the callback raised (or the
//! KeyboardInterrupt) is what Python sees.
template <class Call>
auto with_progress(const py::object& progress, const Call& call) {
  PythonProgress python_progress(progress);
  const fa::ProgressCallback callback = [&](std::string_view stage, double fraction) {
    return python_progress(stage, fraction);
  };
  try {
    py::gil_scoped_release released;
    return call(callback);
  } catch (const fa::CancelledError&) {
    python_progress.rethrow();
    throw;
  }
}

}  // namespace fa::python
