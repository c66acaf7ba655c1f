// SPDX-License-Identifier: MIT
// Maps orthowatch's C++ error types to the Python classes of orthowatch._errors (shared by the
// compiled modules). The translator runs with the GIL held.
#pragma once

#include <pybind11/pybind11.h>

#include <chrono>
#include <exception>
#include <functional>
#include <memory>
#include <string>

#include <orthowatch/core/errors.hpp>
#include <orthowatch/core/interrupt.hpp>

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

// The core's interrupt hook for a call made with the GIL held: on the main thread (the only one
// Python delivers signals to), at most every 20 ms, take the GIL and run Python's signal
// handlers; Ctrl-C's KeyboardInterrupt (or any handler's exception) stops the call. Elsewhere
// no hook: a thread that is not the main one never sees Ctrl-C.
inline std::function<bool()> python_signals_hook() {
  py::module_ threading = py::module_::import("threading");
  if (!threading.attr("current_thread")().is(threading.attr("main_thread")())) return {};
  using clock = std::chrono::steady_clock;
  auto last = std::make_shared<clock::time_point>(clock::now());
  return [last]() {
    const clock::time_point now = clock::now();
    if (now - *last < std::chrono::milliseconds(20)) return false;
    *last = now;
    py::gil_scoped_acquire gil;
    return PyErr_CheckSignals() != 0;  // the exception stays set for the translator
  };
}

inline void translate_errors(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const orthowatch::interrupted&) {
    if (!PyErr_Occurred()) PyErr_SetNone(PyExc_KeyboardInterrupt);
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
  } catch (const orthowatch::clearance_error& e) {
    py::dict attrs;
    using reason = orthowatch::clearance_error::reason;
    attrs["reason"] = e.why() == reason::does_not_fit ? "does_not_fit"
                      : e.why() == reason::unseeable  ? "unseeable"
                                                      : "part_unseen";
    attrs["pieces"] = py::int_(e.pieces());
    attrs["witness"] = e.has_witness() ? py::object(py::make_tuple(e.witness_x(), e.witness_y()))
                                       : py::object(py::none());
    raise_python("ClearanceError", e.what(), attrs);
  } catch (const orthowatch::step_limit_error& e) {
    raise_python("StepLimitError", e.what());
  } catch (const orthowatch::invalid_argument_error& e) {
    raise_python("InvalidArgumentError", e.what());
  } catch (const orthowatch::error& e) {
    raise_python("OrthowatchError", e.what());
  }
}

}  // namespace orthowatch_bindings
