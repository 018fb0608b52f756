// The pieces of the Python module `_crater` (module.cpp puts them together), and the
// scene object they share. The public Python API is the package crater (crater/*.py),
// which wraps these; docs/python.md describes it.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <string>
#include <vector>

#include "scene/scene_def.hpp"

namespace crater::python {

namespace py = pybind11;

/// A scene file and the --set overrides given to it so far, read and checked: every
/// set() reads the file again with the overrides, so a value meets the checks and gives
/// the messages that `--set` gives on the command line.
struct PyScene {
  std::string path;               ///< the scene file; empty for a scene from text
  std::string text;               ///< the scene's YAML where it came from text
  std::vector<std::string> sets;  ///< "KEY=VALUE", in order
  SceneDef def;

  /// Reads the scene again with `overrides`; InputError (ValueError) if they do not fit.
  SceneDef read(const std::vector<std::string>& overrides) const;
};

/// A numpy array over `count` elements of T at `data`, `stride` bytes apart, that copies
/// nothing and keeps `owner` alive while it lives; read-only unless `writeable`.
template <class T>
py::array view(const T* data, std::size_t count, std::size_t stride, py::handle owner,
               bool writeable = false) {
  py::array a(py::dtype::of<T>(), {count}, {stride}, data, owner);
  if (!writeable) py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

/// A numpy array that owns a copy of `values`.
template <class T>
py::array_t<T> copyOf(const std::vector<T>& values) {
  return py::array_t<T>(static_cast<py::ssize_t>(values.size()), values.data());
}

void bindScene(py::module_& m);
void bindWorld(py::module_& m);
void bindRun(py::module_& m);
void bindRunFolder(py::module_& m);

}  // namespace crater::python
