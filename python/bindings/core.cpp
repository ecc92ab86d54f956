// The Python module omnitraj._core: the C++ library's data classes and functions, numpy in and out.
// Misuse raises omnitraj.InvalidInput (a ValueError naming its .field) or a TypeError "field: reason".
#include "bindings.hpp"

#include <omnitraj/omnitraj.hpp>

#include <nanobind/nanobind.h>
#include <nanobind/stl/string.h>

namespace nb = nanobind;

NB_MODULE(_core, m) {
  m.doc() = "Optimal, collision-free polynomial trajectories for omni-directional robots";
  m.attr("__version__") = OMNITRAJ_VERSION;

  // InvalidInput as a ValueError subclass with the field and reason as attributes. Never destroyed:
  // it must outlive the interpreter's last use of it.
  const auto& invalid_input = *new nb::exception<omnitraj::InvalidInput>(m, "InvalidInput", PyExc_ValueError);
  nb::register_exception_translator(
      [](const std::exception_ptr& error, void* type) {
        try {
          std::rethrow_exception(error);
        } catch (const omnitraj::InvalidInput& e) {
          nb::object exception = nb::handle(static_cast<PyObject*>(type))(e.what());
          exception.attr("field") = e.field();
          exception.attr("reason") = e.reason();
          PyErr_SetObject(static_cast<PyObject*>(type), exception.ptr());
        }
      },
      invalid_input.ptr());

  omnitraj::python::bind_problem(m);
  omnitraj::python::bind_options(m);
  omnitraj::python::bind_results(m);
  omnitraj::python::bind_functions(m);
  omnitraj::python::bind_planner(m);
}
