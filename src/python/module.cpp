// The extension module `_crater`: crater's errors as Python exceptions, then the scene,
// world, run and run-folder bindings. The package crater (crater/__init__.py) imports it.
#include <pybind11/pybind11.h>

#include "core/errors.hpp"
#include "python/bindings.hpp"

#ifndef CRATER_VERSION
#define CRATER_VERSION "0.0.0"
#endif

PYBIND11_MODULE(_crater, m) {
  namespace py = pybind11;
  m.doc() = "Crater's C++ engine; use the package crater, which wraps it (docs/python.md)";
  m.attr("__version__") = CRATER_VERSION;
#ifdef CRATER_HAVE_RENDER
  m.attr("has_renderer") = true;
#else
  m.attr("has_renderer") = false;
#endif
  // Bad input (exit 2 on the command line) is a ValueError with the CLI's message; a blow-up
  // (exit 3) a RuntimeError.
  static py::exception<crater::InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<crater::NumericalFailure> numerical(m, "NumericalFailure", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const crater::InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const crater::NumericalFailure& e) {
      PyErr_SetString(numerical.ptr(), e.what());
    } catch (const crater::Interrupted& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    }
  });
  crater::python::bindScene(m);
  crater::python::bindWorld(m);
  crater::python::bindRun(m);
  crater::python::bindRunFolder(m);
}
