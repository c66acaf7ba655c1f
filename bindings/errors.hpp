// SPDX-License-Identifier: GPL-3.0-or-later
// Maps orthowatch's C++ error types to the Python classes of orthowatch._errors (shared by the
// compiled modules). The translator runs with the GIL held.
#pragma once

#include <pybind11/pybind11.h>

#include <exception>
#include <string>

#include <orthowatch/core/errors.hpp>

namespace orthowatch_bindings {

namespace py = pybind11;

// Raises the Python class `name` of orthowatch._errors with message and optional attributes.
inline void raise_python(const char* name, const char* message, py::dict attributes = {}) {
  py::object cls = py::module_::import("orthowatch._errors").attr(name);
  py::object exc = cls(message);
  for (auto item : attributes) py::setattr(exc, item.first, item.second);
  PyErr_SetObject(cls.ptr(), exc.ptr());
}

// The (n, 2) shape check of every vertex or point array the bindings take: its rows, as a
// pointer to n interleaved x, y doubles.
template <class Array>
const double* interleaved_xy(const Array& a, const char* what) {
  if (a.ndim() != 2 || a.shape(1) != 2)
    throw orthowatch::invalid_argument_error(std::string(what) + " must be an (n, 2) array");
  return a.data();
}

inline void translate_errors(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const orthowatch::invalid_polygon_error& e) {
    py::dict attrs;
    attrs["defect"] = orthowatch::defect_name(e.which());
    attrs["vertex"] = e.vertex() == orthowatch::invalid_polygon_error::no_vertex
                          ? py::object(py::none())
                          : py::object(py::int_(e.vertex()));
    attrs["ring"] = py::int_(e.ring());
    const char* cls = "InvalidPolygonError";
    if (dynamic_cast<const orthowatch::not_monotone_error*>(&e)) cls = "NotMonotoneError";
    if (dynamic_cast<const orthowatch::not_path_polygon_error*>(&e)) cls = "NotPathPolygonError";
    raise_python(cls, e.what(), attrs);
  } catch (const orthowatch::invalid_start_error& e) {
    raise_python("InvalidStartError", e.what());
  } catch (const orthowatch::invalid_route_error& e) {
    py::dict attrs;
    attrs["index"] = e.index() == orthowatch::invalid_route_error::no_point
                         ? py::object(py::none())
                         : py::object(py::int_(e.index()));
    raise_python("InvalidRouteError", e.what(), attrs);
  } catch (const orthowatch::step_limit_error& e) {
    raise_python("StepLimitError", e.what());
  } catch (const orthowatch::invalid_argument_error& e) {
    raise_python("InvalidArgumentError", e.what());
  } catch (const orthowatch::error& e) {
    raise_python("OrthowatchError", e.what());
  }
}

}  // namespace orthowatch_bindings
