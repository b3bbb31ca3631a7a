// The _screwik extension module, imported by the screwik package (python/screwik/__init__.py).
// The library's ModelError and InputError derive from std::invalid_argument, which pybind11
// raises as ValueError with the library's message.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "screwik/backends.hpp"

PYBIND11_MODULE(_screwik, m) {
  m.doc() = "screwik's compiled core; use the screwik package.";
  // Every docstring starts with its own signature, in Python's terms.
  pybind11::options options;
  options.disable_function_signatures();
  screwik::register_builtin_backends();
  screwik::python::bind_robot(m);
  screwik::python::bind_goal(m);
  screwik::python::bind_solver(m);
}
