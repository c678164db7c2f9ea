// The `aniso._aniso` extension: the library's Mesh, readers and writers, adaptation, metrics and
// solvers on numpy arrays (python/aniso/__init__.py is the package users import).
#include "bind.hpp"
#include "core/error.hpp"

PYBIND11_MODULE(_aniso, m) {
  namespace pyb = pybind11;
  m.doc() = "Aniso: anisotropic mesh adaptation (the C++ core)";
  // bad input, as the CLI's exit code 2: a ValueError, with the CLI's message (file or argument,
  // line or entry, what is wrong)
  pyb::register_exception<aniso::InputError>(m, "InputError", PyExc_ValueError);
  pyb::register_exception<aniso::InternalError>(m, "InternalError", PyExc_RuntimeError);
  // the library's warnings (a reader skipping a keyword, a target not met)
  m.attr("AnisoWarning") = pyb::reinterpret_steal<pyb::object>(PyErr_NewException("aniso.AnisoWarning", PyExc_UserWarning, nullptr));
  aniso::py::bind_mesh(m);
  aniso::py::bind_io(m);
  aniso::py::bind_adapt(m);
  aniso::py::bind_metric(m);
  aniso::py::bind_solve(m);
#ifdef ANISO_INDEX64
  m.attr("index64") = true;
#else
  m.attr("index64") = false;
#endif
}
